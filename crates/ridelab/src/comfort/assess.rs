//! A whole assessment of one to three axes of acceleration: per-axis ISO 2631-1 quantities, the
//! vibration total value, the comfort reaction, A(8) against EU 2002/44/EC, and the one-third-
//! octave bands of the vertical axis against the withdrawn FDP boundary.

use super::exposure::{EuExposure, PartialExposure};
use super::fdp::{Boundary, FdpLimit, FDP_SOURCE};
use super::metrics::{
    analysis_psd, band_rms, comfort_reaction, evaluate, vibration_total_value, AxisFactors, BandLevel,
};
use super::running::ComfortReport;
use super::weighting::Weighting;
use crate::error::{Error, Result};
use serde::Serialize;

/// A measurement axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// Fore-and-aft.
    X,
    /// Lateral.
    Y,
    /// Vertical.
    Z,
}

impl Axis {
    /// The weighting ISO 2631-1 gives the seat surface: Wd for x and y, Wk for z.
    pub fn default_weighting(self) -> Weighting {
        match self {
            Axis::X | Axis::Y => Weighting::Wd,
            Axis::Z => Weighting::Wk,
        }
    }
}

/// One axis' evaluation.
#[derive(Debug, Clone, Serialize)]
pub struct AxisReport {
    /// The axis.
    pub axis: Axis,
    #[serde(flatten)]
    /// Its evaluation.
    pub report: ComfortReport,
}

/// The FDP boundary check of the vertical axis.
#[derive(Debug, Clone, Serialize)]
pub struct FdpCheck {
    /// Where the boundary's values come from.
    pub source: &'static str,
    /// Exposure of the boundary, h.
    pub exposure_h: f64,
    /// Which boundary.
    pub boundary: Boundary,
    /// The largest band r.m.s. over the band's limit, and the band's nominal frequency (Hz).
    pub max_ratio: f64,
    /// The band of the largest ratio, Hz.
    pub max_ratio_freq_hz: f64,
    /// Bands whose r.m.s. exceeds the limit.
    pub exceeded_bands_hz: Vec<f64>,
    /// Every band against its limit.
    pub bands: Vec<FdpBand>,
}

/// One band against the FDP limit.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FdpBand {
    /// Nominal centre frequency, Hz.
    pub freq_hz: f64,
    /// Band r.m.s., m/s².
    pub rms_m_s2: f64,
    /// The boundary's r.m.s. in the band, m/s².
    pub limit_m_s2: f64,
}

/// The whole assessment.
#[derive(Debug, Clone, Serialize)]
pub struct Assessment {
    /// Per axis.
    pub axes: Vec<AxisReport>,
    /// a_v with the comfort factors (all 1), m/s².
    pub vibration_total_value_comfort_m_s2: f64,
    /// a_v with the health factors (1.4, 1.4, 1), m/s².
    pub vibration_total_value_health_m_s2: f64,
    /// Annex C reactions for the comfort a_v.
    pub comfort: Vec<&'static str>,
    /// This record as a part of a working day: the largest of 1.4·a_wx, 1.4·a_wy, a_wz and of the
    /// VDVs with the same factors (EU 2002/44/EC Annex B), exposed for `exposure_h`.
    pub exposure_part: PartialExposure,
    /// A(8) and the daily VDV of a day of this record alone.
    pub daily_exposure: EuExposure,
    /// One-third-octave band r.m.s. of the vertical axis (unweighted), m/s².
    pub bands: Vec<BandLevel>,
    /// The vertical axis against the FDP boundary (when a z axis is present).
    pub fdp: Option<FdpCheck>,
}

/// Settings of an assessment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AssessOptions {
    /// Daily exposure for A(8), h.
    pub exposure_h: f64,
    /// Exposure time of the FDP boundary, h (a standard time).
    pub fdp_exposure_h: f64,
    /// Which boundary (FDP, exposure limit, reduced comfort).
    pub fdp_boundary: Boundary,
}

impl Default for AssessOptions {
    fn default() -> Self {
        Self { exposure_h: 8.0, fdp_exposure_h: 1.0, fdp_boundary: Boundary::Fdp }
    }
}

/// Assesses the axes given as (axis, samples, weighting), all sampled at `fs_hz`.
pub fn assess(axes: &[(Axis, &[f64], Weighting)], fs_hz: f64, opts: &AssessOptions) -> Result<Assessment> {
    if axes.is_empty() {
        return Err(Error::invalid("axes", "at least one", 0));
    }
    crate::error::require_positive("exposure (h)", opts.exposure_h)?;
    let limit = FdpLimit::new(opts.fdp_exposure_h, opts.fdp_boundary)?;
    let mut reports = Vec::with_capacity(axes.len());
    for &(axis, x, w) in axes {
        reports.push(AxisReport { axis, report: evaluate(x, fs_hz, w)? });
    }
    let of =
        |a: Axis, q: fn(&ComfortReport) -> f64| reports.iter().find(|r| r.axis == a).map(|r| q(&r.report));
    let aw = |a: Axis| of(a, |r| r.aw_m_s2).unwrap_or(0.0);
    let (ax, ay, az) = (aw(Axis::X), aw(Axis::Y), aw(Axis::Z));
    let comfort_av = vibration_total_value(ax, ay, az, AxisFactors::COMFORT);
    let health = AxisFactors::HEALTH;
    let worst = |q: fn(&ComfortReport) -> f64| {
        [(Axis::X, health.kx), (Axis::Y, health.ky), (Axis::Z, health.kz)]
            .iter()
            .map(|&(a, k)| k * of(a, q).unwrap_or(0.0))
            .fold(0.0, f64::max)
    };
    let part = PartialExposure {
        aw_m_s2: worst(|r| r.aw_m_s2),
        vdv_m_s175: worst(|r| r.vdv_m_s175),
        measured_s: reports[0].report.duration_s,
        exposure_h: opts.exposure_h,
    };
    let vertical = axes.iter().find(|a| a.0 == Axis::Z).or(axes.first()).map(|a| a.1).unwrap_or(&[]);
    let bands = band_rms(&analysis_psd(vertical, fs_hz, 1 << 16)?);
    let fdp = axes.iter().any(|a| a.0 == Axis::Z).then(|| fdp_check(&bands, &limit));
    Ok(Assessment {
        axes: reports,
        vibration_total_value_comfort_m_s2: comfort_av,
        vibration_total_value_health_m_s2: vibration_total_value(ax, ay, az, health),
        comfort: comfort_reaction(comfort_av),
        exposure_part: part,
        daily_exposure: EuExposure::of(&[part])?,
        bands,
        fdp,
    })
}

/// Band r.m.s. against the boundary over its 1–80 Hz range.
pub fn fdp_check(bands: &[BandLevel], limit: &FdpLimit) -> FdpCheck {
    let rows: Vec<FdpBand> = bands
        .iter()
        .filter_map(|b| {
            limit.rms_limit(b.freq_hz).map(|l| FdpBand { freq_hz: b.freq_hz, rms_m_s2: b.rms, limit_m_s2: l })
        })
        .collect();
    let worst =
        rows.iter().max_by(|a, b| (a.rms_m_s2 / a.limit_m_s2).total_cmp(&(b.rms_m_s2 / b.limit_m_s2)));
    FdpCheck {
        source: FDP_SOURCE,
        exposure_h: limit.exposure_h,
        boundary: limit.boundary,
        max_ratio: worst.map(|w| w.rms_m_s2 / w.limit_m_s2).unwrap_or(0.0),
        max_ratio_freq_hz: worst.map(|w| w.freq_hz).unwrap_or(0.0),
        exceeded_bands_hz: rows.iter().filter(|r| r.rms_m_s2 > r.limit_m_s2).map(|r| r.freq_hz).collect(),
        bands: rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_strong_tone_exceeds_the_fdp_limit_in_its_band_only() {
        let fs = 1000.0;
        // 2 m/s² r.m.s. at 5 Hz: above the 1 h plateau (1.18) in the 5 Hz band only.
        let z: Vec<f64> =
            (0..300_000).map(|i| 2.0 * 2f64.sqrt() * (2.0 * PI * 5.0 * i as f64 / fs).sin()).collect();
        let a = assess(&[(Axis::Z, &z, Weighting::Wk)], fs, &AssessOptions::default()).unwrap();
        let fdp = a.fdp.unwrap();
        assert_eq!(fdp.exceeded_bands_hz, vec![5.0]);
        assert!((fdp.max_ratio - 2.0 / 1.18).abs() < 0.05, "{}", fdp.max_ratio);
        assert!(a.comfort.contains(&"extremely uncomfortable"));
    }
}
