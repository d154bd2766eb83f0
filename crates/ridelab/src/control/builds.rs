//! The built-in controllers' builds from the scenario's section: kept apart from the
//! controllers' own files, so that a controller (and its section) imports nothing of the family
//! that builds it.

use super::classic::{ConstantField, Groundhook, Hybrid, Passive, Skyhook, SkyhookOnOff};
use super::config::ControlConfig;
use super::lqr::ClippedLqr;
use super::smc::SlidingModeController;
use crate::error::Result;
use crate::seat::LinearSeat;
use crate::signals::{self, Signal};

/// What a built-in controller is built from: the controllers' section, the seat's damper's
/// command, the controller's model (the nominal linear seat, driver mass m20) and the plant it
/// reports its poles for (the actual linear seat).
#[derive(Debug, Clone, Copy)]
pub struct ControllerInputs<'a> {
    /// The controllers' section.
    pub config: &'a ControlConfig,
    /// The seat's damper's command signal.
    pub command: &'a Signal,
    /// The controller's model.
    pub nominal: &'a LinearSeat,
    /// The plant.
    pub actual: &'a LinearSeat,
}

impl ControllerInputs<'_> {
    /// Of a law's two keys for a command, the one in the damper's unit: `field_kv_mm` for an ER
    /// damper, `voltage_v` for an MR damper, zero for a damper with nothing to command.
    pub fn in_command_unit(&self, field_kv_mm: f64, voltage_v: f64) -> f64 {
        match self.command.unit {
            u if u == signals::FIELD_KV_MM.unit => field_kv_mm,
            u if u == signals::COIL_VOLTAGE_V.unit => voltage_v,
            _ => 0.0,
        }
    }
}

/// The built-in `passive`.
pub fn passive(_: &ControllerInputs) -> Result<Passive> {
    Ok(Passive)
}

/// The built-in `constant`: `control.constant`'s key in the damper's unit.
pub fn constant(inputs: &ControllerInputs) -> Result<ConstantField> {
    let c = &inputs.config.constant;
    Ok(ConstantField { command: inputs.in_command_unit(c.field_kv_mm, c.voltage_v) })
}

/// The built-in `skyhook` of `control.skyhook`.
pub fn skyhook(inputs: &ControllerInputs) -> Result<Skyhook> {
    let c = &inputs.config.skyhook;
    Ok(Skyhook { c_sky_ns_m: c.c_sky_ns_m, reference: c.reference })
}

/// The built-in `skyhook-onoff` of `control.skyhook`: its "on" key in the damper's unit.
pub fn skyhook_onoff(inputs: &ControllerInputs) -> Result<SkyhookOnOff> {
    let c = &inputs.config.skyhook;
    Ok(SkyhookOnOff {
        command_on: inputs.in_command_unit(c.field_on_kv_mm, c.voltage_on_v),
        reference: c.reference,
    })
}

/// The built-in `groundhook` of `control.groundhook`.
pub fn groundhook(inputs: &ControllerInputs) -> Result<Groundhook> {
    Ok(Groundhook { c_ground_ns_m: inputs.config.groundhook.c_ground_ns_m })
}

/// The built-in `hybrid` of `control.hybrid`, its sky velocity `control.skyhook.reference`.
pub fn hybrid(inputs: &ControllerInputs) -> Result<Hybrid> {
    let c = &inputs.config;
    Ok(Hybrid { gain_ns_m: c.hybrid.gain_ns_m, alpha: c.hybrid.alpha, reference: c.skyhook.reference })
}

/// The built-in `smc`: the printed design of `control.smc` (or the designed surface when
/// `control.smc.surface = "designed"`).
pub fn smc(inputs: &ControllerInputs) -> Result<SlidingModeController> {
    let cfg = &inputs.config.smc;
    let design = cfg.design(inputs.nominal, inputs.actual, None)?;
    Ok(SlidingModeController::new(&design, inputs.nominal, cfg.epsilon))
}

/// The built-in `smc-designed`: the surface from the poles, K at the Eq. 16 bound, the boundary
/// layer from the loop's delay (the field lag and the sample rate).
pub fn smc_designed(inputs: &ControllerInputs) -> Result<SlidingModeController> {
    let c = inputs.config;
    let (design, epsilon) = c.smc.designed(inputs.nominal, inputs.actual, c.field_lag_s, c.sample_rate_hz)?;
    Ok(SlidingModeController::new(&design, inputs.nominal, epsilon))
}

/// The built-in `lqr` of `control.lqr` on the nominal linear seat.
pub fn lqr(inputs: &ControllerInputs) -> Result<ClippedLqr> {
    Ok(ClippedLqr { gain: inputs.config.lqr.gain(inputs.nominal)? })
}
