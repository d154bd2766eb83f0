//! `ridelab validate` as a user runs it: the repository's example seat test against the paper's
//! seat and against the seat that made it, its files and JSON, and its refusals.

use crate::common::{json, ridelab, temp_dir, write_in};

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/data/seat_test_measured.csv");

/// The true keys of the example (its header says so), as --set arguments.
const TRUTH: [&str; 8] = [
    "--set",
    "seat.friction.force_n=45",
    "--set",
    "damper.ce_ns_m=1100",
    "--set",
    "seat.end_stops.model=hunt-crossley",
    "--set",
    "seat.end_stops.gap_m=0.02",
];

#[test]
fn the_example_test_is_predicted_by_its_own_seat_and_less_well_by_the_papers() {
    let dir = temp_dir("validate");
    let out = dir.join("out");
    let mut args =
        vec!["validate", EXAMPLE, "--controller", "passive", "--json", "--out", out.to_str().unwrap()];
    args.extend(TRUTH);
    let own = json(&ridelab(&args));
    let paper = json(&ridelab(&["validate", EXAMPLE, "--controller", "passive", "--json"]));
    let f = |v: &serde_json::Value, k: &str| v.pointer(k).and_then(|x| x.as_f64()).unwrap_or(f64::NAN);
    // The noise (0.05 m/s² on a_w ≈ 1.3 m/s²) and the band are all that differ for its own seat.
    assert!(f(&own, "/nrmse") < 0.04, "{}", own["nrmse"]);
    assert!((f(&own, "/seat_value/predicted") / f(&own, "/seat_value/measured") - 1.0).abs() < 0.01);
    assert!(f(&own, "/transmissibility/relative_error_rms") < 0.03);
    assert!(f(&paper, "/nrmse") > 3.0 * f(&own, "/nrmse"), "paper {} own {}", paper["nrmse"], own["nrmse"]);
    assert!(
        f(&paper, "/transmissibility/relative_error_rms")
            > 3.0 * f(&own, "/transmissibility/relative_error_rms")
    );
    let t = &own["transmissibility"];
    let n = t["freq_hz"].as_array().unwrap().len();
    for k in ["measured", "predicted", "measured_phase_deg", "predicted_phase_deg", "coherence"] {
        assert_eq!(t[k].as_array().map(|a| a.len()), Some(n), "transmissibility.{k}");
    }
    assert_eq!(own["floor_from"], "floor_accel_m_s2");
    assert_eq!(own["sample_rate_hz"], 500.0);
    for f in [
        "validate_transmissibility.csv",
        "validate_psd.csv",
        "validate_time.csv",
        "validate_coherence.svg",
        "summary.json",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("validate_transmissibility.csv")).unwrap();
    assert!(
        csv.starts_with("freq_hz,measured,predicted,measured_phase_deg,predicted_phase_deg,coherence,scored")
    );
}

#[test]
fn bad_measurements_are_refused_naming_the_column_or_row_and_nothing_is_written() {
    let dir = temp_dir("validate-bad");
    let out = dir.join("out");
    let rows = |f: &dyn Fn(usize) -> String| (0..3000).map(f).collect::<Vec<_>>().join("\n");
    let cases = [
        (
            "missing.csv",
            format!("time_s,floor_accel_m_s2\n{}", rows(&|k| format!("{},0.1", k as f64 * 0.01))),
            "no column 'cushion_accel_m_s2'",
        ),
        (
            "uneven.csv",
            format!(
                "time_s,floor_accel_m_s2,cushion_accel_m_s2\n{}",
                rows(&|k| format!("{},0.1,0.1", if k < 100 { k as f64 * 0.01 } else { k as f64 * 0.02 }))
            ),
            "uneven.csv:102: time_s is not uniformly sampled",
        ),
        (
            "nan.csv",
            format!(
                "time_s,floor_accel_m_s2,cushion_accel_m_s2\n{}",
                rows(&|k| format!(
                    "{},{},0.1",
                    k as f64 * 0.01,
                    if k == 7 { "nan".into() } else { "0.1".to_string() }
                ))
            ),
            "nan.csv:9: column \"floor_accel_m_s2\": \"nan\" is not a finite number",
        ),
        (
            "short.csv",
            format!(
                "time_s,floor_accel_m_s2,cushion_accel_m_s2\n{}",
                (0..1000).map(|k| format!("{},0.1,0.1", k as f64 * 0.01)).collect::<Vec<_>>().join("\n")
            ),
            "at least four segments of validate.segment_s = 8 s",
        ),
    ];
    for (name, text, expected) in cases {
        let file = write_in(&dir, name, &text);
        let r = ridelab(&["validate", &file, "--out", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success() && err.contains(expected), "{name}: {err}");
        assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(), "{name} wrote files");
    }
    let r = ridelab(&["validate", EXAMPLE, "--min-coherence", "1.5"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success() && err.contains("--min-coherence") && err.contains("1.5"), "{err}");
}

#[test]
fn fit_finds_the_examples_friction_and_damping_and_its_scenario_validates() {
    let dir = temp_dir("fit");
    let toml = dir.join("fitted.toml");
    let stops = ["--set", "seat.end_stops.model=hunt-crossley", "--set", "seat.end_stops.gap_m=0.02"];
    let mut args =
        vec!["fit", EXAMPLE, "--controller", "passive", "--json", "--emit-toml", toml.to_str().unwrap()];
    args.extend(stops);
    args.extend([
        "--fit",
        "seat.friction.force_n=0:150",
        "--fit",
        "damper.ce_ns_m=500:2500",
        "--starts",
        "2",
    ]);
    let v = json(&ridelab(&args));
    assert!(v["residual_after"].as_f64() < v["residual_before"].as_f64());
    assert_eq!(v["starts"], 3);
    for (p, truth) in v["params"].as_array().unwrap().iter().zip([45.0, 1100.0]) {
        let (value, se) = (p["value"].as_f64().unwrap(), p["stderr"].as_f64().unwrap());
        assert!((value - truth).abs() < 3.0 * se && se < 0.05 * truth, "{p}");
        assert_eq!((p["identifiable"].as_bool(), p["at_bound"].as_bool()), (Some(true), Some(false)));
    }
    assert_eq!(v["correlation"].as_array().unwrap().len(), 2);
    let fitted = json(&ridelab(&["validate", EXAMPLE, "--config", toml.to_str().unwrap(), "--json"]));
    assert!(fitted["nrmse"].as_f64().unwrap() < 0.03, "{}", fitted["nrmse"]);
    // Refusals: a key that is not numeric, bounds the wrong way round; nothing is written.
    let bad = dir.join("bad.toml");
    for (spec, expected) in
        [("control.controller=0:1", "control.controller"), ("seat.k2_n_m=9000:4000", "LO < HI")]
    {
        let r = ridelab(&["fit", EXAMPLE, "--fit", spec, "--emit-toml", bad.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success() && err.contains(expected), "{spec}: {err}");
        assert!(!bad.exists());
    }
}
