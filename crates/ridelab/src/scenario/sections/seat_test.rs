//! Scenario section `seat_test`: the seat-test standards' SEAT and damping test ([`crate::experiments::seat_test`]).

use super::transmissibility::TransmissibilityConfig;
use crate::error::{require_positive, Error, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `seat_test`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SeatTestConfig {
    /// The light test person, kg (ISO 7096 / ISO 10326-1: 52–55 kg).
    pub light_mass_kg: f64,
    /// The heavy test person, kg (98–103 kg).
    pub heavy_mass_kg: f64,
    /// Runs per test person, each with its own seed.
    pub runs: usize,
    /// Length of each run's test input, s.
    pub duration_s: f64,
    /// Largest deviation of a run's SEAT from the mean of the runs (ISO 10326-1: ±5 %).
    pub run_tolerance: f64,
    /// The inert mass of the damping test, kg (ISO 10326-1: 75 kg).
    pub damping_mass_kg: f64,
    /// The damping test's platform peak-to-peak displacement as a fraction of the seat's total
    /// stroke 2·`ride.travel_limit_m` (ISO 7096 5.5.2: 40 %).
    pub damping_stroke_fraction: f64,
    /// Frequencies of the damping test's stepped sine, log-spaced over 0.5–2 × the linear seat's
    /// resonance.
    pub damping_points: usize,
    /// Run-in before each fit of the damping test, s.
    pub damping_settle_s: f64,
    /// Periods fitted at each frequency of the damping test.
    pub damping_measure_periods: usize,
}

impl Default for SeatTestConfig {
    fn default() -> Self {
        Self {
            light_mass_kg: 55.0,
            heavy_mass_kg: 98.0,
            runs: 3,
            duration_s: 120.0,
            run_tolerance: 0.05,
            damping_mass_kg: 75.0,
            damping_stroke_fraction: 0.4,
            damping_points: 25,
            damping_settle_s: 6.0,
            damping_measure_periods: 8,
        }
    }
}

impl SeatTestConfig {
    /// Checks the section; `p` is its scenario name.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.light_mass_kg"), self.light_mass_kg)?;
        require_positive(&format!("{p}.heavy_mass_kg"), self.heavy_mass_kg)?;
        if !(1..=100).contains(&self.runs) {
            return Err(Error::invalid(format!("{p}.runs"), "1 to 100", self.runs));
        }
        require_positive(&format!("{p}.duration_s"), self.duration_s)?;
        require_positive(&format!("{p}.run_tolerance"), self.run_tolerance)?;
        require_positive(&format!("{p}.damping_mass_kg"), self.damping_mass_kg)?;
        require_positive(&format!("{p}.damping_stroke_fraction"), self.damping_stroke_fraction)?;
        if self.damping_stroke_fraction > 1.0 {
            return Err(Error::invalid(
                format!("{p}.damping_stroke_fraction"),
                "<= 1",
                self.damping_stroke_fraction,
            ));
        }
        if self.damping_points < 2 {
            return Err(Error::invalid(format!("{p}.damping_points"), ">= 2", self.damping_points));
        }
        crate::budget::count(
            &format!("{p}.damping_points"),
            self.damping_points as u64,
            crate::budget::MAX_POINTS,
        )?;
        crate::error::require_non_negative(&format!("{p}.damping_settle_s"), self.damping_settle_s)?;
        if self.damping_measure_periods < 2 {
            return Err(Error::invalid(
                format!("{p}.damping_measure_periods"),
                ">= 2",
                self.damping_measure_periods,
            ));
        }
        Ok(())
    }

    /// The stepped sine of the damping test around `resonance_hz` with amplitude `amplitude_m`.
    pub(crate) fn damping_sweep(&self, resonance_hz: f64, amplitude_m: f64) -> TransmissibilityConfig {
        TransmissibilityConfig {
            f_min_hz: 0.5 * resonance_hz,
            f_max_hz: 2.0 * resonance_hz,
            points: self.damping_points,
            amplitude_m,
            settle_s: self.damping_settle_s,
            measure_periods: self.damping_measure_periods,
        }
    }
}
