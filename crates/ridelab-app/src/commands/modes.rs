//! `modes`: natural frequencies, damping ratios and the passive transmissibility peak.

use crate::error::Result;
use crate::input::Input;
use crate::params::DRIVER_MASS;
use ridelab::experiments::modes::{self, ModesReport as ModesResult};
use ridelab::seat::LinearSeat;
use serde::Serialize;

/// The modes of the seat and the truck at a driver mass.
#[derive(Debug, Clone, Default)]
pub struct Modes {
    /// The actual driver mass on the seat, kg.
    pub driver_mass_kg: Option<f64>,
}

/// The modes, serialised as they are, and the linear seat they are of.
#[derive(Serialize)]
#[serde(transparent)]
pub struct ModesReport {
    /// The experiment's result.
    pub result: ModesResult,
    /// The seat's linear model (for its frequency response).
    #[serde(skip)]
    pub seat: LinearSeat,
}

impl Modes {
    /// Runs the request on `input`.
    pub fn run(&self, input: &Input) -> Result<ModesReport> {
        let p = input.prepare(|s| {
            s.param(&DRIVER_MASS, self.driver_mass_kg);
        })?;
        Ok(ModesReport { result: modes::run(&p.system)?, seat: p.system.linear_seat() })
    }
}
