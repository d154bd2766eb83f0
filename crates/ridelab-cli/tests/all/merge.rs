//! `merge` against shards that were changed after their run: each shard's manifest records its
//! files' SHA-256 and rows, and the rows must be the plan's, in the plan's order.

use crate::common::{ridelab, temp_dir};
use std::path::{Path, PathBuf};

const GRID: [&str; 10] = [
    "compare",
    "--controllers",
    "passive,smc",
    "--roads",
    "paved",
    "--driver-masses",
    "50",
    "--seeds",
    "4",
    "--threads=1",
];

/// Shard `i` of 2 of `GRID` (with `extra` arguments; 2 s rides unless they say) into `dir`.
fn shard(dir: &Path, i: usize, extra: &[&str]) -> PathBuf {
    let part = dir.join(format!("p{i}"));
    let shard = format!("{i}/2");
    let duration: &[&str] = if extra.contains(&"--duration") { &[] } else { &["--duration", "2"] };
    let args = [&GRID[..], duration, extra, &["--shard", &shard, "--out", part.to_str().unwrap()]].concat();
    let out = ridelab(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    part
}

/// `merge` of `parts`: its error, and that it wrote nothing.
fn merge_error(dir: &Path, parts: &[&Path]) -> String {
    let out_dir = dir.join("merged");
    let mut args: Vec<&str> = vec!["merge"];
    args.extend(parts.iter().map(|p| p.to_str().unwrap()));
    args.extend(["--out", out_dir.to_str().unwrap()]);
    let out = ridelab(&args);
    assert!(!out.status.success(), "merged: {}", String::from_utf8_lossy(&out.stdout));
    assert!(!out_dir.join("compare.csv").exists(), "nothing written");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A copy of a shard's directory whose `compare.csv` lines go through `edit`.
fn tampered(part: &Path, name: &str, edit: impl FnOnce(&mut Vec<String>)) -> PathBuf {
    let copy = part.with_file_name(name);
    std::fs::create_dir_all(&copy).unwrap();
    for e in std::fs::read_dir(part).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, copy.join(p.file_name().unwrap())).unwrap();
    }
    let csv = copy.join("compare.csv");
    let mut lines: Vec<String> = std::fs::read_to_string(&csv).unwrap().lines().map(String::from).collect();
    edit(&mut lines);
    std::fs::write(&csv, lines.join("\n") + "\n").unwrap();
    copy
}

/// `part`'s manifest through `edit`.
fn edit_manifest(part: &Path, edit: impl FnOnce(&mut serde_json::Value)) {
    let path = part.join("compare.shard.json");
    let mut m: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    edit(&mut m);
    std::fs::write(&path, serde_json::to_string_pretty(&m).unwrap()).unwrap();
}

#[test]
fn a_shard_changed_after_its_run_is_refused_naming_shard_file_and_row() {
    let dir = temp_dir("merge-integrity");
    let (p1, p2) = (shard(&dir, 1, &[]), shard(&dir, 2, &[]));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(p1.join("compare.shard.json")).unwrap()).unwrap();
    let files = m["files"].as_array().unwrap();
    assert_eq!(files[0]["name"], "compare.csv");
    assert_eq!(files[0]["rows"], 4, "2 cells × 2 controllers");
    assert_eq!(files[0]["sha256"].as_str().unwrap().len(), 64);

    // A value changed (a digit of the first row's a_w).
    let changed = tampered(&p1, "changed", |l| {
        let cells: Vec<&str> = l[1].split(',').collect();
        let aw = cells[5];
        let last = aw.chars().last().unwrap();
        let other = if last == '1' { '2' } else { '1' };
        let new = format!("{}{other}", &aw[..aw.len() - 1]);
        l[1] = l[1].replacen(aw, &new, 1);
    });
    let e = merge_error(&dir, &[&changed, &p2]);
    assert!(e.contains("shard 1/2: compare.csv is not the file the shard wrote (SHA-256"), "{e}");

    // A row deleted: the next row stands where it was.
    let deleted = tampered(&p1, "deleted", |l| {
        l.remove(2);
    });
    let e = merge_error(&dir, &[&deleted, &p2]);
    assert!(e.contains("shard 1/2: compare.csv row 2 (line 3) is (passive, paved, 50 kg, seed 2), the plan's is (smc, paved, 50 kg, seed 1)"), "{e}");

    // Two rows swapped.
    let swapped = tampered(&p2, "swapped", |l| l.swap(1, 3));
    let e = merge_error(&dir, &[&p1, &swapped]);
    assert!(e.contains("shard 2/2: compare.csv row 1 (line 2) is (passive, paved, 50 kg, seed 4), the plan's is (passive, paved, 50 kg, seed 3)"), "{e}");

    // The last row gone: the count.
    let short = tampered(&p2, "short", |l| {
        l.pop();
    });
    let e = merge_error(&dir, &[&p1, &short]);
    assert!(e.contains("shard 2/2: compare.csv has 3 rows, its cells 2..4 of the plan have 4"), "{e}");
}

#[test]
fn manifests_that_agree_on_a_plan_their_rows_are_not_of_are_refused() {
    let dir = temp_dir("merge-plan");
    let (p1, p2) = (shard(&dir, 1, &[]), shard(&dir, 2, &[]));
    // Both claim 6 seeds (and 6 cells, split 3 + 3) over rows of 4.
    for (p, range) in [(&p1, [0, 3]), (&p2, [3, 6])] {
        edit_manifest(p, |m| {
            m["plan"]["seeds"] = 6.into();
            m["cells"] = 6.into();
            m["cell_range"] = serde_json::json!(range);
        });
    }
    let e = merge_error(&dir, &[&p1, &p2]);
    assert!(e.contains("shard 1/2: compare.csv has 4 rows, its cells 0..3 of the plan have 6"), "{e}");
    // A shard of another plan is named by the field that differs.
    let other = dir.join("other");
    std::fs::create_dir_all(&other).unwrap();
    let o2 = shard(&other, 2, &["--set", "damper.ce_ns_m=900"]);
    let (q1, _) = (shard(&dir, 1, &[]), ());
    let e = merge_error(&dir, &[&q1, &o2]);
    assert!(e.contains("shard 2/2 is of another plan than shard 1/2: its plan's scenario ("), "{e}");
    let d2 = shard(&other, 2, &["--duration", "3"]);
    let e = merge_error(&dir, &[&q1, &d2]);
    assert!(e.contains("its plan's duration_s (3.0, not 2.0) differs"), "{e}");
}
