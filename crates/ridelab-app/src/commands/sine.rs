//! `sine`: the resonance response of Fig. 7.

use crate::error::Result;
use crate::groups::Control;
use crate::input::Input;
use crate::params::{SINE_AMPLITUDE, SINE_DURATION, SINE_FREQ};
use ridelab::experiments::resonance::{self, SineResult};
use serde::{Serialize, Serializer};

/// A sinusoidal platform at one frequency, uncontrolled against controlled.
#[derive(Debug, Clone, Default)]
pub struct Sine {
    /// The controller and driver.
    pub control: Control,
    /// The platform frequency, Hz (`sine.freq_hz`).
    pub freq_hz: Option<f64>,
    /// The platform amplitude, m (`sine.amplitude_m`).
    pub amplitude_m: Option<f64>,
    /// The simulated time, s (`sine.duration_s`).
    pub duration_s: Option<f64>,
}

/// The time histories and steady-state fundamentals of both runs.
pub struct SineReport {
    /// The experiment's result.
    pub result: SineResult,
}

impl Sine {
    /// Runs the request on `input`.
    pub fn run(&self, input: &Input) -> Result<SineReport> {
        let p = input.prepare(|s| {
            s.param(&SINE_FREQ, self.freq_hz)
                .param(&SINE_AMPLITUDE, self.amplitude_m)
                .param(&SINE_DURATION, self.duration_s)
                .with(&self.control);
        })?;
        let result = resonance::run(&p.system, &p.scenario.sine, p.scenario.control.controller)?;
        Ok(SineReport { result })
    }
}

impl Serialize for SineReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let r = &self.result;
        let c = &r.controlled;
        let mut summary = serde_json::json!({
            "freq_hz": r.freq_hz,
            "amplitude_m": r.amplitude_m,
            "driver_mass_kg": r.driver_mass_kg,
            "controller": c.controller,
            "q2_amplitude_m": c.q2_amplitude_m,
            "accel_amplitude_m_s2": c.accel_amplitude_m_s2,
            c.command_rms.key(): c.command_rms.value,
            c.saturated_fraction.key(): c.saturated_fraction.value,
            "passive": r.passive,
        });
        if let Some(h) = c.head_accel_amplitude_m_s2 {
            summary["head_accel_amplitude_m_s2"] = h.into();
        }
        if let Some(e) = &r.end_stops {
            summary["end_stops"] = serde_json::json!(e);
        }
        summary.serialize(s)
    }
}
