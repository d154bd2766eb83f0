//! Scenario section `validate`: how a measured seat test is compared with the model
//! ([`crate::experiments::validation`]; `ridelab validate` and `ridelab fit`).

use crate::error::{require_positive, Error, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `validate`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ValidationConfig {
    /// The corner of the zero-phase high-pass applied to every signal compared (and through
    /// which the floor acceleration is integrated), Hz.
    pub highpass_hz: f64,
    /// The length of Welch's segments for the transmissibility, the coherence and the PSDs, s.
    pub segment_s: f64,
    /// Frequencies whose measured coherence is below this are shown, not scored.
    pub min_coherence: f64,
    /// The start of both records left out of every comparison (the model starts at rest), s.
    pub settle_s: f64,
    /// The highest frequency shown and scored, Hz.
    pub max_freq_hz: f64,
}

impl Default for ValidationConfig {
    fn default() -> Self {
        Self { highpass_hz: 0.3, segment_s: 8.0, min_coherence: 0.8, settle_s: 2.0, max_freq_hz: 20.0 }
    }
}

impl ValidationConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.highpass_hz"), self.highpass_hz)?;
        require_positive(&format!("{p}.segment_s"), self.segment_s)?;
        require_positive(&format!("{p}.max_freq_hz"), self.max_freq_hz)?;
        if !(self.min_coherence.is_finite() && (0.0..1.0).contains(&self.min_coherence)) {
            return Err(Error::invalid(format!("{p}.min_coherence"), "in [0, 1)", self.min_coherence));
        }
        if !(self.settle_s.is_finite() && self.settle_s >= 0.0) {
            return Err(Error::invalid(format!("{p}.settle_s"), ">= 0", self.settle_s));
        }
        if self.highpass_hz >= self.max_freq_hz {
            return Err(Error::invalid(
                format!("{p}.highpass_hz"),
                format!("below {p}.max_freq_hz = {}", self.max_freq_hz),
                self.highpass_hz,
            ));
        }
        Ok(())
    }
}
