//! Groundhook: a damper from the floor to the ground.

use crate::control::controller::{Controller, Demand, Observation};
use crate::control::kind::ControllerKind;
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

/// Groundhook: u = −c_gnd·q̇0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// c_gnd, N·s/m.
    pub c_ground_ns_m: f64,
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
