//! Skyhook, continuous and on–off (Karnopp et al.).

use crate::control::controller::{Controller, Demand, Observation};
use crate::control::kind::ControllerKind;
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

/// Continuous skyhook: u = c_sky·v_sky (the stage clips it to what the damper can do).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    /// c_sky, N·s/m.
    pub c_sky_ns_m: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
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
