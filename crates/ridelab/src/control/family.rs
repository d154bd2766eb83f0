//! The built-in controllers by name: their scenario section and one enum that dispatches to
//! them by `match` (no dynamic dispatch per step), both from the list in `models.rs`. A user's
//! own controller does not need them.

use super::classic::{ConstantConfig, GroundhookConfig, HybridConfig, SkyhookConfig};
use super::controller::{Controller, Demand, Observation};
use super::kind::ControllerKind;
use super::lqr::LqrConfig;
use super::models::ControllerInputs;
use super::smc::SmcConfig;
use crate::error::{require_non_negative, Error, Result};
use crate::signals::{self, Signal};
use serde::{Deserialize, Serialize};

crate::controller_models!(__built!(
    /// Any controller of [`ControllerKind`], dispatched by `match` (no dynamic dispatch per
    /// step); it forwards every method of [`Controller`].
    any AnyController of ControllerKind: Debug, Clone, Copy, PartialEq;
    /// Builds the controller `kind` from its parameters; the sliding-mode controller's model is
    /// the nominal seat (driver mass m20), the actual one is the plant it reports its poles for.
    /// The laws that give a command take it in the unit of the damper's command (the field keys
    /// for kV/mm, the voltage keys for V; zero for a damper with nothing to command).
    build from ControllerInputs<'_>;
));

/// Scenario section `control`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControlConfig {
    /// The controller of a run.
    pub controller: ControllerKind,
    /// Controller sample rate, Hz (zero-order hold between samples).
    pub sample_rate_hz: f64,
    /// Time constant of the field's first-order lag, s (0 = instantaneous, as the paper).
    pub field_lag_s: f64,
    /// The sliding-mode controller (also the designed one's poles, Ā, φ and ψ).
    pub smc: SmcConfig,
    /// Clipped-optimal control.
    pub lqr: LqrConfig,
    /// The constant field.
    pub constant: ConstantConfig,
    /// Skyhook, continuous and on–off.
    pub skyhook: SkyhookConfig,
    /// Groundhook.
    pub groundhook: GroundhookConfig,
    /// Hybrid skyhook–groundhook.
    pub hybrid: HybridConfig,
}

impl Default for ControlConfig {
    fn default() -> Self {
        Self {
            controller: ControllerKind::Smc,
            sample_rate_hz: 1000.0,
            field_lag_s: 0.0,
            smc: SmcConfig::default(),
            lqr: LqrConfig::default(),
            constant: ConstantConfig::default(),
            skyhook: SkyhookConfig::default(),
            groundhook: GroundhookConfig::default(),
            hybrid: HybridConfig::default(),
        }
    }
}

impl ControlConfig {
    /// Checks the section; `field_max` is the ER damper's maximum field, `command` and
    /// `command_range` the seat's damper's command and its range (the voltage keys are checked
    /// against an MR damper's range).
    pub fn validate(&self, field_max_kv_mm: f64, command: &Signal, command_range: (f64, f64)) -> Result<()> {
        crate::error::require_positive("control.sample_rate_hz", self.sample_rate_hz)?;
        require_non_negative("control.field_lag_s", self.field_lag_s)?;
        self.smc.validate("control.smc")?;
        self.lqr.validate("control.lqr")?;
        let in_range = |key: &str, e: f64| {
            if e.is_finite() && (0.0..=field_max_kv_mm).contains(&e) {
                Ok(())
            } else {
                Err(Error::invalid(key, format!("in [0, damper.field_max_kv_mm = {field_max_kv_mm}]"), e))
            }
        };
        in_range("control.constant.field_kv_mm", self.constant.field_kv_mm)?;
        in_range("control.skyhook.field_on_kv_mm", self.skyhook.field_on_kv_mm)?;
        if command.unit == signals::COIL_VOLTAGE_V.unit {
            let (lo, hi) = command_range;
            for (key, v) in [
                ("control.constant.voltage_v", self.constant.voltage_v),
                ("control.skyhook.voltage_on_v", self.skyhook.voltage_on_v),
            ] {
                if !(v.is_finite() && (lo..=hi).contains(&v)) {
                    return Err(Error::invalid(key, format!("in the MR damper's range [{lo}, {hi}] V"), v));
                }
            }
        }
        require_non_negative("control.skyhook.c_sky_ns_m", self.skyhook.c_sky_ns_m)?;
        require_non_negative("control.groundhook.c_ground_ns_m", self.groundhook.c_ground_ns_m)?;
        require_non_negative("control.hybrid.gain_ns_m", self.hybrid.gain_ns_m)?;
        if !(0.0..=1.0).contains(&self.hybrid.alpha) {
            return Err(Error::invalid("control.hybrid.alpha", "in [0, 1]", self.hybrid.alpha));
        }
        Ok(())
    }
}

impl Controller for AnyController {
    fn name(&self) -> &str {
        self.kind().name()
    }

    /// Written out rather than through `with_controller!`: the two sliding-mode controllers share
    /// one arm, which the ride's step needs (one arm per name costs 1.2 % more instructions a
    /// coupled step, 1393 against 1377 under callgrind, and measured 1.06x the time). A new
    /// built-in controller's line in `models.rs` makes this match non-exhaustive until it has
    /// its arm.
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        match self {
            AnyController::Passive(c) => c.demand(obs),
            AnyController::Constant(c) => c.demand(obs),
            AnyController::Skyhook(c) => c.demand(obs),
            AnyController::SkyhookOnOff(c) => c.demand(obs),
            AnyController::Groundhook(c) => c.demand(obs),
            AnyController::Hybrid(c) => c.demand(obs),
            AnyController::Smc(c) | AnyController::SmcDesigned(c) => c.demand(obs),
            AnyController::Lqr(c) => c.demand(obs),
        }
    }

    fn reset(&mut self) {
        crate::with_controller!(self, |c| c.reset())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_family_forwards_every_method_and_parses_every_name() {
        for kind in ControllerKind::ALL {
            assert_eq!(kind.name().parse::<ControllerKind>().unwrap(), kind);
            assert_eq!(kind.to_string(), kind.name());
        }
        assert_eq!(ControllerKind::NAMES.len(), ControllerKind::COUNT);
        let e = "fuzzy".parse::<ControllerKind>().unwrap_err().to_string();
        assert!(e.starts_with("controller must be one of passive, constant, skyhook"), "{e}");
        let system = crate::System::default();
        for kind in ControllerKind::ALL {
            let mut c = system.controller(kind).unwrap();
            assert_eq!((c.kind(), c.name()), (kind, kind.name()));
            c.reset();
        }
    }
}
