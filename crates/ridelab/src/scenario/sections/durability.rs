//! Scenario section `durability`: the long resonance excitation of Fig. 8 ([`crate::experiments::durability`]).

use crate::damper::thermal::ThermalModel;
use crate::error::{require_positive, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `durability`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DurabilityConfig {
    /// Excitation frequency, Hz (paper: 1.6).
    pub freq_hz: f64,
    /// Excitation amplitude, m (paper: ±20 mm).
    pub amplitude_m: f64,
    /// Simulated time, s (paper: not given; 30 min).
    pub duration_s: f64,
    /// The damper's lumped thermal model.
    pub thermal: ThermalModel,
}

impl Default for DurabilityConfig {
    fn default() -> Self {
        Self { freq_hz: 1.6, amplitude_m: 0.02, duration_s: 1800.0, thermal: ThermalModel::default() }
    }
}

impl DurabilityConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.freq_hz"), self.freq_hz)?;
        require_positive(&format!("{p}.amplitude_m"), self.amplitude_m)?;
        require_positive(&format!("{p}.duration_s"), self.duration_s)?;
        self.thermal.validate(&format!("{p}.thermal"))
    }
}
