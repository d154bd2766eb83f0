//! The `ridelab` binary as a user runs it: exit codes, JSON keys, errors that name the key.

use std::process::Command;

use crate::common::{free_port, json, ridelab, spawn_rig, temp_dir};

#[test]
fn printed_config_is_accepted_back() {
    let out = ridelab(&["config"]);
    assert!(out.status.success());
    let dir = temp_dir("config");
    let path = dir.join("s.toml");
    std::fs::write(&path, &out.stdout).unwrap();
    let again = ridelab(&["config", "--config", path.to_str().unwrap()]);
    assert_eq!(again.stdout, out.stdout);
}

#[test]
fn modes_json_has_the_documented_keys() {
    let v = json(&ridelab(&["modes", "--json"]));
    let seat = &v["seat"];
    let f: Vec<f64> =
        seat["undamped_freqs_hz"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(f.windows(2).all(|w| w[0] <= w[1]) && f.len() == 2);
    assert!(seat["modes"][0]["freq_hz"].is_f64() && seat["modes"][0]["damping_ratio"].is_f64());
    assert!(seat["transmissibility_peak"]["freq_hz"].is_f64());
    assert!(seat["transmissibility_peak"]["value"].as_f64().unwrap() > 1.0);
    assert_eq!(v["truck"]["undamped_freqs_hz"].as_array().unwrap().len(), 6);
    assert!(v["truck"]["modes"].is_array());
    assert_eq!(v["truck_two_way"]["undamped_freqs_hz"].as_array().unwrap().len(), 6);
}

#[test]
fn heavier_driver_lowers_the_first_frequency() {
    let f = |m: &str| {
        json(&ridelab(&["modes", "--json", "--driver-mass", m]))["seat"]["undamped_freqs_hz"][0]
            .as_f64()
            .unwrap()
    };
    assert!(f("65") < f("50"));
}

#[test]
fn invalid_value_names_key_and_value_and_writes_nothing() {
    let dir = temp_dir("bad");
    let path = dir.join("bad.toml");
    std::fs::write(&path, "[seat]\ndriver_mass_kg = -5\n").unwrap();
    let out_dir = dir.join("out");
    let out = ridelab(&["modes", "--config", path.to_str().unwrap(), "--out", out_dir.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("seat.driver_mass_kg must be > 0, got -5"), "{err}");
    assert!(out.stdout.is_empty());
    assert!(!out_dir.exists());
}

#[test]
fn unknown_key_missing_file_and_bad_flag_fail() {
    let dir = temp_dir("unknown");
    let path = dir.join("u.toml");
    std::fs::write(&path, "[seat]\ndriver_mass = 70\n").unwrap();
    let out = ridelab(&["modes", "--config", path.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("driver_mass"));
    let out = ridelab(&["modes", "--config", "/nonexistent/x.toml"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/x.toml"));
    let out = ridelab(&["modes", "--driver-mass", "-3"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("seat.driver_mass_kg must be > 0, got -3"));
}

#[test]
fn out_dir_gets_csv_with_units_and_summary() {
    let dir = temp_dir("out");
    let out = ridelab(&["modes", "--out", dir.to_str().unwrap()]);
    assert!(out.status.success());
    let csv = std::fs::read_to_string(dir.join("seat_transmissibility_passive.csv")).unwrap();
    assert!(csv.starts_with("freq_hz,displacement_ratio,phase_deg\n"));
    assert!(dir.join("summary.json").exists());
}

#[test]
fn surface_json_reports_designed_and_printed_c() {
    let v = json(&ridelab(&["surface", "--json"]));
    assert_eq!(v["c_designed"].as_array().unwrap().len(), 4);
    assert_eq!(v["c_used"][0].as_f64().unwrap(), -1137.63);
    assert!((v["cb_used"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    for key in ["poles_designed", "poles_used"] {
        let p = v[key].as_array().unwrap();
        assert_eq!(p.len(), 3);
        assert!(p.iter().all(|p| p["re"].as_f64().unwrap() < 0.0 && p["im"].is_f64()));
    }
    let designed = json(&ridelab(&["surface", "--json", "--design-surface"]));
    assert_eq!(designed["c_used"], designed["c_designed"]);
}

#[test]
fn surface_rejects_bad_poles_and_c() {
    for (flag, value, needle) in [
        ("--poles", "-1,-2", "3 poles"),
        ("--poles", "-1,2,-3", "left half-plane"),
        ("--poles", "-1+2i,-1-3i,-4", "conjugate"),
        ("--c", "1,2,3", "4 finite numbers"),
        ("--c", "1,2,x,4", "\"x\" is not a number"),
    ] {
        let out = ridelab(&["surface", flag, value]);
        assert!(!out.status.success(), "{flag} {value}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{flag} {value}: {err}");
    }
}

#[test]
fn the_mr_damper_levels_rise_with_the_voltage_and_the_wrong_unit_is_refused() {
    let dir = temp_dir("mr-damper");
    let d = dir.to_str().unwrap();
    let args =
        ["damper", "--damper", "mr-spencer", "--voltages", "0,1,2", "--freq", "2.5", "--amplitude", "0.015"];
    let v = json(&ridelab(&[&args[..], &["--json", "--out", d]].concat()));
    assert_eq!(
        (v["command_signal"].as_str(), v["command_unit"].as_str()),
        (Some("coil_voltage_v"), Some("V"))
    );
    let levels = v["levels"].as_array().unwrap();
    assert_eq!(levels.len(), 3);
    let max: Vec<f64> = levels.iter().map(|l| l["force_max_n"].as_f64().unwrap()).collect();
    let min: Vec<f64> = levels.iter().map(|l| l["force_min_n"].as_f64().unwrap()).collect();
    assert!(max.windows(2).all(|w| w[1] > w[0]) && min.windows(2).all(|w| w[1] < w[0]), "{max:?} {min:?}");
    assert!(min.iter().zip(&max).all(|(lo, hi)| *lo < 0.0 && *hi > 0.0));
    let csv = std::fs::read_to_string(dir.join("damper_levels.csv")).unwrap();
    assert!(csv.starts_with("coil_voltage_v,freq_hz,force_min_n,force_max_n"), "{csv}");
    let out = ridelab(&["damper", "--damper", "mr-spencer", "--fields", "1"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("use --voltages"));
    let out = ridelab(&["damper", "--damper", "mr-spencer", "--voltages", "3"]);
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("damper_test.voltages_v[0] must be in [0, 2], got 3")
    );
    let out = ridelab(&["ride", "--damper", "mr-magic"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("one of er, mr-spencer, mr-tanh, table, linear"));
}

#[test]
fn a_damper_from_a_dyno_table_is_characterised_and_rides_from_its_scenario() {
    // The scenario names its table relative to itself; the commands run from elsewhere.
    let dir = temp_dir("table-damper");
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../ridelab/tests/data/");
    for f in ["damper_table_mr.toml", "damper_table_mr.csv"] {
        std::fs::copy(format!("{data}{f}"), dir.join(f)).unwrap();
    }
    let config = dir.join("damper_table_mr.toml");
    let (c, out) = (config.to_str().unwrap(), dir.join("out"));
    let v = json(&ridelab(&[
        "damper",
        "--config",
        c,
        "--currents",
        "0,0.5,1",
        "--freq",
        "2",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]));
    assert_eq!((v["command_signal"].as_str(), v["command_unit"].as_str()), (Some("current_a"), Some("A")));
    let max: Vec<f64> =
        v["levels"].as_array().unwrap().iter().map(|l| l["force_max_n"].as_f64().unwrap()).collect();
    assert!(max.len() == 3 && max.windows(2).all(|w| w[1] > w[0]), "{max:?}");
    let csv = std::fs::read_to_string(out.join("damper_levels.csv")).unwrap();
    assert!(csv.starts_with("current_a,freq_hz,force_min_n,force_max_n"), "{csv}");
    assert!(out.join("damper_force_velocity.svg").exists());
    let err =
        String::from_utf8_lossy(&ridelab(&["damper", "--config", c, "--voltages", "1"]).stderr).to_string();
    assert!(err.contains("commanded in A (use --currents)"), "{err}");
    let ride = json(&ridelab(&["ride", "--config", c, "--duration", "5", "--json"]));
    assert!(ride["current"]["rms_a"].as_f64().unwrap() > 0.0, "{ride}");
}

#[test]
fn an_mr_damper_is_identified_from_its_loops_into_a_scenario_that_rides() {
    let dir = temp_dir("identify-mr");
    let csv = dir.join("mr.csv");
    let out = ridelab(&["identify", "--example", "mr-spencer"]);
    assert!(out.status.success());
    std::fs::write(&csv, &out.stdout).unwrap();
    let out =
        ridelab(&["identify", "damper", "--damper", "mr-spencer", csv.to_str().unwrap(), "--emit-toml"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let toml = String::from_utf8(out.stdout).unwrap();
    assert!(toml.contains("model = \"mr-spencer\"") && toml.contains("[damper.mr_spencer]"), "{toml}");
    let cfg = dir.join("mr.toml");
    std::fs::write(&cfg, toml).unwrap();
    let v = json(&ridelab(&["ride", "--config", cfg.to_str().unwrap(), "--duration", "10", "--json"]));
    assert!(v["coil_voltage"]["rms_v"].as_f64().unwrap() > 0.0, "{v}");
}

#[test]
fn occupants_answer_with_their_apparent_mass_and_the_ride_gains_a_head() {
    let dir = temp_dir("occupant");
    let d = dir.to_str().unwrap();
    let v = json(&ridelab(&["occupant", "--model", "wan-schimmels", "--json", "--out", d]));
    for k in [
        "apparent_mass_peak_kg",
        "apparent_mass_peak_hz",
        "apparent_mass_0p5hz_kg",
        "stht_peak",
        "stht_peak_hz",
        "moving_mass_kg",
    ] {
        assert!(v[k].is_f64(), "{k}: {v}");
    }
    assert_eq!((v["unverified"].as_bool(), v["mass_source"].as_str()), (Some(true), Some("published")));
    for name in ["occupant_response.csv", "occupant_apparent_mass.svg", "occupant_stht.svg"] {
        assert!(dir.join(name).exists(), "{name}");
    }
    let v = json(&ridelab(&["occupant", "--model", "fairley-griffin", "--mass", "70", "--json"]));
    assert!(v["stht_peak"].is_null() && v["stht_peak_hz"].is_null());
    assert!((v["apparent_mass_0p5hz_kg"].as_f64().unwrap() / 70.0 - 1.0).abs() < 0.02, "{v}");
    let v = json(&ridelab(&["ride", "--occupant", "boileau-rakheja", "--duration", "20", "--json"]));
    assert!(v["head"]["rms_m_s2"].as_f64().unwrap() > 0.0, "{v}");
    let v = json(&ridelab(&["ride", "--duration", "20", "--json"]));
    assert!(v.get("head").is_none(), "the paper's rigid driver has no head");
    let out = ridelab(&["reproduce", "--quick", "--occupant", "wan-schimmels", "--out", d]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("er / rigid for reproduce"));
    let out = ridelab(&["ride", "--occupant", "custom"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("seat.custom_occupant must be given"));
}

#[test]
fn rig_tests_write_data_plots_and_json() {
    let dir = temp_dir("rig");
    let d = dir.to_str().unwrap();
    let v = json(&ridelab(&["damper", "--json", "--out", &format!("{d}/damper")]));
    let f = v["controllable_force_n"].as_array().unwrap();
    assert!(f.iter().all(|x| x["command"].is_f64() && x["force_n"].is_f64()));
    assert_eq!(v["command_signal"], "field_kv_mm");
    assert!(v["peaks"].as_array().unwrap().len() >= 6);
    for name in ["damper_loops.csv", "damper_peaks.csv", "damper_peak_force.svg", "damper_field_force.svg"] {
        assert!(dir.join("damper").join(name).exists(), "{name}");
    }

    let v = json(&ridelab(&[
        "sine",
        "--freq",
        "1.6",
        "--amplitude",
        "0.02",
        "--controller",
        "smc",
        "--json",
        "--out",
        &format!("{d}/sine"),
    ]));
    for key in ["q2_amplitude_m", "accel_amplitude_m_s2", "field_rms_kv_mm", "field_saturated_fraction"] {
        assert!(v[key].is_f64(), "{key}");
    }
    assert!(v["field_rms_kv_mm"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(dir.join("sine/sine_history.csv")).unwrap();
    assert!(csv.starts_with(
        "time_s,q0_m,passive_q2_m,passive_accel_m_s2,smc_q2_m,smc_accel_m_s2,smc_field_kv_mm\n"
    ));
    let svg = std::fs::read_to_string(dir.join("sine/sine_displacement.svg")).unwrap();
    for label in ["platform q0", "passive q2 (field off)", "smc q2"] {
        assert!(svg.contains(label), "Fig. 7's displacement shows {label}");
    }

    let cfg = dir.join("short.toml");
    std::fs::write(&cfg, "[transmissibility]\npoints = 6\n[durability]\nduration_s = 30\n").unwrap();
    let c = cfg.to_str().unwrap();
    let v = json(&ridelab(&[
        "transmissibility",
        "--config",
        c,
        "--controller",
        "skyhook",
        "--json",
        "--out",
        &format!("{d}/tr"),
    ]));
    assert_eq!(v["freq_hz"].as_array().unwrap().len(), 6);
    assert_eq!(v["displacement"].as_array().unwrap().len(), 6);
    assert_eq!(v["acceleration"].as_array().unwrap().len(), 6);
    assert!(v["peak"]["freq_hz"].is_f64() && v["peak"]["displacement"].is_f64());
    assert!(dir.join("tr/transmissibility_displacement.svg").exists());

    let v = json(&ridelab(&["durability", "--config", c, "--json", "--out", &format!("{d}/dur")]));
    assert!(v["passive"]["temp_end_c"].as_f64().unwrap() > 25.0);
    assert!(dir.join("dur/durability_smc.csv").exists() && dir.join("dur/durability_amplitude.png").exists());
    let svg = std::fs::read_to_string(dir.join("dur/durability_amplitude.svg")).unwrap();
    assert!(svg.contains("after 10 s") && svg.contains("axis not from 0"), "Fig. 8 says what it leaves out");
}

#[test]
fn bad_controller_and_bad_frequency_are_named() {
    let out = ridelab(&["sine", "--controller", "pid"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("pid") && err.contains("skyhook-onoff"), "{err}");
    let out = ridelab(&["sine", "--freq", "-1"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("sine.freq_hz must be > 0, got -1"));
}

#[test]
fn comfort_of_a_csv_and_its_errors() {
    let dir = temp_dir("comfort");
    let good = dir.join("good.csv");
    let mut text = String::from("time_s,accel_z_m_s2\n");
    for i in 0..5000 {
        let t = i as f64 / 500.0;
        text.push_str(&format!("{t},{}\n", (2.0 * std::f64::consts::PI * 4.0 * t).sin()));
    }
    std::fs::write(&good, &text).unwrap();
    let v = json(&ridelab(&["comfort", good.to_str().unwrap(), "--json"]));
    for key in ["aw_m_s2", "rms_m_s2", "mtvv_m_s2", "vdv_m_s175", "crest_factor"] {
        assert!(v[key].is_f64(), "{key}");
    }
    assert!(v["comfort"].is_string());
    // 4 Hz sine of amplitude 1: a_w = |Wk(4)|/√2 = 0.967/√2 (Table 3).
    assert!((v["aw_m_s2"].as_f64().unwrap() - 0.967 / 2f64.sqrt()).abs() < 0.01);
    for (content, needle) in [
        ("time_s,accel_z_m_s2\n0,1\n0.002,x\n", ":3: column \"accel_z_m_s2\": \"x\" is not a number"),
        ("time_s,accel_z_m_s2\n0,1\n0.002,1\n0.001,1\n", ":4: time_s does not increase"),
        ("time_s,accel_z_m_s2\n0,1\n0.002,1\n0.005,1\n", ":4: time_s is not uniformly sampled"),
        ("time_s,speed\n0,1\n0.002,1\n", "no acceleration column"),
        ("time_s,accel_z_m_s2\n0,1\n0.002,1\n0.004,1\n", "too short"),
        ("time_s,accel_z_m_s2\n0,1\n0.002\n", ":3:"),
    ] {
        let p = dir.join("bad.csv");
        std::fs::write(&p, content).unwrap();
        let out = ridelab(&["comfort", p.to_str().unwrap()]);
        assert!(!out.status.success(), "{content}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{content}: {err}");
    }
}

#[test]
fn weighting_table_json() {
    let v = json(&ridelab(&["weighting", "Wk", "--json"]));
    let f = v["freq_hz"].as_array().unwrap();
    let k = v["factor"].as_array().unwrap();
    assert_eq!(f.len(), k.len());
    let i = f.iter().position(|x| x.as_f64() == Some(6.3)).unwrap();
    assert!((k[i].as_f64().unwrap() - 1.054).abs() < 0.005);
    assert!(!ridelab(&["weighting", "Wz"]).status.success());
}

#[test]
fn ride_json_has_the_documented_blocks_and_is_deterministic() {
    let args = [
        "ride",
        "--road",
        "paved",
        "--duration",
        "20",
        "--seed",
        "3",
        "--controller",
        "smc",
        "--compare",
        "passive",
        "--json",
    ];
    let v = json(&ridelab(&args));
    for block in [&v, &v["compare"]] {
        for path in [
            ("cushion", "rms_m_s2"),
            ("cushion", "aw_m_s2"),
            ("cushion", "vdv_m_s175"),
            ("floor", "rms_m_s2"),
            ("travel", "rms_m"),
            ("field", "rms_kv_mm"),
            ("road", "sample_variance_m2"),
            ("fdp_1h", "max_ratio"),
            ("fdp_1h", "freq_hz"),
        ] {
            assert!(block[path.0][path.1].is_f64(), "{path:?}");
        }
        assert!(block["travel"]["end_stop_hits"].is_u64());
    }
    assert_eq!(v["compare"]["controller"], "passive");
    let again = ridelab(&args);
    assert_eq!(again.stdout, ridelab(&args).stdout);
}

#[test]
fn ride_writes_psd_plot_and_history_and_rejects_bad_roads() {
    let dir = temp_dir("ride");
    let out = ridelab(&[
        "ride",
        "--road",
        "bump:0.05:0.5",
        "--speed",
        "10",
        "--duration",
        "5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["cushion_psd.csv", "cushion_psd.svg", "cushion_psd.png", "history_smc.csv"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    for bad in ["1e-6", "0:1", "1:0.5", "a:b"] {
        let out = ridelab(&["ride", "--duration", "1", "--psd-range", bad]);
        assert!(!out.status.success(), "{bad}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("--psd-range") && err.contains(bad), "{bad}: {err}");
    }
    // A range whose end ticks neither the default y-axis (decades up to ≈ 1.5) nor the frequency axis
    // (0.5–100 Hz) has: 0.02 and 200 appear only when the range is applied.
    let ranged = temp_dir("ride_range");
    let args = ["ride", "--duration", "5", "--psd-range", "2e-2:3e2", "--out", ranged.to_str().unwrap()];
    assert!(ridelab(&args).status.success());
    let svg = std::fs::read_to_string(ranged.join("cushion_psd.svg")).unwrap();
    for label in ["\n0.02\n", "\n200\n"] {
        assert!(svg.contains(label), "the y-axis is ticked at {label:?}, the ends the user set");
    }
    let profile = dir.join("profile.csv");
    std::fs::write(&profile, "distance_m,elevation_m\n0,0\n50,0.01\n100,0\n200,0.02\n").unwrap();
    let road = format!("file:{}", profile.display());
    assert!(ridelab(&["ride", "--road", &road, "--speed", "10", "--duration", "5"]).status.success());
    for (road, needle) in [
        ("gravel", "\"gravel\""),
        ("iso8608:C", "ride.speed_m_s must be > 0"),
        ("file:/nonexistent.csv", "/nonexistent.csv"),
    ] {
        let out = ridelab(&["ride", "--road", road, "--duration", "5"]);
        assert!(!out.status.success(), "{road}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(needle),
            "{road}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

fn repo_file(rel: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(rel)
}

#[test]
fn shipped_examples_are_what_example_writes_and_give_back_the_paper() {
    for (kind, keys) in [
        ("fluid", vec![("alpha_pa", 35.19), ("chi", 1.5)]),
        ("spring", vec![("ks_n_m", 6300.0)]),
        ("cushion", vec![("k2_n_m", 8228.78), ("c2_ns_m", 152.8)]),
        ("damper", vec![("ke_n_m", 1114.86), ("ce_ns_m", 1429.84), ("chi", 1.5)]),
    ] {
        let shipped = repo_file(&format!("examples/data/{kind}.csv"));
        let out = ridelab(&["identify", "--example", kind]);
        assert!(out.status.success());
        assert_eq!(out.stdout, std::fs::read(&shipped).unwrap(), "{kind}: examples/data is stale");
        let v = json(&ridelab(&["identify", kind, shipped.to_str().unwrap(), "--json"]));
        assert!(v["r2"].as_f64().unwrap() > 0.99);
        for (k, truth) in keys {
            let (est, se) = (v[k].as_f64().unwrap(), v[format!("{k}_stderr")].as_f64().unwrap());
            assert!((est - truth).abs() < 4.0 * se, "{kind} {k}: {est} ± {se} vs {truth}");
        }
    }
    let toml = ridelab(&[
        "identify",
        "cushion",
        repo_file("examples/data/cushion.csv").to_str().unwrap(),
        "--emit-toml",
    ]);
    let text = String::from_utf8(toml.stdout).unwrap();
    assert!(text.contains("[seat]\nk2_n_m = "), "{text}");
    let dir = temp_dir("idtoml");
    let path = dir.join("frag.toml");
    std::fs::write(&path, &text).unwrap();
    assert!(
        ridelab(&["modes", "--config", path.to_str().unwrap()]).status.success(),
        "the fragment is a valid scenario"
    );
}

#[test]
fn identify_errors_name_file_line_and_problem() {
    let dir = temp_dir("idbad");
    for (kind, content, needle) in [
        ("spring", "deflection_m,force\n0,0\n0.01,63\n0.02,126\n", "no column 'force_n'"),
        ("spring", "deflection_m,force_n\n0,0\n0.01,x\n", ":3: column \"force_n\": \"x\" is not a number"),
        (
            "spring",
            "deflection_m,force_n\n0,0\n0.01,NaN\n",
            ":3: column \"force_n\": \"NaN\" is not a finite number",
        ),
        ("spring", "deflection_m,force_n\n0,0\n0.01,63\n", "number of points"),
        (
            "fluid",
            "field_kv_mm,shear_rate_1_s,shear_stress_pa\n1,10,40\n1,20,41\n1,30,42\n1,40,43\n",
            "field_kv_mm",
        ),
        ("cushion", "time_s,displacement_m,force_n\n0,0,0\n0.001,0.001,1\n", "samples"),
    ] {
        let p = dir.join(format!("{kind}.csv"));
        std::fs::write(&p, content).unwrap();
        let out = ridelab(&["identify", kind, p.to_str().unwrap()]);
        assert!(!out.status.success(), "{content}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle) && err.contains(&format!("{kind}.csv")), "{content}: {err}");
    }
}

#[test]
fn reproduce_quick_writes_a_report_holding_every_figure() {
    let dir = temp_dir("reproduce");
    let v = json(&ridelab(&["reproduce", "--quick", "--json", "--out", dir.to_str().unwrap()]));
    let figures = v["figures"].as_array().unwrap();
    assert!(figures.len() >= 15, "{} figures", figures.len());
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert_eq!(html.matches("<figure>").count(), figures.len());
    for f in figures {
        let svg = std::path::Path::new(f.as_str().unwrap());
        assert!(svg.exists() && svg.with_extension("png").exists(), "{svg:?}");
    }
    for fig in
        ["fig2b", "fig4", "fig6_50kg", "fig6_65kg", "fig7", "fig8", "fig11_asphalt_50kg", "fig11_paved_65kg"]
    {
        assert!(dir.join(fig).is_dir(), "{fig}");
    }
    let audit = v["audit"].as_array().unwrap();
    assert!(audit
        .iter()
        .any(|r| r["statement"].as_str().unwrap().contains("sliding poles") && r["verdict"] == "differs"));
    assert!(html.contains("Parameters used") && !html.contains("src=\"http"));
    assert!(html.contains("What control buys") && dir.join("study/study_front.svg").exists());
    study_rows_are_reproduced_by_their_commands(&dir, &v["study"]);
}

/// Every row of the design study: the `compare` command its scenario file names gives the row's
/// mean a_w and travel over the study's grid to 1e-9, the MR damper's row (scalar path) too.
fn study_rows_are_reproduced_by_their_commands(dir: &std::path::Path, study: &serde_json::Value) {
    let rows = study["rows"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["design"].as_str().unwrap()).collect();
    for must in ["paper-passive", "paper-smc", "best-passive", "skyhook-paper-geometry", "skyhook-mr"] {
        assert!(names.contains(&must), "{must} not in {names:?}");
    }
    for row in rows {
        let command = row["reproduce"].as_str().unwrap();
        let toml = std::fs::read_to_string(dir.join(row["toml"].as_str().unwrap())).unwrap();
        assert!(toml.contains(command), "{}: the file's header names its command", row["design"]);
        let args: Vec<String> = command
            .split(' ')
            .skip(1)
            .map(|a| a.replace("study/", &format!("{}/study/", dir.display())))
            .chain(["--json".to_string()])
            .collect();
        let out = json(&ridelab(&args.iter().map(String::as_str).collect::<Vec<_>>()));
        let controller = row["searched"]["controller"].as_str().unwrap();
        let mine: Vec<&serde_json::Value> =
            out["rows"].as_array().unwrap().iter().filter(|r| r["controller"] == controller).collect();
        let mean = |k: &str| mine.iter().map(|r| r[k].as_f64().unwrap()).sum::<f64>() / mine.len() as f64;
        for k in ["aw_m_s2", "travel_rms_m"] {
            let want = row["searched"][k].as_f64().unwrap();
            assert!((mean(k) - want).abs() <= 1e-9 * want, "{}: {k} {} vs {want}", row["design"], mean(k));
        }
    }
    let gain = &study["gain"];
    assert!(gain["over_best_passive"].as_f64().unwrap() < 1.0, "{gain}");
}

#[test]
fn compare_is_deterministic_and_thread_count_independent() {
    let args = |threads: &str| {
        vec![
            "compare",
            "--controllers",
            "passive,skyhook,smc",
            "--roads",
            "asphalt,paved",
            "--driver-masses",
            "50",
            "--seeds",
            "2",
            "--duration",
            "10",
            "--json",
            "--threads",
        ]
        .into_iter()
        .map(String::from)
        .chain(std::iter::once(threads.to_string()))
        .collect::<Vec<_>>()
    };
    let run = |t: &str| {
        let a = args(t);
        let refs: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
        ridelab(&refs)
    };
    let (one, all) = (run("1"), run("0"));
    assert!(one.status.success());
    assert_eq!(one.stdout, all.stdout);
    let v: serde_json::Value = serde_json::from_slice(&one.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2 * 2 * 3);
    let summary = v["summary"].as_array().unwrap();
    assert_eq!(summary.len(), 2 * 3, "one per controller and road");
    let smc_paved: Vec<f64> = rows
        .iter()
        .filter(|r| r["controller"] == "smc" && r["road"] == "paved")
        .map(|r| r["aw_m_s2"].as_f64().unwrap())
        .collect();
    let s = summary.iter().find(|s| s["controller"] == "smc" && s["road"] == "paved").unwrap();
    assert_eq!(s["aw_m_s2"]["mean"].as_f64().unwrap(), (smc_paved[0] + smc_paved[1]) / 2.0);
    assert_eq!(s["aw_m_s2"]["max"].as_f64().unwrap(), smc_paved[0].max(smc_paved[1]));
    for r in rows {
        for k in ["aw_m_s2", "vdv_m_s175", "rms_m_s2", "travel_rms_m", "field_mean_kv_mm", "aw_rel_passive"] {
            assert!(r[k].is_f64(), "{k}");
        }
    }
    let out = ridelab(&["compare", "--controllers", "smc,pid"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("\"pid\""));
}

#[test]
fn hil_loopback_against_the_emulator_process() {
    let port = free_port();
    let mut rig = spawn_rig(port);
    let dir = temp_dir("hil");
    let out = ridelab(&[
        "hil",
        "--rig",
        &format!("udp://127.0.0.1:{port}"),
        "--road",
        "paved",
        "--duration",
        "2",
        "--as-fast-as-possible",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let _ = rig.kill();
    let _ = rig.wait();
    let v = json(&out);
    for k in ["p50", "p99", "max"] {
        assert!(v["timing"]["period_jitter_us"][k].is_f64(), "{k}");
    }
    assert!(v["timing"]["deadline_misses"].is_u64());
    assert_eq!(v["ticks"].as_u64().unwrap(), 7000);
    for k in ["lost", "malformed", "late"] {
        assert_eq!(v["faults"][k].as_u64(), Some(0), "{k}");
    }
    assert_eq!(v["failsafe"], false);
    assert!(v["cushion"]["aw_m_s2"].as_f64().unwrap() > 0.1);
    let log = std::fs::read_to_string(dir.join("hil_log.csv")).unwrap();
    assert!(log.starts_with("tick,time_s,jitter_us,"));
    assert_eq!(log.lines().count(), 7001);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("5 s run-in + 2 s evaluated at 1000 Hz = 7000 ticks"),
        "the run length is said: {err}"
    );
    for fig in ["hil_cushion_accel", "hil_field", "hil_travel", "hil_jitter"] {
        for ext in ["svg", "png"] {
            assert!(dir.join(format!("{fig}.{ext}")).exists(), "{fig}.{ext}");
        }
    }
}

#[test]
fn hil_watchdog_fires_when_the_emulator_is_killed() {
    let port = free_port();
    let mut rig = spawn_rig(port);
    let dir = temp_dir("watchdog");
    let child = Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args([
            "hil",
            "--rig",
            &format!("udp://127.0.0.1:{port}"),
            "--duration",
            "20",
            "--json",
            "--out",
            dir.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    rig.kill().unwrap();
    let _ = rig.wait();
    let out = child.wait_with_output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("watchdog"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["failsafe"], true);
    assert!(v["faults"]["lost"].as_u64().unwrap() >= 50);
    let log = std::fs::read_to_string(dir.join("hil_log.csv")).unwrap();
    let last = log.lines().last().unwrap();
    assert!(last.ends_with(",1"), "the log ends with the fail-safe ramp: {last}");
    assert!(log.lines().count() > 1000);
}

#[test]
fn hil_rejects_a_zero_watchdog_a_missing_cpu_and_a_bad_priority() {
    for (args, says) in [
        (&["--watchdog", "0"][..], "--watchdog must be 1 to 1000 periods (1 s at 1000 Hz), got 0"),
        (
            &["--watchdog", "4294967295"][..],
            "--watchdog must be 1 to 1000 periods (1 s at 1000 Hz), got 4294967295",
        ),
        (&["--rate", "1e9"][..], "--rate must be > 0 and at most 20000 Hz, got 1000000000.0"),
        (&["--pin-cpu", "100000"][..], "--pin-cpu 100000: no CPU 100000 (this machine has 0"),
        (&["--rt-priority", "0"][..], "--rt-priority 0: priority must be 1–99, got 0"),
        (&["--rt-priority", "100"][..], "--rt-priority 100: priority must be 1–99, got 100"),
    ] {
        let out = ridelab(
            &[&["hil", "--rig", "sim", "--duration", "1", "--as-fast-as-possible"][..], args].concat(),
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(says), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}: no partial output");
    }
}

#[test]
fn hil_rejects_a_bad_rig_and_two_way_coupling() {
    let out = ridelab(&["hil", "--rig", "tcp://x", "--duration", "1"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--rig must be"));
    let dir = temp_dir("twoway");
    let cfg = dir.join("t.toml");
    std::fs::write(&cfg, "[truck]\ncoupling = \"two-way\"\n").unwrap();
    let out =
        ridelab(&["hil", "--config", cfg.to_str().unwrap(), "--duration", "1", "--as-fast-as-possible"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("two-way"));
}

#[test]
fn fmu_is_a_zip_with_the_model_description_the_binary_and_the_scenario() {
    let dir = temp_dir("fmu");
    let path = dir.join("seat.fmu");
    let v = json(&ridelab(&["fmu", path.to_str().unwrap(), "--controller", "skyhook", "--json"]));
    assert_eq!(v["controller"], "skyhook");
    assert_eq!(v["outputs"].as_array().unwrap().len(), 7);
    let bytes = std::fs::read(&path).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    for entry in ["modelDescription.xml", "binaries/linux64/ridelab_seat.so", "resources/scenario.toml"] {
        assert!(text.contains(entry), "{entry} missing");
    }
    let out = ridelab(&["fmu", dir.join("seat.zip").to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("must end in .fmu"));
}

#[test]
fn cosim_replays_a_floor_file_and_names_a_bad_step() {
    let dir = temp_dir("cosim");
    let good = dir.join("floor.csv");
    let rows: String = (0..=2000).map(|k| format!("{},{},0\n", k as f64 * 1e-3, 0.01)).collect();
    std::fs::write(&good, format!("time_s,floor_m,floor_velocity_m_s\n{rows}")).unwrap();
    let v = json(&ridelab(&["cosim", good.to_str().unwrap(), "--controller", "passive", "--json"]));
    // A floor lifted by 10 mm and held: the seat settles 10 mm up.
    assert!((v["q2_range_m"][1].as_f64().unwrap() - 0.01).abs() < 2e-3, "{v}");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "time_s,floor_m,floor_velocity_m_s\n0,0,0\n0.0015,0,0\n").unwrap();
    let out = ridelab(&["cosim", bad.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.csv:3") && err.contains("whole multiple"), "{err}");
}

/// The designed SMC and the clipped LQR are chosen by name, tuned from the scenario, and an LQR
/// whose force costs everything (u_ref → 0) is the passive seat.
#[test]
fn designed_controllers_are_chosen_and_tuned_from_the_scenario() {
    let dir = temp_dir("lqr");
    let aw = |args: &[&str]| {
        let mut all = vec!["ride", "--road", "paved", "--duration", "20", "--json"];
        all.extend_from_slice(args);
        let s = json(&ridelab(&all));
        (s["controller"].as_str().unwrap().to_string(), s["cushion"]["aw_m_s2"].as_f64().unwrap())
    };
    let (_, passive) = aw(&["--controller", "passive"]);
    let (name, lqr) = aw(&["--controller", "lqr"]);
    assert_eq!(name, "lqr");
    assert!(lqr < passive, "lqr {lqr} vs passive {passive}");
    let costly = dir.join("costly.toml");
    std::fs::write(&costly, "[control]\ncontroller = \"lqr\"\n[control.lqr]\nforce_ref_n = 1e-4\n").unwrap();
    let (name, off) = aw(&["--config", costly.to_str().unwrap()]);
    assert_eq!(name, "lqr");
    assert!((off - passive).abs() <= 1e-6 * passive, "{off} vs passive {passive}");
    let designed = dir.join("designed.toml");
    std::fs::write(&designed, "[control]\ncontroller = \"smc-designed\"\n").unwrap();
    let (name, smc) = aw(&["--config", designed.to_str().unwrap()]);
    assert_eq!(name, "smc-designed");
    assert!(smc.is_finite() && smc > 0.0);
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[control.lqr]\nforce_ref_n = 0\n").unwrap();
    let out = ridelab(&["ride", "--config", bad.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("control.lqr.force_ref_n must be > 0, got 0"), "{err}");
}

#[test]
fn set_takes_any_key_and_named_flags_win_and_say_so() {
    let by_flag = json(&ridelab(&["sine", "--driver-mass", "65", "--duration", "4", "--json"]));
    let by_set =
        json(&ridelab(&["sine", "--set", "seat.driver_mass_kg=65", "--set", "sine.duration_s=4", "--json"]));
    assert_eq!(by_flag, by_set, "--set KEY=VALUE is the named flag's key");
    let out = ridelab(&[
        "sine",
        "--set",
        "seat.driver_mass_kg=80",
        "--driver-mass",
        "65",
        "--duration",
        "4",
        "--json",
    ]);
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("note: --driver-mass 65 wins over --set seat.driver_mass_kg=80"), "{stderr}");
    let won: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(won, by_flag);
    let named = json(&ridelab(&[
        "ride",
        "--road",
        "paved",
        "--duration",
        "2",
        "--set",
        "control.controller=skyhook",
        "--json",
    ]));
    assert_eq!(named["controller"], "skyhook", "a name is read as the key's type");
    for (args, says) in [
        (
            vec!["modes", "--set", "seat.nope=1"],
            "--set seat.nope=1: scenario key must be a key of `ridelab config`, got \"seat.nope\"",
        ),
        (vec!["modes", "--set", "seat.k2_n_m=soft"], "seat.k2_n_m must be a number, got \"soft\""),
        (vec!["modes", "--set", "seat.k2_n_m"], "--set must be KEY=VALUE"),
        (vec!["modes", "--driver-mass", "-5"], "--driver-mass: seat.driver_mass_kg must be > 0, got -5"),
    ] {
        let out = ridelab(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && stderr.contains(says), "{args:?}: {stderr}");
    }
}

#[test]
fn modelled_end_stops_report_their_penetration_and_force_beside_the_hits() {
    let stops = ["--set", "seat.end_stops.model=hunt-crossley", "--set", "ride.travel_limit_m=0.01"];
    let with = |args: &[&str]| json(&ridelab(&[args, &stops[..], &["--json"]].concat()));
    let v = with(&["ride", "--road", "paved", "--duration", "20"]);
    let t = &v["travel"];
    let (depth, force) = (
        t["end_stops"]["max_penetration_m"].as_f64().unwrap(),
        t["end_stops"]["peak_force_n"].as_f64().unwrap(),
    );
    assert!(t["end_stop_hits"].as_u64().unwrap() > 0 && depth > 0.0 && force > 0.0, "{t}");
    // The buffers hold the travel: beyond the gap by no more than the deepest penetration.
    assert!((t["max_abs_m"].as_f64().unwrap() - 0.01 - depth).abs() < 1e-3, "{t}");
    let v = with(&["sine", "--amplitude", "0.02", "--duration", "6"]);
    assert!(v["end_stops"]["peak_force_n"].as_f64().unwrap() > 0.0, "{v}");
    let v = with(&["seat-test", "--class", "EM3", "--duration", "10"]);
    for m in v["masses"].as_array().unwrap() {
        assert!(
            m["end_stops"]["max_penetration_m"].is_f64()
                && m["passive"]["end_stops"]["peak_force_n"].is_f64(),
            "{m}"
        );
    }
    // Counted only (the default), nothing new is reported.
    let v = json(&ridelab(&["ride", "--duration", "10", "--json"]));
    assert!(v["travel"].get("end_stops").is_none(), "{v}");
}
