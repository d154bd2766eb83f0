//! What the seat needs of its occupant: its states, its mass, the force it and the cushion put
//! on the seat frame, and its named outputs.

use crate::state::StateVector;

/// The cushion between the seat frame and the occupant's seat-contact point: k2 and c2 of the
/// paper (Section 4.1, identified with Eq. 20).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cushion {
    /// k2, N/m.
    pub stiffness_n_m: f64,
    /// c2, N·s/m.
    pub damping_ns_m: f64,
}

impl Cushion {
    /// The cushion's force for the contact point `dx` (m) and `dv` (m/s) above the frame,
    /// N: k2·(q2 − q1) + c2·(q̇2 − q̇1), positive when the cushion is stretched (it pulls the
    /// occupant down and the frame up).
    #[inline(always)]
    pub fn force_n(&self, dx_m: f64, dv_m_s: f64) -> f64 {
        self.stiffness_n_m * dx_m + self.damping_ns_m * dv_m_s
    }
}

/// An occupant of the seat: a rigid mass (the paper's driver, `RigidOccupant`)
/// or a lumped biodynamic model (`LumpedOccupant`). Its state size is a
/// compile-time constant of its state type; only the occupant reads its own states.
///
/// The occupant's seat-contact point (q2 of the paper) rests on the cushion; it may carry a mass
/// or none (a point between the cushion and the body's own tissue), so its velocity and
/// acceleration may depend on the frame's motion and the cushion: every method that gives them
/// takes the frame's motion and the cushion.
pub trait Occupant {
    /// The occupant's states.
    type State: StateVector;
    /// Total mass, kg.
    fn mass_kg(&self) -> f64;
    /// The state at rest (static equilibrium).
    fn rest(&self) -> Self::State {
        Self::State::zero()
    }
    /// Displacement (m) and velocity (m/s) of the seat-contact point (q2, q̇2 of the paper) on a
    /// frame at `frame_m` (q1), `frame_m_s` (q̇1) through `cushion`.
    fn contact(&self, s: &Self::State, frame_m: f64, frame_m_s: f64, cushion: &Cushion) -> (f64, f64);
    /// The occupant's state derivative on a seat frame at `frame_m` (q1) and `frame_m_s` (q̇1)
    /// through the cushion, and the force the cushion puts on the frame, N (upward positive).
    fn derivative(
        &self,
        s: &Self::State,
        frame_m: f64,
        frame_m_s: f64,
        cushion: &Cushion,
    ) -> (Self::State, f64);
    /// Acceleration of the seat-contact point (q̈2, the cushion accelerometer), m/s², from a state
    /// derivative `ds` with the frame at velocity `frame_m_s` and acceleration `frame_m_s2`.
    fn contact_accel(&self, ds: &Self::State, frame_m_s: f64, frame_m_s2: f64, cushion: &Cushion) -> f64;
    /// Head acceleration from a state derivative, m/s², for occupants that have a head.
    fn head_accel(&self, _ds: &Self::State) -> Option<f64> {
        None
    }
}
