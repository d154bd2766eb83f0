//! Hybrid skyhook–groundhook.

use super::SkyReference;
use crate::control::controller::{Controller, Demand, Observation};
use crate::control::kind::ControllerKind;
use serde::{Deserialize, Serialize};

/// `control.hybrid`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HybridConfig {
    /// G, N·s/m.
    pub gain_ns_m: f64,
    /// α: 1 = pure skyhook, 0 = pure groundhook.
    pub alpha: f64,
}

impl Default for HybridConfig {
    fn default() -> Self {
        Self { gain_ns_m: 1000.0, alpha: 0.5 }
    }
}

/// Hybrid: u = G·(α·σ_sky + (1 − α)·σ_gnd), each term kept only where it is dissipative
/// (σ_sky = v_sky when v_sky·v_rel > 0, σ_gnd = −q̇0 when −q̇0·v_rel > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hybrid {
    /// G, N·s/m.
    pub gain_ns_m: f64,
    /// α: 1 = pure skyhook, 0 = pure groundhook.
    pub alpha: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
}

impl Controller for Hybrid {
    fn name(&self) -> &str {
        ControllerKind::Hybrid.name()
    }
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        let v_rel = obs.relative_velocity();
        let sky = self.reference.velocity(obs);
        let sigma_sky = if sky * v_rel > 0.0 { sky } else { 0.0 };
        let sigma_gnd = if -obs.v0 * v_rel > 0.0 { -obs.v0 } else { 0.0 };
        Demand::Force(self.gain_ns_m * (self.alpha * sigma_sky + (1.0 - self.alpha) * sigma_gnd))
    }
}
