//! Groundhook: a damper from the floor to the ground.

use crate::control::controller::{Controller, Demand, Observation};
use crate::control::inputs::{CommandLimits, ControllerInputs};
use crate::control::kind::ControllerKind;
use crate::error::{require_non_negative, Result};
use crate::registry::{HasSection, ModelSection};
use serde::{Deserialize, Serialize};

/// `control.groundhook`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GroundhookConfig {
    /// c_gnd, N·s/m.
    pub c_ground_ns_m: f64,
}

impl Default for GroundhookConfig {
    fn default() -> Self {
        Self { c_ground_ns_m: 1000.0 }
    }
}

impl ModelSection for GroundhookConfig {
    type Context = CommandLimits;
    const DOC: &'static str = "groundhook";
    const KEYS: &'static [(&'static str, &'static str)] =
        &[("c_ground_ns_m", "N·s/m; c_gnd of groundhook, u = -c_gnd·q̇0")];
    fn validate(&self, p: &str, _: &CommandLimits) -> Result<()> {
        require_non_negative(&format!("{p}.c_ground_ns_m"), self.c_ground_ns_m)
    }
}

/// Groundhook: u = −c_gnd·q̇0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// c_gnd, N·s/m.
    pub c_ground_ns_m: f64,
}

impl Groundhook {
    /// The built-in `groundhook` of `control.groundhook`.
    pub fn build(inputs: &ControllerInputs<impl HasSection<GroundhookConfig>>) -> Result<Self> {
        Ok(Self { c_ground_ns_m: inputs.section().c_ground_ns_m })
    }
}

impl Controller for Groundhook {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        Demand::Force(-self.c_ground_ns_m * obs.v0)
    }
    fn name(&self) -> &str {
        ControllerKind::Groundhook.name()
    }
}
