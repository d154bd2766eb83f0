//! What the command-line tests share: running the binary, its JSON, scratch directories, the
//! rig emulator as a process.
#![allow(dead_code)]

use std::process::{Command, Output};

pub fn ridelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ridelab")).args(args).output().expect("run ridelab")
}

pub fn json(out: &Output) -> serde_json::Value {
    assert!(out.status.success(), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("one JSON object on stdout")
}

pub fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ridelab-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `text` to `dir/name`; returns the path as a string for an argument.
pub fn write_in(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// A free UDP port on loopback.
pub fn free_port() -> u16 {
    std::net::UdpSocket::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port()
}

/// Starts `ridelab rig` and returns once it says it is listening.
pub fn spawn_rig(port: u16) -> std::process::Child {
    spawn_rig_with(port, &[])
}

/// Starts `ridelab rig` with `extra` arguments; returns once it says it is listening, with the
/// rest of its stderr.
pub fn listening_rig(
    port: u16,
    extra: &[&str],
) -> (std::process::Child, std::io::BufReader<std::process::ChildStderr>) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_ridelab"))
        .args(["rig", "--listen", &format!("127.0.0.1:{port}"), "--ideal"])
        .args(extra)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut reader = std::io::BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    reader.read_line(&mut line).unwrap();
    assert!(line.contains("listening"), "{line}");
    (child, reader)
}

/// Starts `ridelab rig` with `extra` arguments and returns once it says it is listening.
pub fn spawn_rig_with(port: u16, extra: &[&str]) -> std::process::Child {
    let (child, mut reader) = listening_rig(port, extra);
    // Keep draining the rig's stderr so that its last words do not meet a closed pipe.
    std::thread::spawn(move || std::io::copy(&mut reader, &mut std::io::sink()));
    child
}
