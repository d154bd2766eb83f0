//! Scenario section `transmissibility`: the stepped-sine transmissibility of Fig. 6 ([`crate::experiments::transmissibility`]).

use crate::error::{require_positive, Error, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `transmissibility`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TransmissibilityConfig {
    /// Lowest frequency, Hz.
    pub f_min_hz: f64,
    /// Highest frequency, Hz.
    pub f_max_hz: f64,
    /// Number of log-spaced frequencies.
    pub points: usize,
    /// Platform displacement amplitude, m (the paper does not give it).
    pub amplitude_m: f64,
    /// Time to reach steady state before fitting, s (rounded up to whole periods).
    pub settle_s: f64,
    /// Whole periods fitted.
    pub measure_periods: usize,
}

impl Default for TransmissibilityConfig {
    fn default() -> Self {
        Self {
            f_min_hz: 0.5,
            f_max_hz: 10.0,
            points: 36,
            amplitude_m: 0.005,
            settle_s: 4.0,
            measure_periods: 8,
        }
    }
}

impl TransmissibilityConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.f_min_hz"), self.f_min_hz)?;
        require_positive(&format!("{p}.f_max_hz"), self.f_max_hz)?;
        if self.f_max_hz <= self.f_min_hz {
            return Err(Error::invalid(
                format!("{p}.f_max_hz"),
                format!("> {p}.f_min_hz ({})", self.f_min_hz),
                self.f_max_hz,
            ));
        }
        if self.points < 2 {
            return Err(Error::invalid(format!("{p}.points"), ">= 2", self.points));
        }
        crate::budget::count(&format!("{p}.points"), self.points as u64, crate::budget::MAX_POINTS)?;
        require_positive(&format!("{p}.amplitude_m"), self.amplitude_m)?;
        crate::error::require_non_negative(&format!("{p}.settle_s"), self.settle_s)?;
        if self.measure_periods < 2 {
            return Err(Error::invalid(format!("{p}.measure_periods"), ">= 2", self.measure_periods));
        }
        Ok(())
    }

    /// The log-spaced frequency grid, Hz.
    pub fn grid(&self) -> Vec<f64> {
        let n = self.points - 1;
        (0..=n).map(|i| self.f_min_hz * (self.f_max_hz / self.f_min_hz).powf(i as f64 / n as f64)).collect()
    }
}
