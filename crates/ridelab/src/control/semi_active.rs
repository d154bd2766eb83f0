//! The semi-active stage shared by every controller and every damper: the demand clipped to what
//! the damper can do at this instant (Eq. 18 for the ER damper: no force that would put energy
//! in), the command that realises it (Eq. 19 for ER), and the command held by the damper.
//!
//! The damper turns the held command into its force at every instant (for ER, F_ER(E)·sgn(q̇1 −
//! q̇0), Eq. 8), so the controllable force always opposes the relative velocity: a semi-active
//! damper never adds energy.

use super::controller::Demand;
use crate::damper::{Damper, Stroke};

/// What the stage did with one demand.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Actuation {
    /// The demand as a controllable force, N (for a command demand, the force of that command).
    pub demand_n: f64,
    /// The command given to the damper (its amplifier or driver), in the damper's unit.
    pub command: f64,
    /// The command in effect over the current step (after the damper's lag), in its unit.
    pub applied: f64,
    /// The controllable force the command stands for at the sample, N: its product with
    /// q̇1 − q̇0 is never negative.
    pub force_n: f64,
    /// The demand needed more than the damper can give.
    pub saturated: bool,
    /// The demand asked for a force the damper cannot give at all in this direction (it would
    /// have put energy in); nothing was applied (Eq. 18).
    pub blocked: bool,
}

/// Turns `demand` into the command the damper holds from now on, given the damper's state and
/// stroke at the sample.
#[inline(always)]
pub fn actuate<D: Damper>(damper: &D, state: &mut D::State, stroke: Stroke, demand: Demand) -> Actuation {
    let (command, demand_n, saturated, blocked) = match demand {
        Demand::Force(u) => {
            let u = if u.is_nan() { 0.0 } else { u };
            let (lo, hi) = damper.controllable_range_n(state, stroke);
            // Eq. 18: a force of the other sign than the damper can give is not applied.
            let blocked = (u > 0.0 && hi <= 0.0 && lo < 0.0) || (u < 0.0 && lo >= 0.0 && hi > 0.0);
            let target = if blocked { 0.0 } else { u.max(lo).min(hi) };
            let saturated = !blocked && (u > hi || u < lo);
            (damper.command_for(state, stroke, target), u, saturated, blocked)
        }
        Demand::Command(c) => {
            let (lo, hi) = damper.command_range();
            let c = if c.is_nan() { lo } else { c };
            let held = c.max(lo).min(hi);
            (held, damper.controllable_force_n(state, stroke, held), held != c, false)
        }
    };
    damper.hold(state, command);
    Actuation {
        demand_n,
        command,
        applied: damper.applied_command(state),
        force_n: damper.controllable_force_n(state, stroke, command),
        saturated,
        blocked,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::{DamperConfig, ErDamper};
    use crate::fluid::BinghamFluid;
    use approx::assert_relative_eq;

    fn damper() -> ErDamper {
        ErDamper::new(&DamperConfig::default(), &BinghamFluid::default())
    }

    #[test]
    fn demand_against_the_motion_is_blocked() {
        let d = damper();
        let mut s = d.initial_state();
        let stroke = Stroke { x_m: 0.0, v_m_s: 0.1 };
        let r = actuate(&d, &mut s, stroke, Demand::Force(-20.0));
        assert!(r.blocked);
        assert_eq!(r.applied, 0.0);
        let r = actuate(&d, &mut s, stroke, Demand::Force(20.0));
        assert!(!r.blocked && r.applied > 0.0);
        assert_relative_eq!(d.controllable_force_magnitude_n(r.applied), 20.0, max_relative = 1e-12);
        assert_relative_eq!(r.force_n, 20.0, max_relative = 1e-12);
    }

    #[test]
    fn a_demand_beyond_the_damper_saturates_at_the_largest_field() {
        let d = damper();
        let mut s = d.initial_state();
        let r = actuate(&d, &mut s, Stroke { x_m: 0.0, v_m_s: -0.3 }, Demand::Force(-1000.0));
        assert!(r.saturated && !r.blocked);
        assert_eq!(r.command, d.field_max_kv_mm);
        let r = actuate(&d, &mut s, Stroke { x_m: 0.0, v_m_s: -0.3 }, Demand::Command(7.0));
        assert!(r.saturated);
        assert_eq!(r.command, d.field_max_kv_mm);
        assert!(r.force_n < 0.0);
    }
}
