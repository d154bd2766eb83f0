//! The truck with the seat on a road: the plant of the ride simulation and of the
//! hardware-in-the-loop model.

use super::closed_loop::{opposing, Plant};
use super::{RideModel, RideState, RoadInput};
use crate::control::Observation;
use crate::damper::ErDamper;
use crate::road::RoadSignal;

/// Truck + seat + ER damper driven by a sampled road.
#[derive(Debug, Clone)]
pub struct RidePlant<'a> {
    pub model: RideModel,
    pub damper: ErDamper,
    pub road: &'a RoadSignal,
}

impl RidePlant<'_> {
    /// Floor displacement and velocity under the seat.
    #[inline(always)]
    pub fn floor(&self, s: &RideState) -> (f64, f64) {
        self.model.truck.floor_point(s.as_slice())
    }
}

impl Plant<16> for RidePlant<'_> {
    type Input = RoadInput;

    #[inline(always)]
    fn input(&self, t: f64) -> RoadInput {
        self.road.at(t)
    }

    #[inline(always)]
    fn controllable_force_n(&self, field_kv_mm: f64) -> f64 {
        self.damper.controllable_force_n(field_kv_mm)
    }

    #[inline(always)]
    fn derivative(&self, road: &RoadInput, s: &RideState, f_er_n: f64) -> RideState {
        let (_, v0) = self.floor(s);
        let u = opposing(f_er_n, s[14] - v0);
        self.model.derivative(s, *road, u)
    }

    #[inline(always)]
    fn observe(&self, _road: &RoadInput, s: &RideState) -> Observation {
        let (q0, v0) = self.floor(s);
        Observation { x: s.fixed_rows::<4>(12).into_owned(), q0, v0 }
    }
}
