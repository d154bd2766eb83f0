//! `occupant`: an occupant model alone on a rigid seat.

use crate::error::Result;
use crate::input::{Input, Prepared};
use crate::params::OCCUPANT_MODEL;
use ridelab::experiments::occupant::{self, OccupantResult};
use ridelab::occupant::{OccupantMass, OccupantModel};
use serde::Serialize;

/// The frequencies of the response when none are asked for.
pub const DEFAULT_POINTS: usize = 200;

/// Apparent mass and seat-to-head transmissibility of an occupant over 0.2-20 Hz.
#[derive(Debug, Clone)]
pub struct Occupant {
    /// The occupant (default `seat.occupant`).
    pub model: Option<OccupantModel>,
    /// Scale the model to this total mass, kg (else its published masses, or
    /// `seat.driver_mass_kg` for a model without masses of its own).
    pub mass_kg: Option<f64>,
    /// Frequencies of the response, log-spaced.
    pub points: usize,
}

impl Default for Occupant {
    fn default() -> Self {
        Self { model: None, mass_kg: None, points: DEFAULT_POINTS }
    }
}

/// The response and where its mass came from.
#[derive(Serialize)]
pub struct OccupantReport {
    /// The experiment's result.
    #[serde(flatten)]
    pub result: OccupantResult,
    /// `published`, `driver_mass_kg` or `--mass`.
    pub mass_source: &'static str,
}

impl Occupant {
    /// Runs the request on `input`.
    pub fn run(&self, input: &Input) -> Result<OccupantReport> {
        let mut scenario = input.scenario(|s| {
            s.param(&OCCUPANT_MODEL, self.model);
        })?;
        let model = scenario.seat.occupant;
        let (mass, source) = match self.mass_kg {
            Some(m) => {
                scenario.seat.driver_mass_kg = m;
                (OccupantMass::DriverMass, "--mass")
            }
            None if model.takes_driver_mass() => (OccupantMass::DriverMass, "driver_mass_kg"),
            None => (OccupantMass::Published, "published"),
        };
        scenario.seat.occupant_mass = mass;
        let p = Prepared::build(scenario)?;
        let result = occupant::run(model.name(), model.unverified(), &p.system.occupant(), self.points)?;
        Ok(OccupantReport { result, mass_source: source })
    }
}
