//! The comparison of a measurement and a prediction (step 3 of [`super`]).

use super::measured::{DrivenFloor, MeasuredTest};
use super::predict::Prediction;
use crate::comfort::{evaluate, Weighting};
use crate::error::{Error, Result};
use crate::scenario::sections::ValidationConfig;
use crate::signal::{highpass, welch_psd, CrossSpectra};
use serde::Serialize;

/// The transmissibility floor → seat, measured and predicted, at the bins up to
/// `validate.max_freq_hz`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransmissibilityComparison {
    /// Bin frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// |H1| measured.
    pub measured: Vec<f64>,
    /// |H1| predicted.
    pub predicted: Vec<f64>,
    /// arg H1 measured, degrees.
    pub measured_phase_deg: Vec<f64>,
    /// arg H1 predicted, degrees.
    pub predicted_phase_deg: Vec<f64>,
    /// The measured coherence γ².
    pub coherence: Vec<f64>,
    /// Whether each bin is scored (γ² ≥ `validate.min_coherence`, above the high-pass corner).
    pub scored: Vec<bool>,
    /// The r.m.s. over the scored bins of |H_pred − H_meas|/|H_meas|.
    pub relative_error_rms: f64,
    /// Welch's segments averaged.
    pub segments: usize,
}

/// A's cushion metrics (Wk, ISO 2631-1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CushionMetrics {
    /// a_w, m/s².
    pub aw_m_s2: f64,
    /// VDV, m/s^1.75.
    pub vdv_m_s175: f64,
    /// The largest |a| (unweighted), m/s².
    pub peak_m_s2: f64,
}

/// A pair of values, measured and predicted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pair<T> {
    /// From the measurement.
    pub measured: T,
    /// From the model.
    pub predicted: T,
}

/// The comparison of a measurement and a prediction (step 3 of the module's doc).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The transmissibility.
    pub transmissibility: TransmissibilityComparison,
    /// SEAT = a_w(cushion)/a_w(floor), Wk.
    pub seat_value: Pair<f64>,
    /// The cushion's metrics.
    pub cushion: Pair<CushionMetrics>,
    /// r.m.s.(predicted − measured)/r.m.s.(measured) of the cushion acceleration, both in the band.
    pub nrmse: f64,
    /// The correlation coefficient of the two.
    pub correlation: f64,
    /// The travel's nrmse, where a travel was measured.
    pub travel_nrmse: Option<f64>,
    /// The cushion PSDs (not serialised: the CSV and the plot take them).
    #[serde(skip)]
    pub psd: Psds,
    /// The samples compared, after `validate.settle_s`.
    pub samples: usize,
    /// The predicted cushion acceleration in the band, every sample, m/s² (not serialised).
    #[serde(skip)]
    pub predicted_band_m_s2: Vec<f64>,
}

/// The cushion PSDs, measured and predicted, (m/s²)²/Hz, up to `validate.max_freq_hz`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Psds {
    /// Bin frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// Measured.
    pub measured: Vec<f64>,
    /// Predicted.
    pub predicted: Vec<f64>,
}

/// The first sample compared and Welch's segment length, checked against the record.
pub(super) fn window(m: &MeasuredTest, cfg: &ValidationConfig) -> Result<(usize, usize)> {
    let start = (cfg.settle_s / m.dt_s).round() as usize;
    let segment = (cfg.segment_s / m.dt_s).round() as usize;
    let left = m.len().saturating_sub(start);
    if segment < 8 || left < 4 * segment {
        return Err(Error::invalid(
            "the measured record",
            format!(
                "at least four segments of validate.segment_s = {} s after validate.settle_s = {} s ({} s in all)",
                cfg.segment_s,
                cfg.settle_s,
                cfg.settle_s + 4.0 * cfg.segment_s
            ),
            format!("{} s", m.len() as f64 * m.dt_s),
        ));
    }
    Ok((start, segment))
}

/// Compares `prediction` with the measurement on `floor` (step 3 of the module's doc).
pub fn compare(
    m: &MeasuredTest,
    floor: &DrivenFloor,
    prediction: &Prediction,
    cfg: &ValidationConfig,
) -> Result<Comparison> {
    let (start, segment) = window(m, cfg)?;
    let fs = m.fs_hz();
    let predicted = highpass(&prediction.cushion_accel_m_s2, fs, cfg.highpass_hz)?;
    let (x, ym, yp) = (&floor.accel_m_s2[start..], &floor.cushion_m_s2[start..], &predicted[start..]);
    let sm = CrossSpectra::estimate(x, ym, fs, segment)?;
    let sp = CrossSpectra::estimate(x, yp, fs, segment)?;
    let shown: Vec<usize> = (1..sm.freq_hz.len()).take_while(|&k| sm.freq_hz[k] <= cfg.max_freq_hz).collect();
    let (hm, hp, gm) = (sm.h1(), sp.h1(), sm.coherence());
    let scored: Vec<bool> =
        shown.iter().map(|&k| gm[k] >= cfg.min_coherence && sm.freq_hz[k] >= cfg.highpass_hz).collect();
    let errors: Vec<f64> = shown
        .iter()
        .zip(&scored)
        .filter(|(_, s)| **s)
        .map(|(&k, _)| ((hp[k] - hm[k]).norm() / hm[k].norm()).powi(2))
        .collect();
    let relative_error_rms =
        if errors.is_empty() { f64::NAN } else { (errors.iter().sum::<f64>() / errors.len() as f64).sqrt() };
    let pick = |v: &dyn Fn(usize) -> f64| shown.iter().map(|&k| v(k)).collect::<Vec<f64>>();
    let transmissibility = TransmissibilityComparison {
        freq_hz: pick(&|k| sm.freq_hz[k]),
        measured: pick(&|k| hm[k].norm()),
        predicted: pick(&|k| hp[k].norm()),
        measured_phase_deg: pick(&|k| hm[k].arg().to_degrees()),
        predicted_phase_deg: pick(&|k| hp[k].arg().to_degrees()),
        coherence: pick(&|k| gm[k]),
        scored,
        relative_error_rms,
        segments: sm.segments,
    };
    let floor_aw = evaluate(x, fs, Weighting::Wk)?.aw_m_s2;
    let metrics = |y: &[f64]| -> Result<CushionMetrics> {
        let c = evaluate(y, fs, Weighting::Wk)?;
        Ok(CushionMetrics {
            aw_m_s2: c.aw_m_s2,
            vdv_m_s175: c.vdv_m_s175,
            peak_m_s2: y.iter().fold(0.0f64, |a, v| a.max(v.abs())),
        })
    };
    let (cm, cp) = (metrics(ym)?, metrics(yp)?);
    let (pm, pp) = (welch_psd(ym, fs, segment)?, welch_psd(yp, fs, segment)?);
    let bins = pm.freq_hz.iter().take_while(|&&f| f <= cfg.max_freq_hz).count();
    let travel_nrmse = match &floor.travel_m {
        Some(t) => {
            let tp = highpass(&prediction.travel_m, fs, cfg.highpass_hz)?;
            Some(nrmse(&tp[start..], &t[start..]))
        }
        None => None,
    };
    Ok(Comparison {
        transmissibility,
        seat_value: Pair { measured: cm.aw_m_s2 / floor_aw, predicted: cp.aw_m_s2 / floor_aw },
        cushion: Pair { measured: cm, predicted: cp },
        nrmse: nrmse(yp, ym),
        correlation: correlation(yp, ym),
        travel_nrmse,
        psd: Psds {
            freq_hz: pm.freq_hz[..bins].to_vec(),
            measured: pm.density[..bins].to_vec(),
            predicted: pp.density[..bins].to_vec(),
        },
        samples: ym.len(),
        predicted_band_m_s2: predicted.clone(),
    })
}

/// r.m.s.(p − m)/r.m.s.(m).
pub fn nrmse(p: &[f64], m: &[f64]) -> f64 {
    let e: f64 = p.iter().zip(m).map(|(a, b)| (a - b).powi(2)).sum();
    let r: f64 = m.iter().map(|b| b * b).sum();
    (e / r).sqrt()
}

/// Pearson's correlation coefficient.
pub fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}
