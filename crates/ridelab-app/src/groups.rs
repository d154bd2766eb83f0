//! The groups of inputs that several requests share: the models (`--damper`, `--occupant`), the
//! controller and driver (`--controller`, `--design-surface`, `--driver-mass`) and the ride
//! (`--road`, `--speed`, `--duration`, `--seed`, `--weighting-method`). Each input names its
//! scenario key through the declared table ([`crate::params`]).

use crate::params::{
    CONTROLLER, DAMPER, DESIGN_SURFACE, DRIVER_MASS, OCCUPANT, RIDE_DURATION, ROAD, SEED, SPEED,
    WEIGHTING_METHOD,
};
use crate::settings::{Params, Settings};
use ridelab::comfort::WeightingMethod;
use ridelab::control::ControllerKind;
use ridelab::damper::DamperModel;
use ridelab::occupant::OccupantModel;

/// The seat's damper and occupant, overriding `damper.model` and `seat.occupant`.
#[derive(Debug, Clone, Copy, Default)]
pub struct Models {
    /// The seat's damper.
    pub damper: Option<DamperModel>,
    /// The occupant on the cushion.
    pub occupant: Option<OccupantModel>,
}

impl Params for Models {
    fn settings(&self, s: &mut Settings) {
        s.param(&DAMPER, self.damper).param(&OCCUPANT, self.occupant);
    }
}

/// The controller of a run and the driver on the seat.
#[derive(Debug, Clone, Copy, Default)]
pub struct Control {
    /// The controller (default `control.controller`).
    pub controller: Option<ControllerKind>,
    /// The sliding surface designed from `control.smc.poles` instead of the printed C.
    pub design_surface: bool,
    /// The actual driver mass on the seat, kg (the controller keeps the nominal one).
    pub driver_mass_kg: Option<f64>,
}

impl Params for Control {
    fn settings(&self, s: &mut Settings) {
        s.param(&CONTROLLER, self.controller)
            .param(&DESIGN_SURFACE, self.design_surface.then_some("designed"))
            .param(&DRIVER_MASS, self.driver_mass_kg);
    }
}

/// The ride of a run.
#[derive(Debug, Clone, Default)]
pub struct Road {
    /// The road (`ride.road`); a new road takes its preset's speed unless `speed_m_s` is given.
    pub road: Option<String>,
    /// The vehicle speed, m/s.
    pub speed_m_s: Option<f64>,
    /// The evaluated ride time after the run-in, s.
    pub duration_s: Option<f64>,
    /// The seed of random roads.
    pub seed: Option<u64>,
    /// How the ride weights the cushion and floor by Wk.
    pub weighting_method: Option<WeightingMethod>,
}

impl Params for Road {
    fn settings(&self, s: &mut Settings) {
        s.param(&ROAD, self.road.as_deref());
        if self.road.is_some() {
            // A new road takes its preset's speed unless a speed is given.
            s.implied(&ROAD, SPEED.key, 0.0);
        }
        s.param(&SPEED, self.speed_m_s)
            .param(&RIDE_DURATION, self.duration_s)
            .param(&SEED, self.seed)
            .param(&WEIGHTING_METHOD, self.weighting_method.map(WeightingMethod::name));
    }
}
