//! `durability`: the long resonance excitation while the fluid heats (Fig. 8).

use crate::error::Result;
use crate::groups::Control;
use crate::input::Input;
use crate::params::DURABILITY_DURATION;
use crate::progress::progress_bar;
use ridelab::experiments::durability::{self, DurabilityResult};
use serde::Serialize;

/// The resonance excitation of `durability.duration_s` while the ER fluid heats.
#[derive(Debug, Clone, Default)]
pub struct Durability {
    /// The controller and driver.
    pub control: Control,
    /// The excitation's length, s (`durability.duration_s`).
    pub duration_s: Option<f64>,
}

/// The experiment's result, serialised as it is.
#[derive(Serialize)]
#[serde(transparent)]
pub struct DurabilityReport {
    /// The experiment's result.
    pub result: DurabilityResult,
}

impl Durability {
    /// Runs the request on `input`, with a progress bar on stderr.
    pub fn run(&self, input: &Input) -> Result<DurabilityReport> {
        let p = input.prepare(|s| {
            s.param(&DURABILITY_DURATION, self.duration_s).with(&self.control);
        })?;
        let bar = progress_bar(1000, "durability");
        let result =
            durability::run(&p.system, &p.scenario.durability, p.scenario.control.controller, &|f| {
                bar.set_position((f * 1000.0) as u64)
            })?;
        bar.finish_and_clear();
        Ok(DurabilityReport { result })
    }
}
