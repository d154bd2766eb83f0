//! Sweeps as a user runs them: `sweep --set` over any key, shards joined by `merge` into the files
//! of one run byte for byte, `compare --shard`, and the errors of bad axes, shards and merges.

use crate::common::{json, ridelab, temp_dir};
use std::path::Path;

const GRID: [&str; 14] = [
    "--set",
    "control.smc.k=10,100",
    "--set",
    "damper.ce_ns_m=400:1600:3",
    "--controllers",
    "smc,skyhook",
    "--roads",
    "paved",
    "--driver-masses",
    "50,65",
    "--seeds",
    "2",
    "--duration",
    "5",
];

fn run_ok(args: &[&str]) -> std::process::Output {
    let out = ridelab(args);
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    out
}

fn refused(args: &[&str], needle: &str) {
    let out = ridelab(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains(needle), "{args:?}: {err}");
}

fn same_files(a: &Path, b: &Path, names: &[&str]) {
    for n in names {
        let (x, y) = (std::fs::read(a.join(n)).unwrap(), std::fs::read(b.join(n)).unwrap());
        assert!(x == y, "{n} differs between {} and {}", a.display(), b.display());
    }
}

#[test]
fn a_sweep_is_the_compare_grid_at_each_point_and_its_shards_merge_byte_for_byte() {
    let dir = temp_dir("sweep");
    let whole = dir.join("whole");
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let mut args: Vec<String> = ["sweep"].iter().chain(&GRID).map(|x| x.to_string()).collect();
    args.extend([
        "--out".into(),
        s(&whole),
        "--parquet".into(),
        s(&dir.join("whole.parquet")),
        "--json".into(),
    ]);
    let v = json(&run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>()));
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2 * 3 * 2 * 2 * 2);
    assert_eq!(
        v["summary"].as_array().unwrap().len(),
        2 * 3 * 2 * 2,
        "a group per point, controller and mass"
    );
    assert_eq!(v["summary"][0]["rides"], 2);
    assert_eq!(rows[0]["control.smc.k"], 10.0);
    assert_eq!(rows[0]["damper.ce_ns_m"], 400.0);
    assert_eq!(rows[23]["damper.ce_ns_m"], 1600.0);

    // A point of the sweep is `compare` on the scenario with those values.
    let toml = dir.join("point.toml");
    std::fs::write(&toml, "[damper]\nce_ns_m = 1000.0\n[control.smc]\nk = 100.0\n").unwrap();
    let cmp = json(&run_ok(&[
        "compare",
        "--config",
        &s(&toml),
        "--controllers",
        "smc,skyhook",
        "--roads",
        "paved",
        "--driver-masses",
        "50,65",
        "--seeds",
        "2",
        "--duration",
        "5",
        "--json",
    ]));
    let point: Vec<&serde_json::Value> =
        rows.iter().filter(|r| r["control.smc.k"] == 100.0 && r["damper.ce_ns_m"] == 1000.0).collect();
    assert_eq!(point.len(), 8);
    for (p, c) in point.iter().zip(cmp["rows"].as_array().unwrap()) {
        for k in [
            "controller",
            "seed",
            "driver_mass_kg",
            "aw_m_s2",
            "vdv_m_s175",
            "travel_rms_m",
            "aw_rel_passive",
        ] {
            assert_eq!(p[k], c[k], "{k}");
        }
    }

    // Four shards, run on one thread each and merged in any order, are the whole run's files.
    let mut parts = Vec::new();
    for i in 1..=4 {
        let part = dir.join(format!("part{i}"));
        let mut a = args[..args.len() - 5].to_vec();
        a.extend([
            "--shard".into(),
            format!("{i}/4"),
            "--threads".into(),
            "1".into(),
            "--out".into(),
            s(&part),
        ]);
        run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(part.join("sweep.shard.json").is_file());
        parts.push(s(&part));
    }
    let merged = dir.join("merged");
    let merged_pq = dir.join("merged.parquet");
    let out = run_ok(&[
        "merge",
        &parts[2],
        &parts[0],
        &parts[3],
        &parts[1],
        "--out",
        &s(&merged),
        "--parquet",
        &s(&merged_pq),
        "--json",
    ]);
    assert_eq!(json(&out), v, "merge --json is the whole run's");
    same_files(
        &whole,
        &merged,
        &["sweep.csv", "sweep_summary.csv", "summary.json", "sweep_aw.svg", "sweep_aw.png"],
    );
    assert_eq!(std::fs::read(dir.join("whole.parquet")).unwrap(), std::fs::read(&merged_pq).unwrap());
    assert!(!merged.join("sweep.shard.json").exists());

    // A missing, repeated or foreign shard is refused, and nothing is written.
    let none = dir.join("none");
    refused(&["merge", &parts[0], &parts[1], &parts[2], "--out", &s(&none)], "shard 4/4 is missing");
    refused(&["merge", &parts[0], &parts[0], &parts[1], &parts[2], "--out", &s(&none)], "given twice");
    let other = dir.join("other");
    run_ok(&[
        "sweep",
        "--set",
        "control.smc.k=1,2",
        "--duration",
        "2",
        "--seeds",
        "1",
        "--roads",
        "paved",
        "--controllers",
        "smc",
        "--driver-masses",
        "50",
        "--shard",
        "1/2",
        "--out",
        &s(&other),
    ]);
    refused(&["merge", &s(&other), &parts[1], &parts[2], &parts[3], "--out", &s(&none)], "of another plan");
    refused(&["merge", &s(&whole), "--out", &s(&none)], "no sweep.shard.json");
    assert!(!none.exists());
}

#[test]
fn compare_shards_merge_into_compare_files() {
    let dir = temp_dir("compare-shards");
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let grid = [
        "compare",
        "--controllers",
        "passive,smc",
        "--roads",
        "paved,asphalt",
        "--seeds",
        "3",
        "--duration",
        "3",
    ];
    let whole = dir.join("whole");
    let mut a: Vec<String> = grid.iter().map(|x| x.to_string()).collect();
    a.extend(["--out".into(), s(&whole)]);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let mut parts = Vec::new();
    for i in 1..=3 {
        let part = dir.join(format!("p{i}"));
        let mut b: Vec<String> = grid.iter().map(|x| x.to_string()).collect();
        b.extend(["--shard".into(), format!("{i}/3"), "--out".into(), s(&part)]);
        run_ok(&b.iter().map(String::as_str).collect::<Vec<_>>());
        parts.push(s(&part));
    }
    let merged = dir.join("merged");
    run_ok(&["merge", &parts[0], &parts[1], &parts[2], "--out", &s(&merged)]);
    same_files(&whole, &merged, &["compare.csv", "compare_summary.csv", "summary.json", "compare_aw.svg"]);
    let header = std::fs::read_to_string(whole.join("compare.csv")).unwrap();
    assert!(
        header.starts_with("controller,road,speed_m_s,driver_mass_kg,seed,aw_m_s2,"),
        "unchanged columns"
    );
}

#[test]
fn bad_axes_and_shards_are_refused_before_any_ride_naming_the_key() {
    refused(&["sweep", "--set", "control.smc.nope=1,2"], "\"control.smc.nope\"");
    refused(&["sweep", "--set", "damper.ce_ns_m=400,-3"], "damper.ce_ns_m must be >= 0, got -3");
    refused(&["sweep", "--set", "seat.driver_mass_kg=50,60"], "use --driver-masses");
    refused(&["sweep", "--set", "control.smc.k=1:10"], "LO:HI:N");
    refused(&["sweep", "--set", "control.smc.k=1:10:2", "--set", "control.smc.k=3"], "each key once");
    refused(&["sweep", "--set", "transmissibility.points=1.5"], "whole number");
    refused(
        &["sweep", "--set", "control.smc.k=1:2:1000", "--set", "damper.ce_ns_m=1:2:1000"],
        "at most 1000000 rides",
    );
    refused(&["sweep", "--shard", "5/4"], "--shard");
    refused(
        &["compare", "--seeds", "1", "--roads", "paved", "--driver-masses", "50", "--shard", "1/2"],
        "at most 1 shards",
    );
    let dir = temp_dir("sweep-bad");
    refused(&["sweep", "--parquet", dir.to_str().unwrap()], "is a directory");
}

/// The batched kernel against the scalar path as a user would check it: `--kernel scalar` gives
/// the same bytes, and stderr says which path ran; a damper the kernel does not cover runs
/// scalar and says so.
#[test]
fn the_batched_kernel_and_the_scalar_path_write_the_same_bytes_and_say_which_ran() {
    let dir = temp_dir("kernel");
    let run = |kernel: &str, extra: &[&str]| {
        let out_dir = dir.join(format!("{kernel}{}", extra.len()));
        let mut args: Vec<String> = ["sweep"].iter().chain(&GRID).map(|x| x.to_string()).collect();
        args.extend([
            "--kernel".into(),
            kernel.into(),
            "--out".into(),
            out_dir.to_str().unwrap().into(),
            "--json".into(),
        ]);
        args.extend(extra.iter().map(|x| x.to_string()));
        let out = run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
        (out, out_dir)
    };
    let (auto, a) = run("auto", &[]);
    let (scalar, b) = run("scalar", &[]);
    assert_eq!(auto.stdout, scalar.stdout);
    same_files(&a, &b, &["sweep.csv", "sweep_summary.csv", "summary.json"]);
    let said = String::from_utf8_lossy(&auto.stderr);
    // 72 rides: the SMC gain leaves skyhook's and passive's 2 × 12 rides at k = 100 those of k = 10.
    let shared = "for all 48 rides stepped; 24 more rides repeat one of these exactly";
    assert!(said.contains("batched kernel (") && said.contains(shared), "{said}");
    assert!(String::from_utf8_lossy(&scalar.stderr).contains(&format!("scalar kernel {shared}")));
    let config = dir.join("mr.toml");
    std::fs::write(&config, "[damper]\nmodel = \"mr-spencer\"\n").unwrap();
    let (mr, _) = run("auto", &["--config", config.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&mr.stderr).contains(&format!("scalar kernel {shared}")));
    refused(
        &["compare", "--kernel", "gpu"],
        "kernel must be one of auto, avx512, avx2, portable, scalar, got \"gpu\"",
    );
}
