//! Hybrid skyhook–groundhook.

use super::{SkyReference, SkyhookConfig};
use crate::control::controller::{Controller, Demand, Observation};
use crate::control::inputs::{CommandLimits, ControllerInputs};
use crate::control::kind::ControllerKind;
use crate::error::{require_non_negative, Error, Result};
use crate::registry::{HasSection, ModelSection};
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

impl ModelSection for HybridConfig {
    type Context = CommandLimits;
    const DOC: &'static str = "hybrid skyhook-groundhook";
    const KEYS: &'static [(&'static str, &'static str)] =
        &[("gain_ns_m", "N·s/m; G of the hybrid law"), ("alpha", "1; α: 1 = skyhook, 0 = groundhook")];
    fn validate(&self, p: &str, _: &CommandLimits) -> Result<()> {
        require_non_negative(&format!("{p}.gain_ns_m"), self.gain_ns_m)?;
        if !(0.0..=1.0).contains(&self.alpha) {
            return Err(Error::invalid(format!("{p}.alpha"), "in [0, 1]", self.alpha));
        }
        Ok(())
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

impl Hybrid {
    /// The built-in `hybrid` of `control.hybrid`, its sky velocity `control.skyhook.reference`.
    pub fn build(
        inputs: &ControllerInputs<impl HasSection<HybridConfig> + HasSection<SkyhookConfig>>,
    ) -> Result<Self> {
        let (hybrid, sky): (&HybridConfig, &SkyhookConfig) = (inputs.section(), inputs.section());
        Ok(Self { gain_ns_m: hybrid.gain_ns_m, alpha: hybrid.alpha, reference: sky.reference })
    }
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
