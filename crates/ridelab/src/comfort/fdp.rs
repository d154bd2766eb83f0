//! The fatigue-decreased proficiency (FDP) boundary for vertical (z) vibration of the withdrawn
//! ISO 2631 (1974, amended 1985), which the paper's Fig. 11 uses ("ISO 2631 FDP-1 hr limit").
//!
//! **Source.** No public copy of the withdrawn table was found. The values here are the shape and
//! plateaus commonly quoted from it (`../shared/paper/NOTES.md`): r.m.s. acceleration limits per
//! one-third-octave band, falling as f^−½ from 1 to 4 Hz, flat from 4 to 8 Hz, rising as f from
//! 8 to 80 Hz; plateau 0.315 m/s² for 8 h, 0.53 for 4 h, 0.71 for 2.5 h, 1.18 for 1 h, 1.80 for
//! 25 min, 2.12 for 16 min, 2.80 for 1 min. Exposure limit = 2 × FDP; reduced comfort = FDP/3.15.
//!
//! How the paper drew an r.m.s. limit over an acceleration PSD is not stated. Two conversions are
//! offered: [`PsdConversion::ThirdOctave`], G(f) = a(f)²/(0.2316·f), spreading the band mean
//! square over the band's width (0.2316·f = (2^⅙ − 2^−⅙)·f for one-third octaves), and
//! [`PsdConversion::Plain`], G(f) = a(f)².

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Marker for outputs: where the FDP numbers come from.
pub const FDP_SOURCE: &str = "withdrawn ISO 2631 (1974/1985) FDP boundary, vertical; commonly quoted values, no public copy of the table was found";

/// Standard exposure times and their 4–8 Hz plateau, (hours, m/s² r.m.s.).
pub const FDP_PLATEAUS: [(f64, f64); 7] = [
    (8.0, 0.315),
    (4.0, 0.53),
    (2.5, 0.71),
    (1.0, 1.18),
    (25.0 / 60.0, 1.80),
    (16.0 / 60.0, 2.12),
    (1.0 / 60.0, 2.80),
];

/// Which boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Boundary {
    /// Fatigue-decreased proficiency.
    #[default]
    Fdp,
    /// Exposure limit = 2 × FDP.
    ExposureLimit,
    /// Reduced comfort = FDP / 3.15.
    ReducedComfort,
}

impl Boundary {
    fn factor(self) -> f64 {
        match self {
            Boundary::Fdp => 1.0,
            Boundary::ExposureLimit => 2.0,
            Boundary::ReducedComfort => 1.0 / 3.15,
        }
    }
}

/// How an r.m.s. band limit is drawn over a PSD.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum PsdConversion {
    /// G(f) = a(f)²/(0.2316·f): the band mean square over the one-third-octave width.
    #[default]
    ThirdOctave,
    /// G(f) = a(f)².
    Plain,
}

/// The boundary for a standard exposure time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FdpLimit {
    /// Exposure time, h.
    pub exposure_h: f64,
    /// Which boundary.
    pub boundary: Boundary,
    /// The 4–8 Hz plateau, m/s² r.m.s.
    pub plateau_m_s2: f64,
}

impl FdpLimit {
    /// The boundary at one of the standard exposure times of [`FDP_PLATEAUS`] (within 1 %).
    pub fn new(exposure_h: f64, boundary: Boundary) -> Result<Self> {
        let p = FDP_PLATEAUS.iter().find(|(h, _)| (exposure_h / h - 1.0).abs() < 0.01).ok_or_else(|| {
            Error::invalid(
                "FDP exposure time (h)",
                "one of the standard times 8, 4, 2.5, 1, 0.4167 (25 min), 0.2667 (16 min), 0.01667 (1 min)",
                exposure_h,
            )
        })?;
        Ok(Self { exposure_h, boundary, plateau_m_s2: p.1 * boundary.factor() })
    }

    /// The band's r.m.s. limit at `freq_hz` (1–80 Hz; `None` outside), m/s².
    pub fn rms_limit(&self, freq_hz: f64) -> Option<f64> {
        if !(1.0..=80.0).contains(&freq_hz) {
            return None;
        }
        Some(
            self.plateau_m_s2
                * if freq_hz < 4.0 {
                    (4.0 / freq_hz).sqrt()
                } else if freq_hz <= 8.0 {
                    1.0
                } else {
                    freq_hz / 8.0
                },
        )
    }

    /// The limit as a PSD level at `freq_hz`, (m/s²)²/Hz.
    pub fn psd_limit(&self, freq_hz: f64, conversion: PsdConversion) -> Option<f64> {
        let a = self.rms_limit(freq_hz)?;
        Some(match conversion {
            PsdConversion::ThirdOctave => a * a / (0.2316 * freq_hz),
            PsdConversion::Plain => a * a,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_hour_shape() {
        let l = FdpLimit::new(1.0, Boundary::Fdp).unwrap();
        assert_eq!(l.rms_limit(6.0), Some(1.18));
        assert!((l.rms_limit(1.0).unwrap() - 2.36).abs() < 1e-12);
        assert!((l.rms_limit(16.0).unwrap() - 2.36).abs() < 1e-12);
        assert_eq!(l.rms_limit(0.5), None);
        let el = FdpLimit::new(1.0, Boundary::ExposureLimit).unwrap();
        assert!((el.plateau_m_s2 - 2.36).abs() < 1e-12);
        // The one-third-octave width of the band at f is (2^(1/6) − 2^(−1/6))·f = 0.2316·f.
        let w: f64 = 2f64.powf(1.0 / 6.0) - 2f64.powf(-1.0 / 6.0);
        assert!((w - 0.2316).abs() < 1e-4);
        assert!(
            (l.psd_limit(6.0, PsdConversion::ThirdOctave).unwrap() - 1.18f64.powi(2) / (0.2316 * 6.0)).abs()
                < 1e-12
        );
    }

    #[test]
    fn non_standard_exposure_is_an_error() {
        assert!(FdpLimit::new(3.0, Boundary::Fdp).is_err());
    }
}
