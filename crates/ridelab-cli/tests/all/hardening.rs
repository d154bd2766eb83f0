//! The binary against a hostile or unlucky user: signals, strangers on the rig's port, files that
//! could be redirected, sizes beyond any budget, closed pipes, degenerate data.

use crate::common::{free_port, json, listening_rig, ridelab, spawn_rig_with, temp_dir, write_in};
use std::process::{Command, Stdio};
use std::time::Duration;

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A failed run: non-zero exit, `says` in its error, nothing on stdout.
fn refused(args: &[&str], says: &str) {
    let out = ridelab(args);
    let err = stderr(&out);
    assert!(!out.status.success(), "{args:?} succeeded: {err}");
    assert!(err.contains(says), "{args:?}: expected \"{says}\" in: {err}");
    assert!(out.stdout.is_empty(), "{args:?}: no partial output");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

#[test]
fn sigterm_and_sighup_stop_hil_like_ctrl_c() {
    for signal in ["TERM", "HUP", "INT"] {
        let dir = temp_dir(&format!("signal-{signal}"));
        let child = Command::new(env!("CARGO_BIN_EXE_ridelab"))
            .args(["hil", "--rig", "sim", "--duration", "30", "--json", "--out", dir.to_str().unwrap()])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(1500));
        let killed =
            Command::new("kill").args([&format!("-{signal}"), &child.id().to_string()]).status().unwrap();
        assert!(killed.success());
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(130), "SIG{signal}: {}", stderr(&out));
        assert!(stderr(&out).contains("fail-safe stop done"), "SIG{signal}: {}", stderr(&out));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["failsafe"], true);
        let log = std::fs::read_to_string(dir.join("hil_log.csv")).unwrap();
        assert!(log.lines().last().unwrap().ends_with(",1"), "SIG{signal}: the log ends with the ramp");
        assert!(!dir.join("hil_log.csv.partial").exists(), "SIG{signal}: no cut .partial file left");
    }
}

#[test]
fn the_rig_serves_session_after_session_then_exits() {
    let port = free_port();
    let mut rig = spawn_rig_with(port, &["--sessions", "2"]);
    let addr = format!("udp://127.0.0.1:{port}");
    let run =
        || json(&ridelab(&["hil", "--rig", &addr, "--duration", "1", "--as-fast-as-possible", "--json"]));
    let (a, b) = (run(), run());
    assert_eq!(a["cushion"]["aw_m_s2"], b["cushion"]["aw_m_s2"], "each session starts from a fresh rig");
    let status = rig.wait().unwrap();
    assert!(status.success(), "the rig exits after its two sessions");
}

#[test]
fn a_keyed_rig_takes_only_a_host_with_the_key() {
    let dir = temp_dir("key");
    let key = dir.join("lab.key");
    std::fs::write(&key, "a shared key of the lab, 32 bytes\n").unwrap();
    let port = free_port();
    let mut rig = spawn_rig_with(port, &["--key-file", key.to_str().unwrap()]);
    let addr = format!("udp://127.0.0.1:{port}");
    refused(
        &["hil", "--rig", &addr, "--duration", "1", "--as-fast-as-possible", "--json"],
        "no rig accepted a session",
    );
    let out = Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(["hil", "--rig", &addr, "--duration", "1", "--as-fast-as-possible", "--json"])
        .env("RIDELAB_RIG_KEY", "a shared key of the lab, 32 bytes")
        .output()
        .unwrap();
    let v = json(&out);
    assert_eq!(v["faults"]["unauthenticated"], 0);
    let _ = rig.kill();
    let _ = rig.wait();
    refused(
        &["rig", "--listen", "127.0.0.1:0", "--key-file", "/nonexistent/key"],
        "--key-file: cannot read key file",
    );
    std::fs::write(&key, "short").unwrap();
    refused(
        &["rig", "--listen", "127.0.0.1:0", "--key-file", key.to_str().unwrap()],
        "16 to 1024 bytes, got 5",
    );
}

#[test]
fn hil_runs_a_measured_road_file() {
    let dir = temp_dir("hil-road");
    let road = dir.join("road.csv");
    let mut csv = String::from("distance_m,elevation_m\n");
    for i in 0..=2000 {
        let x = i as f64 * 0.1;
        csv += &format!("{x},{}\n", 0.01 * (x * 0.7).sin());
    }
    std::fs::write(&road, csv).unwrap();
    let spec = format!("file:{}", road.display());
    let v = json(&ridelab(&[
        "hil",
        "--rig",
        "sim",
        "--road",
        &spec,
        "--speed",
        "10",
        "--duration",
        "5",
        "--as-fast-as-possible",
        "--json",
    ]));
    assert!(v["cushion"]["aw_m_s2"].as_f64().unwrap() > 0.0);
}

#[test]
fn rig_limits_on_the_command_line() {
    refused(
        &["rig", "--listen", "127.0.0.1:0", "--delay-ms", "1e300"],
        "--delay-ms must be 0 to 1000 ms, got 1e300",
    );
    refused(&["rig", "--listen", "127.0.0.1:0", "--rate", "1e9"], "--rate must be > 0 and at most 20000 Hz");
    refused(&["rig", "--listen", "127.0.0.1:0", "--sessions", "0"], "--sessions must be at least 1");
    refused(
        &["rig", "--listen", "127.0.0.1:0", "--session-timeout", "1e300"],
        "--session-timeout must be > 0 and at most 3600 s",
    );
}

#[cfg(unix)]
#[test]
fn outputs_never_follow_a_link_planted_in_the_output_directory() {
    let dir = temp_dir("planted");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let victim = dir.join("victim.txt");
    std::fs::write(&victim, "precious").unwrap();
    // Links at the final names and at the temporary names the old code used.
    for name in
        ["cushion_psd.svg", "cushion_psd.png", "cushion_psd.partial", "summary.json", "summary.partial"]
    {
        std::os::unix::fs::symlink(&victim, out.join(name)).unwrap();
    }
    let o =
        ridelab(&["ride", "--road", "paved", "--duration", "5", "--out", out.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "precious", "nothing written through a link");
    for name in ["cushion_psd.svg", "cushion_psd.png", "summary.json"] {
        let m = std::fs::symlink_metadata(out.join(name)).unwrap();
        assert!(m.file_type().is_file(), "{name} is now a file of its own");
    }
    let svg = std::fs::read_to_string(out.join("cushion_psd.svg")).unwrap();
    assert!(svg.contains("<svg"));
    let png = std::fs::read(out.join("cushion_psd.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let leftovers: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".partial") && n.starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "no temporary files left: {leftovers:?}");
}

#[test]
fn an_unwritable_out_is_refused_before_anything_is_computed() {
    let dir = temp_dir("unwritable");
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let under = file.join("results");
    // Refused by the argument parser (clap names the flag), so before any ride of the 400 ran.
    refused(&["compare", "--seeds", "50", "--out", under.to_str().unwrap(), "--json"], "for '--out <DIR>': ");
    refused(&["compare", "--seeds", "50", "--out", under.to_str().unwrap(), "--json"], "is not a directory");
}

#[test]
fn a_closed_stdout_is_not_a_crash() {
    for args in [
        &["config"][..],
        &["identify", "--example", "fluid"],
        &["identify", "damper", "../../examples/data/damper.csv", "--emit-toml"],
        &["modes"],
        &["weighting", "Wk"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_ridelab"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = stderr(&out);
        assert!(out.status.code() == Some(0), "{args:?}: {:?} {err}", out.status);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn csv_errors_count_comment_lines_and_quote_only_an_excerpt() {
    let dir = temp_dir("csv-lines");
    let p = dir.join("a.csv");
    std::fs::write(&p, "# measured 2026-12-01\n# rig 3\ntime_s,accel_z_m_s2\n0,1\n# pause\n0.002,x\n")
        .unwrap();
    refused(&["comfort", p.to_str().unwrap()], "a.csv:6: column \"accel_z_m_s2\": \"x\" is not a number");
    let secret = "s3cr3t".repeat(100);
    std::fs::write(&p, format!("time_s,accel_z_m_s2\n0,{secret}\n")).unwrap();
    let out = ridelab(&["comfort", p.to_str().unwrap()]);
    let err = stderr(&out);
    assert!(!out.status.success() && err.contains("(600 characters)"), "{err}");
    assert!(err.len() < 300, "at most an excerpt of the cell: {err}");
    // A file that is not a scenario: its lines are not echoed whole.
    let shadow = dir.join("shadow");
    std::fs::write(&shadow, format!("root:$y$j9T${secret}:19000:0:99999:7:::\n")).unwrap();
    let out = ridelab(&["ride", "--config", shadow.to_str().unwrap()]);
    let err = stderr(&out);
    assert!(!out.status.success() && err.len() < 300 && err.matches("s3cr3t").count() <= 7, "{err}");
}

#[test]
fn a_road_section_takes_the_other_keys_defaults_and_a_short_profile_is_refused() {
    let dir = temp_dir("roads");
    let cfg = dir.join("r.toml");
    std::fs::write(&cfg, "[road.asphalt]\nvariance_m2 = 2e-5\n").unwrap();
    let v = json(&ridelab(&["ride", "--config", cfg.to_str().unwrap(), "--duration", "2", "--json"]));
    assert_eq!(v["road"]["expected_variance_m2"], 2e-5);
    assert_eq!(v["road"]["speed_m_s"], 20.0, "the preset's speed kept");
    let road = dir.join("short.csv");
    std::fs::write(&road, "distance_m,elevation_m\n0,0\n50,0.01\n100,0\n").unwrap();
    let spec = format!("file:{}", road.display());
    refused(
        &["ride", "--road", &spec, "--speed", "10", "--duration", "20"],
        "covers 0 m to 100 m, but the ride needs 0 m to 250 m",
    );
}

#[test]
fn every_size_is_checked_against_the_budget_before_allocating() {
    let dir = temp_dir("budget");
    let write = |name: &str, text: &str| write_in(&dir, name, text);
    refused(&["ride", "--duration", "1e7"], "ride.warmup_s + ride.duration_s must be at most 33554.432 s");
    refused(&["ride", "--duration", "1e300"], "got 1e300 s");
    refused(&["ride", "--config", &write("dt.toml", "[sim]\ndt_s = 1e-12\n")], "at sim.dt_s = 1e-12 s");
    refused(
        &["damper", "--config", &write("spc.toml", "[damper_test]\nsamples_per_cycle = 100000000000\n")],
        "damper_test.samples_per_cycle must be at most",
    );
    refused(&["sine", "--duration", "1e300"], "sine.duration_s must be at most");
    refused(&["durability", "--duration", "1e12"], "durability.duration_s must be at most");
    refused(&["compare", "--seeds", "100000000000"], "at most 1000000 rides");
    refused(
        &["compare", "--threads", "100000", "--duration", "1"],
        "threads must be at most 1024, got 100000",
    );
    refused(
        &["ride", "--config", &write("psd.toml", "[ride]\npsd_segment = 1099511627776\n")],
        "ride.psd_segment must be at most 16777216",
    );
    refused(
        &["transmissibility", "--config", &write("tp.toml", "[transmissibility]\npoints = 1000000000000\n")],
        "transmissibility.points must be at most 100000",
    );
    refused(&["ride", "--config", "/dev/zero"], "larger than the 1048576 bytes accepted");
    let big = "# padding\n".repeat(5_000_000);
    refused(&["ride", "--config", &write("big.toml", &big)], "larger than the 1048576 bytes accepted");
    refused(
        &["hil", "--rig", "sim", "--duration", "1e7", "--as-fast-as-possible"],
        "the most accepted is 67108864",
    );
}

#[test]
fn data_that_cannot_determine_a_result_is_an_error_not_a_result() {
    let dir = temp_dir("degenerate");
    let write = |name: &str, text: String| write_in(&dir, name, &text);
    let spring = write(
        "spring.csv",
        (0..10).fold("deflection_m,force_n\n".into(), |s, i| {
            s + &format!("0.02,{}\n", 100.8 + 0.001 * i as f64)
        }),
    );
    refused(
        &["identify", "spring", &spring, "--emit-toml"],
        "cannot tell k_s (slope in deflection_m) and the preload (intercept) apart",
    );
    let cushion = write(
        "cushion.csv",
        (0..2000)
            .fold("time_s,displacement_m,force_n\n".into(), |s, i| s + &format!("{},0,0\n", i as f64 * 1e-3)),
    );
    refused(&["identify", "cushion", &cushion, "--emit-toml"], "displacement_m does not vary");
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/data/measured.csv"))
            .unwrap();
    let scaled: String = text
        .lines()
        .map(|l| match l.split_once(',') {
            Some((t, a)) if !l.starts_with('#') && !l.starts_with("time_s") => {
                format!("{t},{:e}\n", a.parse::<f64>().unwrap() * 1e300)
            }
            _ => format!("{l}\n"),
        })
        .collect();
    refused(&["comfort", &write("huge.csv", scaled), "--json"], "at most 1e6 m/s² in magnitude");
}

#[test]
fn absurd_but_valid_values_are_run_with_a_warning() {
    let out = ridelab(&["sine", "--freq", "600", "--driver-mass", "500", "--json"]);
    let err = stderr(&out);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("warning: seat.driver_mass_kg = 500 kg is outside 30–200 kg"), "{err}");
    assert!(
        err.contains("warning: sine.freq_hz = 600 Hz at sim.dt_s = 0.001 s is 1.7 steps per period"),
        "{err}"
    );
    let quiet = ridelab(&["sine", "--json"]);
    assert!(!stderr(&quiet).contains("warning"), "the paper's values warn of nothing");
}

#[test]
fn sigterm_and_sigint_end_the_rig_with_its_statistics_not_an_error() {
    // A signal that lands in the rig's receive interrupts it (EINTR); that is how it stops, not
    // a network error. Ten rounds: the old behaviour failed 2 in 5.
    for round in 0..10 {
        let signal = if round % 2 == 0 { "TERM" } else { "INT" };
        let (mut child, mut reader) = listening_rig(free_port(), &[]);
        std::thread::sleep(Duration::from_millis(20 + 7 * round));
        assert!(Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap()
            .success());
        let mut rest = String::new();
        std::io::Read::read_to_string(&mut reader, &mut rest).unwrap();
        let status = child.wait().unwrap();
        assert!(status.success() && !rest.contains("error"), "SIG{signal}, round {round}: {rest}");
        assert!(rest.contains("ridelab rig: 0 sessions"), "the statistics line: {rest}");
    }
}

#[test]
fn total_work_beyond_its_limit_is_refused_before_the_first_ride_and_within_it_is_estimated() {
    let weeks = ["--seeds", "10000", "--duration", "30000", "--controllers", "smc", "--roads", "paved"];
    let grid = [&["--driver-masses", "50"][..], &weeks[..]].concat();
    refused(
        &[&["compare"][..], &grid].concat(),
        "compare: 20000 rides are 600100000000 ride-steps, beyond --max-ride-steps 100000000000",
    );
    refused(
        &[&["compare"][..], &grid, &["--max-ride-steps", "nan"]].concat(),
        "--max-ride-steps must be a number >= 1",
    );
    refused(
        &["optimize", "--vary", "damper.ce_ns_m=400:1600", "--duration", "30000", "--particles", "256"],
        "optimize: 11270 rides are 338156350000 ride-steps, beyond --max-ride-steps",
    );
    let out = ridelab(&["compare", "--seeds", "1", "--duration", "2", "--roads", "paved", "--json"]);
    let err = stderr(&out);
    assert!(
        out.status.success() && err.contains("compare: 14 rides, ") && err.contains(" ride-steps"),
        "{err}"
    );
}

#[test]
fn a_csv_line_or_header_beyond_the_readers_limits_is_refused_before_it_fills_memory() {
    let dir = temp_dir("wide-csv");
    let wide: String = (0..300_000).map(|i| format!("c{i},")).collect();
    let path = write_in(&dir, "wide.csv", &format!("{wide}\n"));
    refused(&["comfort", &path, "--column", "c1"], "a line longer than the 1048576 bytes accepted");
    let many: Vec<String> = (0..2000).map(|i| format!("c{i}")).collect();
    let path = write_in(&dir, "many.csv", &format!("{}\n", many.join(",")));
    refused(&["comfort", &path, "--column", "c1"], "2000 columns, more than the 1024 accepted");
}
