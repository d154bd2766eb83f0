//! Skyhook, continuous and on–off (Karnopp et al.).

use crate::control::controller::{Controller, Demand, Observation};
use crate::control::inputs::{CommandLimits, ControllerInputs};
use crate::control::kind::ControllerKind;
use crate::error::{require_non_negative, Result};
use crate::registry::{HasSection, ModelSection};
use serde::{Deserialize, Serialize};

/// Which absolute velocity the skyhook term uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum SkyReference {
    /// The seat frame m1, the mass the damper acts on (Karnopp's original).
    #[default]
    Frame,
    /// The driver m2.
    Driver,
}

impl SkyReference {
    #[inline(always)]
    pub(super) fn velocity(self, obs: &Observation) -> f64 {
        match self {
            SkyReference::Frame => obs.x[2],
            SkyReference::Driver => obs.x[3],
        }
    }
}

/// `control.skyhook` (continuous and on–off).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SkyhookConfig {
    /// c_sky of the continuous law, N·s/m. Default 1000: about 0.7 of the critical damping
    /// 2·√(k1·(m1 + m2)) of the seat as one mass.
    pub c_sky_ns_m: f64,
    /// Field of the on–off law when on, kV/mm (an ER damper; default: the amplifier's maximum).
    pub field_on_kv_mm: f64,
    /// Coil voltage of the on–off law when on, V (an MR damper; default 2: the default Spencer
    /// set's maximum).
    pub voltage_on_v: f64,
    /// `frame` (q̇1, default) or `driver` (q̇2).
    pub reference: SkyReference,
}

impl Default for SkyhookConfig {
    fn default() -> Self {
        Self { c_sky_ns_m: 1000.0, field_on_kv_mm: 5.0, voltage_on_v: 2.0, reference: SkyReference::Frame }
    }
}

impl ModelSection for SkyhookConfig {
    type Context = CommandLimits;
    const DOC: &'static str = "skyhook, continuous and on-off (Karnopp)";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("c_sky_ns_m", "N·s/m; c_sky of continuous skyhook (≈ 0.7 × critical of the seat)"),
        ("field_on_kv_mm", "kV/mm; field of on-off skyhook when on"),
        ("voltage_on_v", "V; coil voltage of on-off skyhook when on (MR dampers)"),
        ("reference", "\"frame\" (q̇1) or \"driver\" (q̇2): the sky velocity, also for hybrid"),
    ];
    fn validate(&self, p: &str, limits: &CommandLimits) -> Result<()> {
        limits.field(&format!("{p}.field_on_kv_mm"), self.field_on_kv_mm)?;
        limits.voltage(&format!("{p}.voltage_on_v"), self.voltage_on_v)?;
        require_non_negative(&format!("{p}.c_sky_ns_m"), self.c_sky_ns_m)
    }
}

/// Continuous skyhook: u = c_sky·v_sky (the stage clips it to what the damper can do).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    /// c_sky, N·s/m.
    pub c_sky_ns_m: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
}

impl Skyhook {
    /// The built-in `skyhook` of `control.skyhook`.
    pub fn build(inputs: &ControllerInputs<impl HasSection<SkyhookConfig>>) -> Result<Self> {
        let c = inputs.section();
        Ok(Self { c_sky_ns_m: c.c_sky_ns_m, reference: c.reference })
    }
}

impl Controller for Skyhook {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        Demand::Force(self.c_sky_ns_m * self.reference.velocity(obs))
    }
    fn name(&self) -> &str {
        ControllerKind::Skyhook.name()
    }
}

/// On–off skyhook: the "on" command when v_sky·(q̇1 − q̇0) > 0, else the passive one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkyhookOnOff {
    /// The command when on, in the damper's unit (default: the ER amplifier's maximum field).
    pub command_on: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
}

impl SkyhookOnOff {
    /// The built-in `skyhook-onoff` of `control.skyhook`: its "on" key in the damper's unit.
    pub fn build(inputs: &ControllerInputs<impl HasSection<SkyhookConfig>>) -> Result<Self> {
        let c = inputs.section();
        Ok(Self {
            command_on: inputs.in_command_unit(c.field_on_kv_mm, c.voltage_on_v),
            reference: c.reference,
        })
    }
}

impl Controller for SkyhookOnOff {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        let on = self.reference.velocity(obs) * obs.relative_velocity() > 0.0;
        Demand::Command(if on { self.command_on } else { 0.0 })
    }
    fn name(&self) -> &str {
        ControllerKind::SkyhookOnOff.name()
    }
}
