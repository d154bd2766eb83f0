//! Results that exist must not move by accident: today's outputs of the main commands, stored as
//! fixtures in `tests/golden/`, against what the binary prints now.
//!
//! Numbers are compared to a relative tolerance: 1e-9 for linear results (modes, surface, the
//! damper test, identification), 1e-6 where the semi-active switching could flip on a last-bit
//! difference (every closed-loop simulation). Strings and the key sets must be equal. A commit
//! that changes a fixture names the change and gives the old and new values in its message.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Linear results.
const LINEAR: f64 = 1e-9;
/// Closed-loop simulations.
const SWITCHING: f64 = 1e-6;

fn golden(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden").join(name)
}

fn repo_file(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(rel).to_string_lossy().into_owned()
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ridelab-golden-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_ridelab")).args(args).output().expect("run ridelab");
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{args:?}: not one JSON object: {e}"))
}

fn close(a: f64, b: f64, rtol: f64, atol: f64) -> bool {
    (a - b).abs() <= rtol * a.abs().max(b.abs()) + atol
}

/// Compares `now` against the fixture `was`, naming the path of the first difference.
fn compare(path: &str, was: &Value, now: &Value, rtol: f64, skip: &[&str], diffs: &mut Vec<String>) {
    match (was, now) {
        (Value::Object(a), Value::Object(b)) => {
            let ka: Vec<&String> = a.keys().filter(|k| !skip.contains(&k.as_str())).collect();
            let kb: Vec<&String> = b.keys().filter(|k| !skip.contains(&k.as_str())).collect();
            if ka != kb {
                diffs.push(format!("{path}: keys {ka:?} became {kb:?}"));
                return;
            }
            for k in ka {
                compare(&format!("{path}.{k}"), &a[k], &b[k], rtol, skip, diffs);
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                diffs.push(format!("{path}: {} entries became {}", a.len(), b.len()));
                return;
            }
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                compare(&format!("{path}[{i}]"), x, y, rtol, skip, diffs);
            }
        }
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap_or(f64::NAN), y.as_f64().unwrap_or(f64::NAN));
            if !close(x, y, rtol, 1e-15) {
                diffs.push(format!("{path}: {x} became {y} (relative {:.2e})", (y / x - 1.0).abs()));
            }
        }
        _ if was != now => diffs.push(format!("{path}: {was} became {now}")),
        _ => {}
    }
}

fn check_json(fixture: &str, now: &Value, rtol: f64, skip: &[&str]) -> Vec<String> {
    let text = std::fs::read_to_string(golden(fixture)).unwrap();
    let was: Value = serde_json::from_str(&text).unwrap();
    let mut diffs = Vec::new();
    compare(fixture, &was, now, rtol, skip, &mut diffs);
    diffs
}

/// A CSV against its fixture, column by column; a value near zero is compared against the
/// column's largest magnitude.
fn check_csv(fixture: &str, now_path: &Path, rtol: f64) -> Vec<String> {
    let parse = |text: &str| -> (Vec<String>, Vec<Vec<f64>>) {
        let mut lines = text.lines();
        let header: Vec<String> = lines.next().unwrap_or("").split(',').map(String::from).collect();
        let rows = lines.map(|l| l.split(',').map(|c| c.parse().unwrap_or(f64::NAN)).collect()).collect();
        (header, rows)
    };
    let (ha, ra) = parse(&std::fs::read_to_string(golden(fixture)).unwrap());
    let (hb, rb) = parse(&std::fs::read_to_string(now_path).unwrap());
    if ha != hb {
        return vec![format!("{fixture}: header {ha:?} became {hb:?}")];
    }
    if ra.len() != rb.len() {
        return vec![format!("{fixture}: {} rows became {}", ra.len(), rb.len())];
    }
    let mut diffs = Vec::new();
    for (j, name) in ha.iter().enumerate() {
        let scale = ra.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        for (i, (a, b)) in ra.iter().zip(&rb).enumerate() {
            let both_nan = a[j].is_nan() && b[j].is_nan();
            if !(both_nan || close(a[j], b[j], rtol, rtol * scale)) {
                diffs.push(format!("{fixture}: row {i} {name}: {} became {}", a[j], b[j]));
                break;
            }
        }
    }
    diffs
}

fn assert_none(diffs: Vec<String>) {
    assert!(diffs.is_empty(), "outputs moved:\n{}", diffs.join("\n"));
}

#[test]
fn linear_results_are_unchanged() {
    let mut d = Vec::new();
    d.extend(check_json("modes.json", &run(&["modes", "--json"]), LINEAR, &[]));
    d.extend(check_json("surface.json", &run(&["surface", "--json"]), LINEAR, &[]));
    d.extend(check_json("damper.json", &run(&["damper", "--json"]), LINEAR, &[]));
    for kind in ["fluid", "spring", "cushion", "damper"] {
        let data = repo_file(&format!("examples/data/{kind}.csv"));
        let now = run(&["identify", kind, &data, "--json"]);
        d.extend(check_json(&format!("identify_{kind}.json"), &now, LINEAR, &[]));
    }
    assert_none(d);
}

#[test]
fn rig_tests_are_unchanged() {
    let mut d = Vec::new();
    d.extend(check_json("transmissibility_smc.json", &run(&["transmissibility", "--json"]), SWITCHING, &[]));
    d.extend(check_json("sine_smc.json", &run(&["sine", "--json"]), SWITCHING, &[]));
    let hybrid = run(&["sine", "--controller", "hybrid", "--driver-mass", "65", "--json"]);
    d.extend(check_json("sine_hybrid_65.json", &hybrid, SWITCHING, &[]));
    let dur = run(&["durability", "--duration", "120", "--json"]);
    d.extend(check_json("durability_120s.json", &dur, SWITCHING, &[]));
    assert_none(d);
}

#[test]
fn rides_are_unchanged() {
    let mut d = Vec::new();
    d.extend(check_json("ride_asphalt_smc.json", &run(&["ride", "--prediction", "--json"]), SWITCHING, &[]));
    // The fixtures hold the frequency-domain prediction, which `ride` computes on request now.
    let sky = run(&[
        "ride",
        "--prediction",
        "--road",
        "paved",
        "--controller",
        "skyhook",
        "--driver-mass",
        "65",
        "--seed",
        "3",
        "--duration",
        "30",
        "--json",
    ]);
    d.extend(check_json("ride_paved_skyhook_65.json", &sky, SWITCHING, &[]));
    let iso = run(&[
        "ride",
        "--prediction",
        "--road",
        "iso8608:C",
        "--speed",
        "15",
        "--controller",
        "smc",
        "--compare",
        "passive",
        "--duration",
        "20",
        "--json",
    ]);
    d.extend(check_json("ride_iso8608c_smc.json", &iso, SWITCHING, &[]));
    let dir = temp_dir("ride");
    let out = dir.to_str().unwrap();
    let hist = run(&[
        "ride",
        "--prediction",
        "--road",
        "paved",
        "--duration",
        "5",
        "--history",
        "10",
        "--controller",
        "smc",
        "--compare",
        "passive",
        "--out",
        out,
        "--json",
    ]);
    d.extend(check_json("ride_paved_history.json", &hist, SWITCHING, &[]));
    d.extend(check_csv("ride_paved_history_smc.csv", &dir.join("history_smc.csv"), SWITCHING));
    d.extend(check_csv("ride_paved_history_passive.csv", &dir.join("history_passive.csv"), SWITCHING));
    let cmp = run(&[
        "compare",
        "--controllers",
        "passive,skyhook,smc,groundhook",
        "--roads",
        "paved",
        "--driver-masses",
        "50",
        "--seeds",
        "1",
        "--duration",
        "10",
        "--json",
    ]);
    // `compare --json` became {rows, summary}: the rows are the fixture's (the summary is new).
    d.extend(check_json("compare_small.json", &cmp["rows"], SWITCHING, &[]));
    assert_none(d);
}

#[test]
fn hil_runs_are_unchanged_but_for_timing() {
    let mut d = Vec::new();
    let sim = run(&[
        "hil",
        "--rig",
        "sim",
        "--road",
        "paved",
        "--duration",
        "5",
        "--as-fast-as-possible",
        "--json",
    ]);
    d.extend(check_json("hil_sim_paved.json", &sim, SWITCHING, &["timing"]));
    let ideal = run(&[
        "hil",
        "--rig",
        "sim-ideal",
        "--state",
        "truth",
        "--duration",
        "5",
        "--as-fast-as-possible",
        "--controller",
        "skyhook",
        "--json",
    ]);
    d.extend(check_json("hil_ideal_truth.json", &ideal, SWITCHING, &["timing"]));
    assert_none(d);
}

#[test]
fn reproduce_quick_is_unchanged() {
    let dir = temp_dir("reproduce");
    let out = dir.to_str().unwrap();
    let text = serde_json::to_string(&run(&["reproduce", "--quick", "--out", out, "--json"])).unwrap();
    let now: Value = serde_json::from_str(&text.replace(out, "<out>")).unwrap();
    let mut d = check_json("reproduce_quick_summary.json", &now, SWITCHING, &[]);
    let audit: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("audit.json")).unwrap()).unwrap();
    d.extend(check_json("reproduce_quick_audit.json", &audit, SWITCHING, &[]));
    d.extend(check_csv(
        "reproduce_quick_fig6_50kg.csv",
        &dir.join("fig6_50kg/transmissibility.csv"),
        SWITCHING,
    ));
    d.extend(check_csv("reproduce_quick_fig2b_peaks.csv", &dir.join("fig2b/damper_peaks.csv"), LINEAR));
    d.extend(check_csv(
        "reproduce_quick_fig8_passive.csv",
        &dir.join("fig8/durability_passive.csv"),
        SWITCHING,
    ));
    assert_none(d);
}
