//! Where outputs go when the target is not an ordinary file, or another run is writing there:
//! devices and FIFOs are written in place (never replaced by a renamed file), a write error names
//! the path, and one `--out` directory takes one run at a time.

use crate::common::{ridelab, temp_dir};
use std::os::unix::fs::FileTypeExt;
use std::process::{Command, Stdio};

const MEASURED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/data/seat_test_measured.csv");

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `ridelab fit` of the example test, writing the fitted scenario to `target`.
fn fit_to(target: &str) -> std::process::Output {
    ridelab(&["fit", MEASURED, "--fit", "damper.ce_ns_m=800:1600", "--emit-toml", target])
}

/// A character device `major:minor` made in `dir` (a copy of /dev/null or /dev/full, so that a
/// wrong rename cannot replace the system's); None where this user cannot make devices.
fn device(dir: &std::path::Path, name: &str, minor: u32) -> Option<std::path::PathBuf> {
    let path = dir.join(name);
    let ok = Command::new("mknod").arg(&path).args(["c", "1", &minor.to_string()]).status();
    ok.map(|s| s.success()).unwrap_or(false).then_some(path)
}

#[test]
fn a_fifo_is_written_through_not_replaced() {
    let dir = temp_dir("fifo");
    let fifo = dir.join("fitted.pipe");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let mut reader = Command::new("cat").arg(&fifo).stdout(Stdio::piped()).spawn().unwrap();
    let out = fit_to(fifo.to_str().unwrap());
    let still = std::fs::symlink_metadata(&fifo).map(|m| m.file_type().is_fifo()).unwrap_or(false);
    if !still {
        reader.kill().unwrap(); // blocked opening the FIFO that a rename took away
    }
    assert!(still, "still a FIFO");
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(reader.wait_with_output().unwrap().stdout).unwrap();
    assert!(text.contains("# Fitted by `ridelab fit`") && text.contains("ce_ns_m"), "{text}");
}

#[test]
fn a_device_is_written_in_place_and_its_write_error_names_it() {
    let dir = temp_dir("devices");
    let (Some(null), Some(full)) = (device(&dir, "null", 3), device(&dir, "full", 7)) else {
        eprintln!("skipped: cannot make device nodes here");
        return;
    };
    let out = fit_to(null.to_str().unwrap());
    assert!(out.status.success(), "{}", stderr(&out));
    let grid = ["--set", "damper.ce_ns_m=400,800", "--roads", "paved", "--seeds", "1", "--duration", "5"];
    let out = ridelab(&[&["sweep"][..], &grid, &["--parquet", full.to_str().unwrap()]].concat());
    let err = stderr(&out);
    assert!(!out.status.success(), "a full device is an error");
    assert!(
        err.contains(&format!("cannot write {}: No space left on device", full.display()))
            && err.contains("not written")
            && err.matches("No space left").count() == 1,
        "{err}"
    );
    for d in [&null, &full] {
        assert!(
            std::fs::symlink_metadata(d).unwrap().file_type().is_char_device(),
            "{} replaced",
            d.display()
        );
    }
}

#[test]
fn dev_stdout_is_the_standard_output() {
    let out = fit_to("/dev/stdout");
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(String::from_utf8_lossy(&out.stdout).contains("# Fitted by `ridelab fit`"));
    assert!(std::fs::symlink_metadata("/dev/stdout").unwrap().file_type().is_symlink(), "still the link");
}

#[test]
fn a_link_to_a_device_beside_the_outputs_is_refused() {
    let dir = temp_dir("device-link");
    let link = dir.join("fitted.toml");
    std::os::unix::fs::symlink("/dev/null", &link).unwrap();
    let out = fit_to(link.to_str().unwrap());
    let err = stderr(&out);
    assert!(!out.status.success() && err.contains("is a link to a character device: refused"), "{err}");
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
}

/// The holder of `dir`'s lock as another process sees it: a held `flock` with the pid in it.
fn hold(dir: &std::path::Path, pid: u32) -> std::fs::File {
    use std::io::Write;
    let mut f = std::fs::File::create(dir.join(ridelab_cli::LOCK_FILE)).unwrap();
    f.try_lock().unwrap();
    writeln!(f, "{pid}").unwrap();
    f
}

#[test]
fn a_second_run_into_one_out_is_refused_naming_the_directory_and_the_holder() {
    let dir = temp_dir("locked-out");
    let d = dir.to_str().unwrap();
    let held = hold(&dir, 4242);
    let out = ridelab(&["ride", "--duration", "5", "--out", d, "--json"]);
    let err = stderr(&out);
    assert!(!out.status.success(), "refused while held");
    assert!(
        err.contains(&format!("output directory {d} is in use by another ridelab run (pid 4242)")),
        "{err}"
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "nothing written but the holder's lock");
    drop(held);
    let out = ridelab(&["ride", "--duration", "5", "--out", d, "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(!dir.join(ridelab_cli::LOCK_FILE).exists(), "the lock file goes with its run");
}

#[test]
fn a_running_ride_holds_its_out_and_a_killed_one_blocks_nobody() {
    let dir = temp_dir("two-rides");
    let d = dir.to_str().unwrap();
    let mut first = Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(["ride", "--duration", "30000", "--seed", "1", "--out", d, "--json"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let lock = dir.join(ridelab_cli::LOCK_FILE);
    let pid = first.id().to_string();
    let t0 = std::time::Instant::now();
    while std::fs::read_to_string(&lock).map(|s| s.trim() != pid).unwrap_or(true) {
        assert!(t0.elapsed().as_secs() < 20, "the first ride never took its lock");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let second = ridelab(&["ride", "--duration", "5", "--seed", "2", "--out", d, "--json"]);
    let err = stderr(&second);
    assert!(!second.status.success() && err.contains(&format!("(pid {pid})")), "{err}");
    first.kill().unwrap();
    first.wait().unwrap();
    assert!(lock.exists(), "kill -9 leaves the file");
    let third = ridelab(&["ride", "--duration", "5", "--seed", "3", "--out", d, "--json"]);
    assert!(third.status.success(), "a stale lock file blocks nobody: {}", stderr(&third));
}
