//! The bases of the paper's experiments: a prescribed platform motion (the seat rig, Fig. 5; or
//! a floor held by an external driver) and the truck on a road (Section 5, Fig. 9).

use super::plant::Base;
use super::platform::{PlatformInput, PlatformMotion};
use crate::road::{RoadInput, RoadProfile};
use crate::state::NoState;
use crate::truck::{Truck, TruckState};

/// A platform whose motion is prescribed: it has no states and the seat does not load it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prescribed<F> {
    /// The motion.
    pub motion: F,
}

impl<F: PlatformInput> Base for Prescribed<F> {
    type State = NoState;
    type Input = PlatformMotion;

    #[inline(always)]
    fn input(&self, t: f64) -> PlatformMotion {
        self.motion.at(t)
    }

    #[inline(always)]
    fn floor(&self, u: &PlatformMotion, _: &NoState) -> (f64, f64) {
        (u.q0_m, u.v0_m_s)
    }

    #[inline(always)]
    fn derivative(&self, _: &PlatformMotion, _: &NoState, _: f64) -> NoState {
        NoState
    }

    #[inline(always)]
    fn floor_accel(&self, u: &PlatformMotion, _: &NoState, _: &NoState) -> f64 {
        u.a0_m_s2
    }

    fn feels_seat(&self) -> bool {
        false
    }
}

/// The truck driven by a sampled road: the seat stands on its cabin floor point q0 = z9 − e·z11.
#[derive(Debug, Clone, Copy)]
pub struct TruckOnRoad<R> {
    /// The truck.
    pub truck: Truck,
    /// The road under its tyres (`&RoadSignal`, or a [`StreamingRoad`](crate::road::StreamingRoad)).
    pub road: R,
}

impl<R: RoadProfile> Base for TruckOnRoad<R> {
    type State = TruckState;
    type Input = RoadInput;

    #[inline(always)]
    fn input(&self, t: f64) -> RoadInput {
        self.road.at(t)
    }

    #[inline(always)]
    fn floor(&self, _: &RoadInput, z: &TruckState) -> (f64, f64) {
        self.truck.floor_point(z)
    }

    #[inline(always)]
    fn derivative(&self, road: &RoadInput, z: &TruckState, seat_force_n: f64) -> TruckState {
        self.truck.derivative(z, road.front_m, road.rear_m, seat_force_n)
    }

    #[inline(always)]
    fn floor_accel(&self, _: &RoadInput, _: &TruckState, dz: &TruckState) -> f64 {
        self.truck.floor_point(dz).1
    }

    fn feels_seat(&self) -> bool {
        self.truck.feels_seat()
    }
}
