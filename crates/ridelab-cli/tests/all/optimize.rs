//! `optimize` as a user runs it: a search over a damper and a controller key, its best design
//! written as a scenario that `ride` and `compare` reproduce, its files, and its refusals.

use crate::common::{json, ridelab, temp_dir};

const SEARCH: [&str; 14] = [
    "optimize",
    "--vary",
    "control.skyhook.c_sky_ns_m=0:5000",
    "--vary",
    "damper.ce_ns_m=300:1600",
    "--controllers",
    "skyhook",
    "--roads",
    "paved",
    "--duration",
    "5",
    "--particles",
    "6",
    "--json",
];

fn args<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    SEARCH.iter().copied().chain(["--generations", "3"]).chain(extra.iter().copied()).collect()
}

/// One road, mass and seed: `ride --config best.toml` gives the reported a_w to 1e-9, the files
/// hold every design, and one thread gives the same bytes as all of them.
#[test]
fn the_best_design_of_one_cell_is_what_ride_gives() {
    let dir = temp_dir("optimize-one");
    let toml = dir.join("best").join("best.toml");
    let out_dir = dir.join("out");
    let (t, o) = (toml.to_str().unwrap(), out_dir.to_str().unwrap());
    let run = ridelab(&args(&["--driver-masses", "65", "--emit-toml", t, "--out", o]));
    let s = json(&run);
    let best = &s["best"];
    let aw = best["aw_m_s2"].as_f64().unwrap();
    assert_eq!(best["feasible"], true);
    assert_eq!(s["damper_parameter_mode"], "identified", "which c_e the result used");
    assert_eq!(s["searches"][0]["evaluations"], 1 + 6 * 4);
    let given = s["searches"][0]["scenario_design"]["aw_m_s2"].as_f64().unwrap();
    assert!(aw <= given, "the best {aw} is no worse than the scenario's own design {given}");
    let passive = json(&ridelab(&[
        "ride",
        "--controller",
        "passive",
        "--road",
        "paved",
        "--driver-mass",
        "65",
        "--duration",
        "5",
        "--json",
    ]));
    let field_off = &s["searches"][0]["passive_scenario_design"]["aw_m_s2"];
    assert_eq!(
        field_off, &passive["cushion"]["aw_m_s2"],
        "the scenario's design, field off, is the passive ride"
    );
    let ride = json(&ridelab(&["ride", "--config", t, "--json"]));
    let ridden = ride["cushion"]["aw_m_s2"].as_f64().unwrap();
    assert!((ridden - aw).abs() <= 1e-9, "ride {ridden} vs optimize {aw}");
    assert_eq!(ride["controller"], "skyhook");
    let csv = std::fs::read_to_string(out_dir.join("optimize_evaluations.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 25);
    assert!(csv.starts_with(
        "controller,evaluation,origin,generation,control.skyhook.c_sky_ns_m,damper.ce_ns_m,aw_m_s2"
    ));
    for f in ["optimize_front.csv", "optimize_front.svg", "optimize_front.png", "summary.json"] {
        assert!(out_dir.join(f).exists(), "{f}");
    }
    let one = ridelab(&args(&["--driver-masses", "65", "--threads", "1"]));
    assert_eq!(json(&one)["searches"], s["searches"], "one thread and all give the same designs");
}

/// A grid's mean: `compare --config best.toml` over the same grid gives the reported mean a_w.
#[test]
fn the_best_design_of_a_grid_is_what_compare_gives() {
    let dir = temp_dir("optimize-grid");
    let toml = dir.join("best.toml");
    let t = toml.to_str().unwrap();
    let s = json(&ridelab(&args(&["--driver-masses", "50,65", "--emit-toml", t])));
    let aw = s["best"]["aw_m_s2"].as_f64().unwrap();
    let c = json(&ridelab(&[
        "compare",
        "--config",
        t,
        "--controllers",
        "skyhook",
        "--roads",
        "paved",
        "--driver-masses",
        "50,65",
        "--seeds",
        "1",
        "--duration",
        "5",
        "--json",
    ]));
    let rows: Vec<f64> = c["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["controller"] == "skyhook")
        .map(|r| r["aw_m_s2"].as_f64().unwrap())
        .collect();
    assert_eq!(rows.len(), 2);
    let mean = rows.iter().sum::<f64>() / 2.0;
    assert!((mean - aw).abs() <= 1e-9, "compare {mean} vs optimize {aw}");
}

#[test]
fn bad_searches_are_refused_naming_the_option() {
    for (extra, needle) in [
        (vec!["--vary", "damper.nope=1:2"], "damper.nope"),
        (vec!["--vary", "damper.ce_ns_m=5:1"], "--vary"),
        (vec!["--particles", "1"], "--particles"),
        (vec!["--max-travel-rms-m", "-1"], "--max-travel-rms-m"),
        (vec!["--vary", "seat.driver_mass_kg=40:90"], "--driver-masses"),
        (vec!["--front-points", "65"], "--front-points"),
    ] {
        let out = ridelab(&args(&extra));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(needle), "{extra:?}: {err}");
    }
    let out = ridelab(&["optimize", "--roads", "paved"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--vary"));
}

/// ε-constraint searches fill in the front: each runs under its travel limit, the front is judged
/// by the problem's own constraints, its first design is the best, and the rows say which search
/// each design came from.
#[test]
fn front_points_add_constrained_searches() {
    let dir = temp_dir("optimize-front");
    let o = dir.join("out");
    let s = json(&ridelab(&args(&[
        "--driver-masses",
        "65",
        "--front-points",
        "2",
        "--out",
        o.to_str().unwrap(),
    ])));
    let search = &s["searches"][0];
    let limits: Vec<f64> =
        search["travel_limits_m"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(limits.len(), 2);
    assert!(limits[0] < limits[1] && limits[1] < s["best"]["travel_rms_m"].as_f64().unwrap());
    assert_eq!(search["evaluations"], 3 * (1 + 6 * 4));
    let rows = s["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3 * 25);
    for r in rows.iter().filter(|r| r["search"] != 0 && r["feasible"] == true) {
        let k = r["search"].as_u64().unwrap() as usize;
        assert_eq!(r["travel_limit_m"].as_f64().unwrap(), limits[k - 1]);
        assert!(r["travel_rms_m"].as_f64().unwrap() <= limits[k - 1], "{r}");
    }
    let front = search["front"].as_array().unwrap();
    assert_eq!(front[0]["aw_m_s2"], s["best"]["aw_m_s2"]);
    assert!(front.iter().all(|e| e["feasible"] == true && e["end_stop_hits"] == 0));
    assert!(front.iter().any(|e| e["search"] != 0), "the constrained searches add to the front");
    let csv = std::fs::read_to_string(o.join("optimize_front.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + front.len());
    assert!(csv.lines().next().unwrap().ends_with(",error,search,travel_limit_m"));
}
