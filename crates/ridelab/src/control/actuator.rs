//! The semi-active actuator stage shared by every controller: the semi-active condition
//! (Eq. 18), the field from the force (Eq. 19) within the amplifier's range, and an optional
//! first-order lag of the field (the ER fluid's response time).
//!
//! The stage outputs a *field*, which is what the hardware holds between samples. The damper
//! turns it into the controllable force F_ER(E)·sgn(q̇1 − q̇0) (Eq. 8) at every instant, so the
//! controllable force always opposes the relative velocity: the damper never puts energy in.

use crate::damper::ErDamper;

/// What the actuator did with one demand.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Actuation {
    /// The field commanded to the amplifier after Eqs. 18–19, kV/mm.
    pub field_command_kv_mm: f64,
    /// The field in the fluid after the lag, kV/mm (equal to the command with no lag).
    pub field_kv_mm: f64,
    /// The controllable force the command stands for, F_ER(command)·sgn(demand), N (0 when
    /// blocked): by Eq. 18 its product with q̇1 − q̇0 is never negative.
    pub force_n: f64,
    /// The demand needed more than the amplifier's maximum field.
    pub saturated: bool,
    /// Eq. 18 set the demand to zero (it would have put energy in).
    pub blocked: bool,
}

/// The semi-active actuator: Eq. 18, Eq. 19, field limit and lag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SemiActiveActuator {
    damper: ErDamper,
    /// Time constant of the field's first-order lag, s (0 = none, as the paper).
    lag_s: f64,
    field_kv_mm: f64,
}

impl SemiActiveActuator {
    /// An actuator for `damper` with a field lag of `lag_s` seconds (≥ 0), starting at 0 kV/mm.
    pub fn new(damper: ErDamper, lag_s: f64) -> Self {
        Self { damper, lag_s, field_kv_mm: 0.0 }
    }

    /// The damper this stage drives.
    pub fn damper(&self) -> &ErDamper {
        &self.damper
    }

    /// Turns a demanded controllable force `demand_n` (N, positive opposing a positive relative
    /// velocity, as u in Eq. 9) into the field to hold for the next `dt_s` seconds, given the
    /// relative velocity `v_rel_m_s` = q̇1 − q̇0.
    #[inline]
    pub fn actuate(&mut self, demand_n: f64, v_rel_m_s: f64, dt_s: f64) -> Actuation {
        // Eq. 18: apply u only when u·sgn(q̇1 − q̇0) > 0.
        let allowed = demand_n * v_rel_m_s.signum() > 0.0;
        let cmd = if allowed {
            self.damper.field_for_force(demand_n.abs())
        } else {
            crate::damper::FieldCommand { field_kv_mm: 0.0, saturated: false }
        };
        self.field_kv_mm = if self.lag_s > 0.0 {
            let k = 1.0 - (-dt_s / self.lag_s).exp();
            self.field_kv_mm + (cmd.field_kv_mm - self.field_kv_mm) * k
        } else {
            cmd.field_kv_mm
        };
        Actuation {
            field_command_kv_mm: cmd.field_kv_mm,
            field_kv_mm: self.field_kv_mm,
            force_n: self.damper.controllable_force_n(cmd.field_kv_mm) * demand_n.signum(),
            saturated: cmd.saturated,
            blocked: !allowed && demand_n != 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::DamperConfig;
    use crate::fluid::BinghamFluid;
    use approx::assert_relative_eq;

    fn damper() -> ErDamper {
        ErDamper::new(&DamperConfig::default(), &BinghamFluid::default())
    }

    #[test]
    fn demand_against_the_motion_is_blocked() {
        let mut a = SemiActiveActuator::new(damper(), 0.0);
        let r = a.actuate(-20.0, 0.1, 1e-3);
        assert!(r.blocked);
        assert_eq!(r.field_kv_mm, 0.0);
        let r = a.actuate(20.0, 0.1, 1e-3);
        assert!(!r.blocked && r.field_kv_mm > 0.0);
        assert_relative_eq!(damper().controllable_force_n(r.field_kv_mm), 20.0, max_relative = 1e-12);
    }

    #[test]
    fn lag_is_first_order() {
        let tau = 0.01;
        let mut a = SemiActiveActuator::new(damper(), tau);
        let big = damper().max_controllable_force_n();
        let mut e = 0.0;
        for _ in 0..10 {
            e = a.actuate(big, 1.0, 1e-3).field_kv_mm;
        }
        // After one time constant the field has covered 1 − e⁻¹ of the step.
        assert_relative_eq!(e, 5.0 * (1.0 - (-1.0f64).exp()), max_relative = 1e-9);
    }
}
