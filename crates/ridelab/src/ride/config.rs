//! The scenario section `ride`: the road, the speed, the ride's length and what is measured.

use crate::comfort::fdp::{Boundary, FdpLimit, PsdConversion};
use crate::comfort::WeightingMethod;
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::road::{RoadConfig, RoadSpec};
use serde::{Deserialize, Serialize};

/// Scenario section `ride`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RideConfig {
    /// The road: asphalt, paved, iso8608:A..H, sine:A:λ, step:H, bump:H:L, haversine:H:L,
    /// pothole:D:L or file:PATH.
    pub road: String,
    /// Vehicle speed, m/s; 0 = the preset's speed (asphalt 20, paved 7), required for others.
    pub speed_m_s: f64,
    /// Evaluated ride time, s.
    pub duration_s: f64,
    /// Run-in before the evaluated time (the truck starts at rest), s.
    pub warmup_s: f64,
    /// Seed of random roads.
    pub seed: u64,
    /// Suspension travel |q1 − q0| at which the seat hits its end stops, m.
    pub travel_limit_m: f64,
    /// Keep every N-th step in the time histories (0 = no histories).
    pub history_decimation: usize,
    /// Welch segment of the cushion PSD, samples (power of two).
    pub psd_segment: usize,
    /// Exposure time of the withdrawn ISO 2631 FDP boundary drawn over the PSD, h.
    pub fdp_exposure_h: f64,
    /// `third-octave` (G = a²/(0.2316 f), default) or `plain` (G = a²).
    pub fdp_psd_conversion: PsdConversion,
    /// How a_w, MTVV and VDV weight the cushion and floor: `time-domain` (the Wk filter as the
    /// ride runs, within 0.5 % of |Wk| up to 80 Hz at 1 kHz; default) or `frequency-domain`
    /// (exact magnitude and phase from the whole record, which is then kept).
    pub weighting_method: WeightingMethod,
}

impl Default for RideConfig {
    fn default() -> Self {
        Self {
            road: "asphalt".into(),
            speed_m_s: 0.0,
            duration_s: 60.0,
            warmup_s: 5.0,
            seed: 1,
            travel_limit_m: 0.05,
            history_decimation: 0,
            psd_segment: 8192,
            fdp_exposure_h: 1.0,
            fdp_psd_conversion: PsdConversion::ThirdOctave,
            weighting_method: WeightingMethod::TimeDomain,
        }
    }
}

impl RideConfig {
    /// Checks the section; `p` is its scenario name (`ride`), `road` the road presets.
    pub fn validate(&self, p: &str, road: &RoadConfig) -> Result<()> {
        let spec: RoadSpec = self.road.parse().map_err(|e| Error::Parse(format!("{p}.road: {e}")))?;
        require_non_negative(&format!("{p}.speed_m_s"), self.speed_m_s)?;
        if self.speed_m_s == 0.0 && spec.preset_speed(road).is_none() {
            return Err(Error::invalid(
                format!("{p}.speed_m_s"),
                format!("> 0 for the road \"{}\" (only presets have a speed)", self.road),
                0,
            ));
        }
        require_positive(&format!("{p}.duration_s"), self.duration_s)?;
        require_non_negative(&format!("{p}.warmup_s"), self.warmup_s)?;
        require_positive(&format!("{p}.travel_limit_m"), self.travel_limit_m)?;
        if !self.psd_segment.is_power_of_two() || self.psd_segment < 64 {
            return Err(Error::invalid(format!("{p}.psd_segment"), "a power of two >= 64", self.psd_segment));
        }
        crate::budget::count(
            &format!("{p}.psd_segment"),
            self.psd_segment as u64,
            crate::budget::MAX_SAMPLES,
        )?;
        FdpLimit::new(self.fdp_exposure_h, Boundary::Fdp)
            .map(|_| ())
            .map_err(|e| Error::Parse(format!("{p}.fdp_exposure_h: {e}")))
    }

    /// The run-in's and the evaluated time's numbers of steps at `dt_s`.
    pub fn steps(&self, dt_s: f64) -> (usize, usize) {
        ((self.warmup_s / dt_s).round() as usize, (self.duration_s / dt_s).round() as usize)
    }

    /// The road and the speed to drive it at.
    pub fn road_and_speed(&self, road: &RoadConfig) -> Result<(RoadSpec, f64)> {
        let spec: RoadSpec = self.road.parse()?;
        let v = if self.speed_m_s > 0.0 { self.speed_m_s } else { spec.preset_speed(road).unwrap_or(0.0) };
        Ok((spec, v))
    }
}
