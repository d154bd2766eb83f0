//! A damper written by a user against the public trait, plugged into the paper's seat: the
//! passive stepped-sine transmissibility of the seat with it (the paper's Fig. 6 method).
//!
//! `cargo run --release --example custom_damper` prints one JSON object.

use ridelab::control::classic::Passive;
use ridelab::damper::{LinearCoefficients, PassiveDamper, Stroke};
use ridelab::experiments::rig::RigTiming;
use ridelab::experiments::transmissibility::curve_with;
use ridelab::scenario::sections::TransmissibilityConfig;
use ridelab::signals::{self, Signal};
use ridelab::System;

/// A linear viscous damper with a gas spring: F = k·x + c·v, nothing to command.
#[derive(Debug, Clone, Copy)]
struct Viscous {
    /// N/m.
    k_n_m: f64,
    /// N·s/m.
    c_ns_m: f64,
}

impl PassiveDamper for Viscous {
    fn nominal_command_signal(&self) -> &'static Signal {
        &signals::FIELD_KV_MM
    }
    fn passive_force_n(&self, s: Stroke) -> f64 {
        self.k_n_m * s.x_m + self.c_ns_m * s.v_m_s
    }
    fn passive_coefficients(&self) -> LinearCoefficients {
        LinearCoefficients { stiffness_n_m: self.k_n_m, damping_ns_m: self.c_ns_m }
    }
}

fn main() -> ridelab::Result<()> {
    let system = System::default();
    // The identified k_e and c_e of the paper's ER damper, as a plain viscous damper.
    let seat = system.er_seat().with_damper(Viscous { k_n_m: 1114.86, c_ns_m: 1429.84 });
    let cfg = TransmissibilityConfig { points: 48, f_min_hz: 0.8, f_max_hz: 4.0, ..Default::default() };
    let curve = curve_with(&seat, || Ok(Passive), RigTiming::of(&system), &cfg, &|| {})?;
    let exact = ridelab::linear::peak(0.5, 10.0, |f| seat.linear_model().transmissibility(f).norm());
    let out = serde_json::json!({
        "peak_transmissibility": curve.peak.value,
        "peak_hz": curve.peak.freq_hz,
        "analytic_peak_transmissibility": exact.value,
        "analytic_peak_hz": exact.freq_hz,
        "frequencies": curve.freq_hz.len(),
        "amplitude_m": cfg.amplitude_m,
    });
    println!("{out}");
    Ok(())
}
