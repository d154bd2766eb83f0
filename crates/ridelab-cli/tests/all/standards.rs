//! The seat-test standards as a user runs them: `spectrum`, `seat-test`, `comfort` over a working
//! day and ISO 2631-5, and rides over shocks.

use crate::common::{json, ridelab, temp_dir};

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn spectrum_reports_the_class_and_writes_a_drift_free_drive_within_the_stroke() {
    let v = json(&ridelab(&["spectrum", "EM3", "--json"]));
    for key in ["psd_peak_hz", "psd_peak_m2_s4_hz", "rms_m_s2", "aw_m_s2"] {
        assert!(v[key].is_f64(), "{key}");
    }
    assert_eq!(f(&v["rms_m_s2"]), 1.73);
    assert!((f(&v["signal"]["band_rms_m_s2"]) - 1.73).abs() < 1e-9);
    // The measured a_w of the signal is the PSD's within the scatter of 180 s.
    assert!((f(&v["signal"]["aw_m_s2"]) / f(&v["aw_m_s2"]) - 1.0).abs() < 0.03);
    assert_eq!(v["g0_consistent"], true);
    // EM7's G0 repeats AG1's and misses its own target: said, not hidden.
    let em7 = json(&ridelab(&["spectrum", "em7", "--json"]));
    assert_eq!(em7["g0_consistent"], false);
    assert!(f(&em7["rms_m_s2"]) / f(&em7["g0_band_rms_m_s2"]) > 1.04);
    let text = String::from_utf8(ridelab(&["spectrum", "EM7"]).stdout).unwrap();
    assert!(text.contains("INCONSISTENT"), "{text}");

    let dir = temp_dir("spectrum");
    let drive = dir.join("drive.csv");
    let out =
        ridelab(&["spectrum", "EM6", "--duration", "30", "--drive-out", drive.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&drive).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), "time_s,displacement_m,velocity_m_s,accel_m_s2");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|x| x.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 30_000);
    // Starts and ends at rest: a rig replays it from its mid position without drift.
    assert_eq!(&rows[0][1..3], &[0.0, 0.0]);
    let last = rows.last().unwrap();
    assert!(last[1].abs() < 1e-9 && last[2].abs() < 1e-6, "{last:?}");

    // A rig too short for the signal is refused, naming the flag, and nothing is written.
    let short = dir.join("short.csv");
    let out = ridelab(&["spectrum", "EM7", "--stroke-m", "0.01", "--drive-out", short.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--stroke-m"));
    assert!(!short.exists());
    let out = ridelab(&["spectrum", "EM10"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("EM1, EM2"));
}

#[test]
fn seat_test_gives_seat_for_both_test_persons_and_the_damping_peak() {
    let v = json(&ridelab(&[
        "seat-test",
        "--class",
        "EM3",
        "--controller",
        "skyhook",
        "--duration",
        "60",
        "--json",
    ]));
    assert!(f(&v["input"]["rms_m_s2"]) > 1.72 && v["input"]["aw_m_s2"].is_f64());
    let masses = v["masses"].as_array().unwrap();
    assert_eq!(masses.iter().map(|m| f(&m["driver_mass_kg"])).collect::<Vec<_>>(), vec![55.0, 98.0]);
    for m in masses {
        let runs: Vec<f64> = m["runs"].as_array().unwrap().iter().map(f).collect();
        assert_eq!(runs.len(), 3);
        assert!((runs.iter().sum::<f64>() / 3.0 - f(&m["seat_value"])).abs() < 1e-12);
        assert!(m["seat_value_linear_prediction"].is_f64());
        assert!(m["passive"]["seat_value"].is_f64());
    }
    let d = &v["damping_test"];
    assert_eq!(f(&d["mass_kg"]), 75.0);
    assert!(f(&d["peak_transmissibility"]) > 1.0 && f(&d["peak_hz"]) > 0.5);
    assert!(v["acceptance"]["seat_pass"].is_null());

    // One test person; limits given: pass/fail is printed.
    let v = json(&ridelab(&[
        "seat-test",
        "--class",
        "EM6",
        "--controller",
        "passive",
        "--driver-mass",
        "75",
        "--duration",
        "30",
        "--seat-limit",
        "10",
        "--damping-limit",
        "0.5",
        "--json",
    ]));
    assert_eq!(v["masses"].as_array().unwrap().len(), 1);
    assert!(v["masses"][0].get("passive").is_none());
    assert_eq!(v["acceptance"]["seat_pass"], true);
    assert_eq!(v["acceptance"]["damping_pass"], false);
    for (args, needle) in [
        (vec!["seat-test", "--class", "EM3", "--seat-limit", "-1"], "--seat-limit"),
        (vec!["seat-test", "--class", "EM3", "--duration", "0"], "seat_test.duration_s"),
        (vec!["seat-test", "--class", "XX1"], "class"),
        (vec!["seat-test", "--class", "EM3", "--duration", "6000"], "seat_test.runs × seat_test.duration_s"),
    ] {
        let out = ridelab(&args);
        assert!(!out.status.success(), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains(needle), "{args:?}");
    }
}

/// A record of `secs` s at 1 kHz: a 2 Hz sine of `amp` m/s² with a 20 m/s² half-sine shock a second.
fn record(dir: &std::path::Path, name: &str, amp: f64, secs: usize) -> String {
    let mut t = String::from("time_s,accel_z_m_s2\n");
    for i in 0..secs * 1000 {
        let s = i as f64 / 1000.0;
        let phase = s.fract();
        let shock = if phase < 0.05 { 20.0 * (std::f64::consts::PI * phase / 0.05).sin() } else { 0.0 };
        t.push_str(&format!("{s},{}\n", amp * (2.0 * std::f64::consts::PI * 2.0 * s).sin() + shock));
    }
    let p = dir.join(name);
    std::fs::write(&p, t).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn a_working_day_of_parts_adds_up_and_iso2631_5_follows_annex_c() {
    let dir = temp_dir("standards-comfort");
    let (a, b) = (record(&dir, "a.csv", 1.0, 20), record(&dir, "b.csv", 0.3, 20));
    let one = |file: &str, hours: &str| json(&ridelab(&["comfort", file, "--exposure-h", hours, "--json"]));
    let (va, vb) = (one(&a, "2"), one(&b, "6"));
    let day = json(&ridelab(&["comfort", &format!("{a}:2"), &format!("{b}:6"), "--json"]));
    // A(8)² and VDV⁴ add over the parts.
    let a8 = (f(&va["a8"]["a8_m_s2"]).powi(2) + f(&vb["a8"]["a8_m_s2"]).powi(2)).sqrt();
    assert!((f(&day["a8"]["a8_m_s2"]) - a8).abs() < 1e-12);
    let vdv = (f(&va["a8"]["vdv_day_m_s175"]).powi(4) + f(&vb["a8"]["vdv_day_m_s175"]).powi(4)).powf(0.25);
    assert!((f(&day["a8"]["vdv_day_m_s175"]) - vdv).abs() < 1e-9);
    assert_eq!(f(&day["a8"]["exposure_h"]), 8.0);
    assert_eq!(day["exposures"].as_array().unwrap().len(), 2);
    for key in ["above_action", "above_limit", "vdv_above_action", "vdv_above_limit"] {
        assert!(day["a8"][key].is_boolean(), "{key}");
    }
    assert!(["below", "within", "above"].contains(&day["a8"]["hgcz"].as_str().unwrap()));

    let v = json(&ridelab(&[
        "comfort",
        &a,
        "--iso2631-5",
        "--exposure-h",
        "8",
        "--sex",
        "female",
        "--start-age",
        "25",
        "--years",
        "20",
        "--days-per-year",
        "220",
        "--json",
    ]));
    let s = &v["iso2631_5"];
    // 20 shocks over 20 s, each one peak of the spine; D_zd = D_z·(8 h/20 s)^⅙, S_d = 0.025·D_zd.
    assert!(s["peaks"].as_u64().unwrap() >= 20);
    let dzd = f(&s["dz_m_s2"]) * (8.0f64 * 3600.0 / 20.0).powf(1.0 / 6.0);
    assert!((f(&s["dzd_m_s2"]) - dzd).abs() < 1e-9 * dzd);
    assert!((f(&s["sd_mpa"]) - 0.025 * dzd).abs() < 1e-12);
    let p = f(&s["injury_probability"]);
    assert!((1.0 - (-(f(&s["r_factor"]) / 0.959f64).powf(3.709)).exp() - p).abs() < 1e-12);

    for (args, needle) in [
        (vec!["comfort".to_string(), format!("{a}:2"), b.clone()], "HOURS"),
        (vec!["comfort".to_string(), format!("{a}:2"), "--exposure-h".into(), "3".into()], "not both"),
        (vec!["comfort".to_string(), format!("{a}:0")], "must be > 0"),
        (
            vec!["comfort".to_string(), a.clone(), "--iso2631-5".into(), "--years".into(), "3".into()],
            "--start-age",
        ),
        (
            vec![
                "comfort".to_string(),
                a.clone(),
                "--years".into(),
                "3".into(),
                "--start-age".into(),
                "3".into(),
                "--days-per-year".into(),
                "3".into(),
            ],
            "--iso2631-5",
        ),
    ] {
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = ridelab(&refs);
        assert!(!out.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(needle),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn a_ride_over_a_bump_gets_iso2631_5_and_the_hours_to_the_eu_values() {
    let dir = temp_dir("standards-ride");
    let cfg = dir.join("bump.toml");
    std::fs::write(&cfg, "[road]\nevent_start_m = 60.0\n").unwrap();
    let args = [
        "ride",
        "--config",
        cfg.to_str().unwrap(),
        "--road",
        "bump:0.05:0.5",
        "--speed",
        "10",
        "--duration",
        "10",
        "--json",
    ];
    let v = json(&ridelab(&args));
    let s = &v["iso2631_5"];
    assert!(f(&s["dz_m_s2"]) > 0.5 && s["peaks"].as_u64().unwrap() > 0);
    assert_eq!(s["travel_reached_end_stops"], false);
    let h = &v["hours_to"];
    let aw = f(&v["cushion"]["aw_m_s2"]);
    assert!((f(&h["a8_action_h"]) - 8.0 * (0.5 / aw).powi(2)).abs() < 1e-9);
    assert!(f(&h["a8_limit_h"]) > f(&h["a8_action_h"]));
    // Without the moved start the bump passes in the run-in: said on stderr.
    let out = ridelab(&["ride", "--road", "bump:0.05:0.5", "--speed", "10", "--duration", "10", "--json"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("inside the 5 s run-in"));
    // A random road is no record of shocks.
    assert!(json(&ridelab(&["ride", "--duration", "5", "--json"])).get("iso2631_5").is_none());
}
