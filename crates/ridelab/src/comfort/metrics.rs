//! The evaluation quantities of ISO 2631-1:1997 (clauses 6 and 8, Annexes B and C) and of
//! EU Directive 2002/44/EC.

use super::running::{ComfortReport, RunningComfort};
use super::weighting::{
    nominal_third_octaves, time_domain_filter, weight_in_frequency_domain, Weighting, WeightingFilter,
    WeightingMethod,
};
use crate::error::Result;
use crate::signal::{welch_psd, Psd};
use serde::Serialize;

/// Evaluates a weighted acceleration `accel_m_s2` sampled at `fs_hz` with `weighting`: in the
/// time domain where the filter matches |W(f)| within 0.5 % at this rate, otherwise exactly in
/// the frequency domain. The signal must be at least τ = 1 s long.
pub fn evaluate(accel_m_s2: &[f64], fs_hz: f64, weighting: Weighting) -> Result<ComfortReport> {
    let method = match time_domain_filter(weighting, fs_hz) {
        Some(_) => WeightingMethod::TimeDomain,
        None => WeightingMethod::FrequencyDomain,
    };
    evaluate_by(accel_m_s2, fs_hz, weighting, method)
}

/// [`evaluate`] weighted by `method`; time domain at a rate where the filter misses |W(f)| by
/// more than 0.5 % is an error naming the rate.
pub fn evaluate_by(
    accel_m_s2: &[f64],
    fs_hz: f64,
    weighting: Weighting,
    method: WeightingMethod,
) -> Result<ComfortReport> {
    match method {
        WeightingMethod::TimeDomain => {
            let mut r = RunningComfort::new(weighting, fs_hz, Some(WeightingFilter::new(weighting, fs_hz)?));
            accel_m_s2.iter().for_each(|&v| r.push(v));
            r.finish()
        }
        WeightingMethod::FrequencyDomain => {
            let mut r = RunningComfort::new(weighting, fs_hz, None);
            // The record is checked before it is transformed (a NaN would spread over all of it).
            accel_m_s2.iter().for_each(|&v| r.push_weighted(v, 0.0));
            r.finish()?;
            let mut r = RunningComfort::new(weighting, fs_hz, None);
            let weighted = weight_in_frequency_domain(weighting, accel_m_s2, fs_hz)?;
            accel_m_s2.iter().zip(&weighted).for_each(|(&a, &w)| r.push_weighted(a, w));
            r.finish()
        }
    }
}

/// Multiplying factors of the vibration total value (ISO 2631-1 7.2.3, 8.2.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxisFactors {
    /// k_x.
    pub kx: f64,
    /// k_y.
    pub ky: f64,
    /// k_z.
    pub kz: f64,
}

impl AxisFactors {
    /// Health, seated: k_x = k_y = 1.4, k_z = 1 (clause 7.2.3).
    pub const HEALTH: AxisFactors = AxisFactors { kx: 1.4, ky: 1.4, kz: 1.0 };
    /// Comfort, seat surface: k_x = k_y = k_z = 1 (clause 8.2.3).
    pub const COMFORT: AxisFactors = AxisFactors { kx: 1.0, ky: 1.0, kz: 1.0 };
}

/// a_v = (k_x²·a_wx² + k_y²·a_wy² + k_z²·a_wz²)^½, axes absent given as 0.
pub fn vibration_total_value(awx: f64, awy: f64, awz: f64, k: AxisFactors) -> f64 {
    ((k.kx * awx).powi(2) + (k.ky * awy).powi(2) + (k.kz * awz).powi(2)).sqrt()
}

/// The comfort reactions of ISO 2631-1 Annex C whose (overlapping) ranges contain `av_m_s2`.
pub fn comfort_reaction(av_m_s2: f64) -> Vec<&'static str> {
    const TABLE: [(f64, f64, &str); 6] = [
        (0.0, 0.315, "not uncomfortable"),
        (0.315, 0.63, "a little uncomfortable"),
        (0.5, 1.0, "fairly uncomfortable"),
        (0.8, 1.6, "uncomfortable"),
        (1.25, 2.5, "very uncomfortable"),
        (2.0, f64::INFINITY, "extremely uncomfortable"),
    ];
    TABLE.iter().filter(|(lo, hi, _)| av_m_s2 >= *lo && av_m_s2 < *hi).map(|(_, _, s)| *s).collect()
}

/// The r.m.s. of one one-third-octave band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandLevel {
    /// Nominal centre frequency, Hz.
    pub freq_hz: f64,
    /// Band edges 10^((n ∓ ½)/10) Hz.
    pub lower_hz: f64,
    /// Upper band edge, Hz.
    pub upper_hz: f64,
    /// Band r.m.s., unit of the signal.
    pub rms: f64,
}

/// One-third-octave band r.m.s. (base-10 bands of ISO 2631-1 Table 3) from a PSD, for the bands
/// whose edges lie inside the PSD's resolved range (above 2 bins, below Nyquist).
pub fn band_rms(psd: &Psd) -> Vec<BandLevel> {
    let df = psd.df();
    let nyquist = psd.freq_hz.last().copied().unwrap_or(0.0);
    nominal_third_octaves()
        .into_iter()
        .filter_map(|(n, nominal)| {
            let lower = 10f64.powf((n as f64 - 0.5) / 10.0);
            let upper = 10f64.powf((n as f64 + 0.5) / 10.0);
            if upper - lower < 2.0 * df || upper > nyquist {
                return None;
            }
            // Integrate with fractional bins at the edges.
            let ms: f64 = psd
                .freq_hz
                .iter()
                .zip(&psd.density)
                .map(|(&f, &d)| {
                    let (a, b) = ((f - 0.5 * df).max(lower), (f + 0.5 * df).min(upper));
                    if b > a {
                        d * (b - a)
                    } else {
                        0.0
                    }
                })
                .sum();
            Some(BandLevel { freq_hz: nominal, lower_hz: lower, upper_hz: upper, rms: ms.sqrt() })
        })
        .collect()
}

/// Weighted r.m.s. from a PSD: a_w² = ∫|W(f)|²·G(f) df.
pub fn aw_from_psd(psd: &Psd, weighting: Weighting) -> f64 {
    psd.integrate(|f| if f > 0.0 { weighting.factor(f).powi(2) } else { 0.0 }).sqrt()
}

/// The PSD of a signal for band analysis: Welch with the longest power-of-two segment that gives
/// at least 8 segments, but at most `max_segment` samples.
pub fn analysis_psd(x: &[f64], fs_hz: f64, max_segment: usize) -> Result<Psd> {
    let mut seg = 8usize;
    while seg * 2 <= max_segment && seg * 2 * 4 <= x.len() {
        seg *= 2;
    }
    welch_psd(x, fs_hz, seg)
}

#[cfg(test)]
mod tests {
    use super::super::running::CREST_FACTOR_BASIC_LIMIT;
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};
    use std::f64::consts::PI;

    #[test]
    fn time_domain_aw_equals_frequency_domain_aw_of_broadband_noise() {
        let fs = 1000.0;
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(11);
        let n = Normal::new(0.0, 1.0).unwrap();
        let x: Vec<f64> = (0..600_000).map(|_| n.sample(&mut rng)).collect();
        let r = evaluate(&x, fs, Weighting::Wk).unwrap();
        let psd = welch_psd(&x, fs, 8192).unwrap();
        let aw_f = aw_from_psd(&psd, Weighting::Wk);
        assert!((r.aw_m_s2 / aw_f - 1.0).abs() < 0.01, "{} vs {aw_f}", r.aw_m_s2);
    }

    #[test]
    fn sinusoid_vdv_and_mtvv_have_closed_forms() {
        // a = A·sin(ωt) weighted by W(f): a_w = A·|W|/√2; ∫a⁴ dt = (3/8)·(A|W|)⁴·T; MTVV of a
        // stationary sinusoid over whole-period windows = a_w.
        let (fs, f0, a, t) = (1000.0, 4.0, 1.5, 60.0);
        let x: Vec<f64> = (0..(t * fs) as usize).map(|i| a * (2.0 * PI * f0 * i as f64 / fs).sin()).collect();
        let r = evaluate(&x, fs, Weighting::Wk).unwrap();
        let aw = a * Weighting::Wk.factor(f0);
        assert!((r.aw_m_s2 / (aw / 2f64.sqrt()) - 1.0).abs() < 0.01, "{}", r.aw_m_s2);
        let vdv = (0.375 * aw.powi(4) * t).powf(0.25);
        assert!((r.vdv_m_s175 / vdv - 1.0).abs() < 0.01, "{} vs {vdv}", r.vdv_m_s175);
        assert!((r.mtvv_m_s2 / (aw / 2f64.sqrt()) - 1.0).abs() < 0.01);
        // √2 for the steady sine; the start-up transient of the high-pass may add a little.
        assert!(r.crest_factor > 2f64.sqrt() - 0.01 && r.crest_factor < 1.6, "{}", r.crest_factor);
    }

    #[test]
    fn transient_mtvv_and_vdv_have_closed_forms() {
        // A 2 s burst (16 whole periods) of an 8 Hz sine of amplitude A in 30 s of silence:
        // the 1 s running r.m.s. peaks at A|W|/√2 inside the burst, VDV = (3/8·(A|W|)⁴·2)^¼,
        // a_w over the record = A|W|/√2·√(2/30).
        let (fs, f0, a) = (1000.0, 8.0, 3.0);
        let mut x = vec![0.0; 30_000];
        for i in 0..2000 {
            x[10_000 + i] = a * (2.0 * PI * f0 * i as f64 / fs).sin();
        }
        let r = evaluate(&x, fs, Weighting::Wk).unwrap();
        let peak = a * Weighting::Wk.factor(f0);
        let (mtvv, vdv, aw) = (
            peak / 2f64.sqrt(),
            (0.375 * peak.powi(4) * 2.0).powf(0.25),
            peak / 2f64.sqrt() * (2.0f64 / 30.0).sqrt(),
        );
        assert!((r.mtvv_m_s2 / mtvv - 1.0).abs() < 0.01, "{} vs {mtvv}", r.mtvv_m_s2);
        assert!((r.vdv_m_s175 / vdv - 1.0).abs() < 0.01, "{} vs {vdv}", r.vdv_m_s175);
        assert!((r.aw_m_s2 / aw - 1.0).abs() < 0.01, "{} vs {aw}", r.aw_m_s2);
        assert!(r.warnings.iter().any(|w| w.contains("MTVV/a_w")));
    }

    #[test]
    fn a_shock_raises_the_crest_factor_warning() {
        let fs = 1000.0;
        let mut x: Vec<f64> = (0..60_000).map(|i| 0.05 * (2.0 * PI * 5.0 * i as f64 / fs).sin()).collect();
        for v in x[30_000..30_050].iter_mut() {
            *v += 20.0;
        }
        let r = evaluate(&x, fs, Weighting::Wk).unwrap();
        assert!(r.crest_factor > CREST_FACTOR_BASIC_LIMIT, "{}", r.crest_factor);
        assert!(r.warnings.iter().any(|w| w.contains("crest factor")));
    }

    #[test]
    fn a_tone_lands_in_its_band() {
        let fs = 1000.0;
        let x: Vec<f64> = (0..200_000).map(|i| 2.0 * (2.0 * PI * 5.0 * i as f64 / fs).sin()).collect();
        let bands = band_rms(&analysis_psd(&x, fs, 1 << 15).unwrap());
        let best = bands.iter().max_by(|a, b| a.rms.total_cmp(&b.rms)).unwrap();
        assert_eq!(best.freq_hz, 5.0);
        assert!((best.rms / 2f64.sqrt() - 1.0).abs() < 0.02, "{}", best.rms);
    }

    #[test]
    fn comfort_reactions_overlap_as_in_annex_c() {
        assert_eq!(comfort_reaction(0.2), vec!["not uncomfortable"]);
        assert_eq!(comfort_reaction(0.55), vec!["a little uncomfortable", "fairly uncomfortable"]);
        assert_eq!(comfort_reaction(3.0), vec!["extremely uncomfortable"]);
    }

    #[test]
    fn total_value() {
        let av = vibration_total_value(0.3, 0.4, 0.5, AxisFactors::HEALTH);
        assert!((av - ((0.42f64).powi(2) + 0.56f64.powi(2) + 0.25).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn short_signal_is_an_error() {
        assert!(evaluate(&[0.0; 500], 1000.0, Weighting::Wk).is_err());
    }
}
