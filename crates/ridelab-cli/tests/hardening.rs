//! The binary against a hostile or unlucky user: signals, strangers on the rig's port, files that
//! could be redirected, sizes beyond any budget, closed pipes, degenerate data.

mod common;
use common::{free_port, json, ridelab, spawn_rig_with, temp_dir};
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
