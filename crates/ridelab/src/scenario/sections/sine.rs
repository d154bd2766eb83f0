//! Scenario section `sine`: the platform sine of Fig. 7 ([`crate::experiments::resonance`]).

use crate::error::{require_positive, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `sine`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SineTestConfig {
    /// Platform frequency, Hz (the paper's resonance: 1.6).
    pub freq_hz: f64,
    /// Platform amplitude, m.
    pub amplitude_m: f64,
    /// Simulated time, s; the fundamentals are fitted over the whole periods of the second half.
    pub duration_s: f64,
}

impl Default for SineTestConfig {
    fn default() -> Self {
        Self { freq_hz: 1.6, amplitude_m: 0.02, duration_s: 10.0 }
    }
}

impl SineTestConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.freq_hz"), self.freq_hz)?;
        require_positive(&format!("{p}.amplitude_m"), self.amplitude_m)?;
        require_positive(&format!("{p}.duration_s"), self.duration_s)?;
        let periods = self.duration_s * self.freq_hz;
        if periods < 4.0 {
            return Err(crate::error::Error::invalid(
                format!("{p}.duration_s"),
                format!("at least 4 periods of {p}.freq_hz ({} s)", 4.0 / self.freq_hz),
                self.duration_s,
            ));
        }
        Ok(())
    }
}
