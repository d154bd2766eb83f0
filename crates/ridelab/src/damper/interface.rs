//! What the seat, the semi-active stage and the controllers need of a damper: its force for a
//! stroke and its state, what a command can change of it, and the inverse that turns a demanded
//! force into a command.

use crate::signals::Signal;

/// The motion across the damper: the suspension travel x = q1 − q0 (m, extension positive) and
/// its rate v = q̇1 − q̇0 (m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stroke {
    /// x = q1 − q0, m.
    pub x_m: f64,
    /// v = q̇1 − q̇0, m/s.
    pub v_m_s: f64,
}

/// The passive linear part of a damper (its stiffness and viscous damping at the minimum
/// command and the reference state): the controller's model and the linear analyses use it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearCoefficients {
    /// Stiffness, N/m.
    pub stiffness_n_m: f64,
    /// Viscous damping, N·s/m.
    pub damping_ns_m: f64,
}

/// `force_n` with the sign that opposes the velocity `v_m_s`: `force_n` for v > 0, `−force_n`
/// for v < 0, 0 at rest (and for a NaN velocity).
///
/// Written as two selects rather than nested branches: the compiler makes each a branch-free
/// select, so that the batched kernel's lanes ([`Lanes::from_fn`](crate::lanes::Lanes::from_fn))
/// take it as one vector compare and blend instead of a branch per ride (the sign of v is not
/// predictable).
#[inline(always)]
pub fn opposing(force_n: f64, v_m_s: f64) -> f64 {
    let backwards = if v_m_s < 0.0 { -force_n } else { 0.0 };
    if v_m_s > 0.0 {
        force_n
    } else {
        backwards
    }
}

/// A damper of the seat suspension: one file behind this trait is all a new damper needs (the
/// ER damper of the paper is [`ErDamper`](super::ErDamper); an MR damper, a passive one or a
/// user's own plug in the same way, with every controller through the same semi-active stage).
///
/// The damper's force resists the stroke: positive when it opposes a positive v = q̇1 − q̇0; the
/// seat frame feels −F, the cabin floor +F. The *controllable* force of a command is the force
/// it adds to the one at the minimum command; a controller's demand (u of Eq. 9) is such a force.
///
/// The damper keeps its own state (a field lag, a temperature, a hysteresis variable), held
/// over each integration step and advanced by [`begin_step`](Damper::begin_step) and
/// [`end_step`](Damper::end_step) around it.
///
/// # Example: a passive linear damper written by a user
/// A damper with nothing to command implements [`PassiveDamper`] and is a `Damper` by that.
/// ```
/// use ridelab::damper::{Damper, LinearCoefficients, PassiveDamper, Stroke};
/// use ridelab::signals::{self, Signal};
///
/// /// F = k·x + c·v: no command, nothing to control.
/// struct Viscous { k_n_m: f64, c_ns_m: f64 }
///
/// impl PassiveDamper for Viscous {
///     fn nominal_command_signal(&self) -> &'static Signal { &signals::FIELD_KV_MM }
///     fn passive_force_n(&self, s: Stroke) -> f64 { self.k_n_m * s.x_m + self.c_ns_m * s.v_m_s }
///     fn passive_coefficients(&self) -> LinearCoefficients {
///         LinearCoefficients { stiffness_n_m: self.k_n_m, damping_ns_m: self.c_ns_m }
///     }
/// }
///
/// let d = Viscous { k_n_m: 1114.86, c_ns_m: 1429.84 };
/// let f = d.force_n(&(), Stroke { x_m: 0.01, v_m_s: 0.1 });
/// assert!((f - (11.1486 + 142.984)).abs() < 1e-9);
/// // Plugged into the paper's seat: the passive transmissibility peak near 1.6 Hz.
/// let system = ridelab::System::default();
/// let seat = system.er_seat().with_damper(d);
/// let peak = ridelab::linear::peak(0.5, 10.0, |f| {
///     seat.linear_model().transmissibility(f).norm()
/// });
/// assert!((peak.freq_hz - 1.6).abs() < 0.05);
/// ```
pub trait Damper {
    /// The damper's own state: command dynamics, temperature, internal variables.
    type State: Copy + std::fmt::Debug;
    /// The signal the damper is commanded with (`field_kv_mm` for ER, `coil_voltage_v` for MR).
    fn command_signal(&self) -> &'static Signal;
    /// The admissible commands [min, max] in the command's unit; the minimum is the passive one.
    fn command_range(&self) -> (f64, f64);
    /// The state at rest with the minimum command.
    fn initial_state(&self) -> Self::State;
    /// The force for the stroke `stroke` in state `state`, N, from the static equilibrium: a
    /// constant preload ([`preload_n`](Damper::preload_n)) is not in it.
    fn force_n(&self, state: &Self::State, stroke: Stroke) -> f64;
    /// The constant force at rest that [`force_n`](Damper::force_n) leaves out, N (an MR
    /// damper's accumulator preload): the seat's height adjustment balances it at rest as it
    /// balances gravity, so the seat does not feel it; a dyno measures it.
    fn preload_n(&self) -> f64 {
        0.0
    }
    /// The force `command` would add at this instant to the force of the minimum command, N
    /// (positive opposing a positive stroke velocity).
    fn controllable_force_n(&self, state: &Self::State, stroke: Stroke, command: f64) -> f64;
    /// The range [lo, hi] of controllable forces at this instant, N: what the semi-active stage
    /// clips a demand to (Eq. 18 for the ER damper).
    fn controllable_range_n(&self, state: &Self::State, stroke: Stroke) -> (f64, f64) {
        let (lo, hi) = self.command_range();
        let (a, b) =
            (self.controllable_force_n(state, stroke, lo), self.controllable_force_n(state, stroke, hi));
        (a.min(b), a.max(b))
    }
    /// The command that best produces the controllable force `force_n` (within
    /// [`controllable_range_n`](Damper::controllable_range_n)) at this instant (Eq. 19 for ER).
    fn command_for(&self, state: &Self::State, stroke: Stroke, force_n: f64) -> f64;
    /// Holds `command` from now on; the damper's command dynamics (a lag) move towards it.
    fn hold(&self, state: &mut Self::State, command: f64);
    /// The command in effect (after any lag), in the command's unit.
    fn applied_command(&self, state: &Self::State) -> f64;
    /// At the start of an integration step of `dt_s`: the command dynamics advance.
    fn begin_step(&self, _state: &mut Self::State, _dt_s: f64) {}
    /// At the end of an integration step of `dt_s` that moved the stroke from `from` to `to`: the
    /// internal variables (temperature, hysteresis) advance.
    fn end_step(&self, _state: &mut Self::State, _from: Stroke, _to: Stroke, _dt_s: f64) {}
    /// The passive linear part at the reference state.
    fn linear(&self) -> LinearCoefficients;
    /// The steepest dF/dv the damper has anywhere, N·s/m, for the step-size check: its linear
    /// damping, unless it is steeper somewhere (a table's steepest cubic).
    fn stiffest_damping_ns_m(&self) -> f64 {
        self.linear().damping_ns_m
    }
}

/// A passive linear damper with the given coefficients: the linearisation of any damper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearDamper {
    /// The coefficients.
    pub coefficients: LinearCoefficients,
    /// The command signal of the damper it stands for.
    pub command: &'static Signal,
}

impl LinearDamper {
    /// The linearisation of `damper`.
    pub fn of<D: Damper>(damper: &D) -> Self {
        Self { coefficients: damper.linear(), command: damper.command_signal() }
    }
}

impl PassiveDamper for LinearDamper {
    fn nominal_command_signal(&self) -> &'static Signal {
        self.command
    }
    #[inline(always)]
    fn passive_force_n(&self, s: Stroke) -> f64 {
        self.coefficients.stiffness_n_m * s.x_m + self.coefficients.damping_ns_m * s.v_m_s
    }
    fn passive_coefficients(&self) -> LinearCoefficients {
        self.coefficients
    }
}

/// A damper with nothing to command (a passive one, or a user's own): its force for a stroke and
/// its linear part are all it needs; it is a [`Damper`] whose command range is [0, 0] and whose
/// controllable force is zero, so every controller leaves it as it is.
pub trait PassiveDamper {
    /// The command signal of the damper it stands in for (the seat block names its command input
    /// by it; `field_kv_mm` in the paper's seat).
    fn nominal_command_signal(&self) -> &'static Signal;
    /// The force for the stroke `stroke`, N (positive opposing a positive stroke velocity).
    fn passive_force_n(&self, stroke: Stroke) -> f64;
    /// The passive linear part.
    fn passive_coefficients(&self) -> LinearCoefficients;
}

impl<P: PassiveDamper> Damper for P {
    type State = ();
    fn command_signal(&self) -> &'static Signal {
        self.nominal_command_signal()
    }
    fn command_range(&self) -> (f64, f64) {
        (0.0, 0.0)
    }
    fn initial_state(&self) {}
    #[inline(always)]
    fn force_n(&self, _: &(), s: Stroke) -> f64 {
        self.passive_force_n(s)
    }
    fn controllable_force_n(&self, _: &(), _: Stroke, _: f64) -> f64 {
        0.0
    }
    fn command_for(&self, _: &(), _: Stroke, _: f64) -> f64 {
        0.0
    }
    fn hold(&self, _: &mut (), _: f64) {}
    fn applied_command(&self, _: &()) -> f64 {
        0.0
    }
    fn linear(&self) -> LinearCoefficients {
        self.passive_coefficients()
    }
}

#[cfg(test)]
mod tests {
    use super::opposing;

    #[test]
    fn the_opposing_force_takes_the_velocitys_sign_and_vanishes_at_rest() {
        let bits = |f: f64, v: f64| opposing(f, v).to_bits();
        assert_eq!(bits(3.0, 0.1), 3f64.to_bits());
        assert_eq!(bits(3.0, -0.1), (-3f64).to_bits());
        assert_eq!(bits(-0.0, 1.0), (-0f64).to_bits(), "the force's own sign is kept");
        assert_eq!(bits(-0.0, -1.0), 0f64.to_bits());
        for v in [0.0, -0.0, f64::NAN] {
            assert_eq!(bits(3.0, v), 0f64.to_bits(), "at rest (v = {v}) no force, +0");
        }
        assert!(opposing(f64::NAN, 1.0).is_nan() && opposing(f64::NAN, -1.0).is_nan());
        assert_eq!(bits(f64::NAN, 0.0), 0f64.to_bits());
    }
}
