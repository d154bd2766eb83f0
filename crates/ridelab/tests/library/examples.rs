//! The examples a user runs (`cargo run --release --example NAME`) print the keys they promise,
//! with values checked against something independent of them.

use ridelab::control::ControllerKind;
use ridelab::linear::peak;
use ridelab::ride::{self, RideConfig};
use ridelab::System;
use serde_json::Value;
use std::path::PathBuf;

/// Runs the example `name` (cargo builds the examples before the integration tests).
fn example(name: &str) -> Value {
    let deps = std::env::current_exe().unwrap().parent().unwrap().to_path_buf();
    let exe: PathBuf = deps.parent().unwrap().join("examples").join(name);
    let out = std::process::Command::new(&exe).output().unwrap_or_else(|e| panic!("{}: {e}", exe.display()));
    assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{name}: not one JSON object: {e}"))
}

fn number(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("no number {key} in {v}"))
}

#[test]
fn custom_damper_gives_the_passive_seats_transmissibility() {
    let v = example("custom_damper");
    // The same k_e, c_e as the ER damper at zero field: the paper's passive seat, analytically.
    let seat = System::default().linear_seat();
    let exact = peak(0.5, 10.0, |f| seat.transmissibility(f).norm());
    assert!((number(&v, "peak_transmissibility") / exact.value - 1.0).abs() < 5e-3, "{v}");
    assert!((number(&v, "peak_hz") - exact.freq_hz).abs() < 0.05, "{v}");
}

#[test]
fn custom_controller_equals_the_built_in_skyhook_of_the_same_gain() {
    let v = example("custom_controller");
    let mut system = System::default();
    system.control.skyhook.c_sky_ns_m = 2000.0;
    let cfg = RideConfig { road: "paved".into(), duration_s: 60.0, ..Default::default() };
    let (spec, road) = ride::RideRoad::plan(&system, &cfg, None).unwrap();
    let ride_of =
        |kind| ride::run(&system, &cfg, system.controller(kind).unwrap(), &spec, &road).unwrap().summary;
    let (sky, passive) = (ride_of(ControllerKind::Skyhook), ride_of(ControllerKind::Passive));
    // The same numbers (to the JSON round trip's last digit): the public API is the built-in path.
    let same = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-14;
    assert!(same(number(&v, "aw_m_s2"), sky.cushion.aw_m_s2), "{v} vs {}", sky.cushion.aw_m_s2);
    assert!(same(number(&v, "aw_rel_passive"), sky.cushion.aw_m_s2 / passive.cushion.aw_m_s2), "{v}");
}

#[test]
fn cosim_gives_the_steady_sine_response() {
    let v = example("cosim");
    let seat = System::default().linear_seat();
    let expected = 0.02 * seat.transmissibility(1.6).norm();
    // Held inputs lag the sine by half a step: 0.5 % at 1.6 Hz and 1 ms is generous.
    assert!((number(&v, "q2_amplitude_m") / expected - 1.0).abs() < 5e-3, "{v} vs {expected}");
    let outputs: Vec<&str> = v["outputs"].as_array().unwrap().iter().filter_map(|s| s.as_str()).collect();
    for name in
        ["q1_m", "q2_m", "travel_m", "cushion_accel_m_s2", "damper_force_n", "demand_n", "field_kv_mm"]
    {
        assert!(outputs.contains(&name), "{name} missing from {outputs:?}");
    }
}
