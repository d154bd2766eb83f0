//! `transmissibility`: the stepped-sine transmissibility of Fig. 6.

use crate::error::Result;
use crate::groups::Control;
use crate::input::Input;
use crate::params::TRANSMISSIBILITY_AMPLITUDE;
use crate::progress::progress_bar;
use ridelab::control::ControllerKind;
use ridelab::experiments::transmissibility::{self, TransmissibilityResult};
use serde::{Serialize, Serializer};

/// Stepped-sine transmissibility of the seat, passive against a controller.
#[derive(Debug, Clone, Default)]
pub struct Transmissibility {
    /// The controller and driver.
    pub control: Control,
    /// The platform amplitude, m (`transmissibility.amplitude_m`).
    pub amplitude_m: Option<f64>,
}

/// The passive and controlled curves and the analytic passive one.
pub struct TransmissibilityReport {
    /// The experiment's result.
    pub result: TransmissibilityResult,
}

impl Transmissibility {
    /// Runs the request on `input`, with a progress bar on stderr.
    pub fn run(&self, input: &Input) -> Result<TransmissibilityReport> {
        let p = input.prepare(|s| {
            s.param(&TRANSMISSIBILITY_AMPLITUDE, self.amplitude_m).with(&self.control);
        })?;
        let kind = p.scenario.control.controller;
        let runs = if kind == ControllerKind::Passive { 1 } else { 2 };
        let bar = progress_bar((runs * p.scenario.transmissibility.points) as u64, "stepped sine");
        let result = transmissibility::run(&p.system, &p.scenario.transmissibility, kind, &|| bar.inc(1))?;
        bar.finish_and_clear();
        Ok(TransmissibilityReport { result })
    }
}

impl Serialize for TransmissibilityReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let r = &self.result;
        let main = r.controlled.as_ref().unwrap_or(&r.passive);
        serde_json::json!({
            "controller": main.controller,
            "driver_mass_kg": r.driver_mass_kg,
            "nominal_driver_mass_kg": r.nominal_driver_mass_kg,
            "amplitude_m": r.amplitude_m,
            "freq_hz": main.freq_hz,
            "displacement": main.displacement,
            "acceleration": main.acceleration,
            "peak": { "freq_hz": main.peak.freq_hz, "displacement": main.peak.value },
            "passive": {
                "displacement": r.passive.displacement,
                "acceleration": r.passive.acceleration,
                "peak": { "freq_hz": r.passive.peak.freq_hz, "displacement": r.passive.peak.value },
            },
            "analytic_passive_displacement": r.analytic_passive,
        })
        .serialize(s)
    }
}
