//! What the closed loop integrates: a plant with a damper in it, and the bases a seat stands on.

use crate::control::Observation;
use crate::damper::{Damper, Stroke};
use crate::state::StateVector;

/// A plant with a damper in it: its dynamics with the damper's state held over a step, and what
/// the controller sees. Time enters through an exogenous input (a road, a platform motion, a
/// held floor) evaluated once per RK4 stage time.
pub trait Plant {
    /// The plant's states.
    type State: StateVector;
    /// The exogenous input at an instant.
    type Input: Copy;
    /// The damper the controller commands.
    type Damper: Damper;
    /// The damper.
    fn damper(&self) -> &Self::Damper;
    /// The state at rest.
    fn rest(&self) -> Self::State;
    /// The input at time `t`, s.
    fn input(&self, t: f64) -> Self::Input;
    /// ṡ under input `u` with the damper in state `d`.
    fn derivative(
        &self,
        u: &Self::Input,
        s: &Self::State,
        d: &<Self::Damper as Damper>::State,
    ) -> Self::State;
    /// The damper's stroke.
    fn stroke(&self, u: &Self::Input, s: &Self::State) -> Stroke;
    /// The controller's view of the state under input `u` at time `t`.
    fn observe(&self, t: f64, u: &Self::Input, s: &Self::State) -> Observation;
}

/// What a seat stands on: a model whose output is the floor point's motion (the truck's cabin, a
/// vibration platform, a platform servo, a floor held by an external driver).
pub trait Base {
    /// The base's own states ([`NoState`](super::NoState) for a prescribed motion).
    type State: StateVector;
    /// Its exogenous input at an instant.
    type Input: Copy;
    /// The input at time `t`, s.
    fn input(&self, t: f64) -> Self::Input;
    /// Displacement (m) and velocity (m/s) of the floor point under the seat.
    fn floor(&self, u: &Self::Input, s: &Self::State) -> (f64, f64);
    /// The base's state derivative with the seat pushing down on the floor with `seat_force_n`, N.
    fn derivative(&self, u: &Self::Input, s: &Self::State, seat_force_n: f64) -> Self::State;
    /// The floor point's acceleration from the state derivative, m/s².
    fn floor_accel(&self, u: &Self::Input, s: &Self::State, ds: &Self::State) -> f64;
    /// Whether the seat's force moves the base (the two-way coupled truck). A base that does
    /// not feel it can be integrated on its own, once for any number of seats
    /// ([`FloorTrack`](super::FloorTrack)).
    fn feels_seat(&self) -> bool;
}
