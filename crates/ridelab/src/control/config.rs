//! Scenario section `control`: the controller of a run, its sample rate, the field's lag and
//! each built-in controller's own section.

use super::classic::{ConstantConfig, GroundhookConfig, HybridConfig, SkyhookConfig};
use super::kind::ControllerKind;
use super::lqr::LqrConfig;
use super::smc::SmcConfig;
use crate::error::{require_non_negative, Error, Result};
use crate::signals::{self, Signal};
use serde::{Deserialize, Serialize};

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
