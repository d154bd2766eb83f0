//! The seat as a co-simulation block driven one step at a time from outside, as another
//! simulator would: a floor sine of 1.6 Hz, ±20 mm, held over each 1 ms step, the outputs read
//! by name.
//!
//! `cargo run --release --example cosim` prints one JSON object.

use ridelab::control::ControllerKind;
use ridelab::System;

fn main() -> ridelab::Result<()> {
    let system = System::default();
    let mut block = system.seat_block(ControllerKind::Passive)?;
    let (amp, freq, dt, duration) = (0.02, 1.6, 1e-3, 20.0);
    let w = 2.0 * std::f64::consts::PI * freq;
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let steps = (duration / dt) as usize;
    for k in 0..steps {
        let t = k as f64 * dt;
        block.set("floor_m", amp * (w * t).sin())?;
        block.set("floor_velocity_m_s", amp * w * (w * t).cos())?;
        block.step(dt)?;
        if block.time_s() > duration - 5.0 {
            let q2 = block.get("q2_m")?;
            lo = lo.min(q2);
            hi = hi.max(q2);
        }
    }
    let names: Vec<&str> = block.outputs().iter().map(|s| s.name).collect();
    let out = serde_json::json!({
        "q2_amplitude_m": 0.5 * (hi - lo),
        "floor_amplitude_m": amp,
        "freq_hz": freq,
        "step_s": dt,
        "inputs": block.inputs().iter().map(|s| s.name).collect::<Vec<_>>(),
        "outputs": names,
    });
    println!("{out}");
    Ok(())
}
