//! The ISO 2631-1 quantities of one acceleration accumulated one sample at a time: the weighted
//! and unweighted r.m.s. (Eq. 1), the maxima of the linear and exponential running r.m.s. (MTVV,
//! Eqs. 2–4, τ = 1 s), the VDV (Eq. 5) and the crest factor, in O(τ·fs) memory whatever the
//! length of the record.

use super::weighting::{Weighting, WeightingFilter, WeightingMethod};
use crate::error::{Error, Result};
use serde::Serialize;

/// The basic evaluation method of ISO 2631-1 clause 6.2.1 is adequate up to this crest factor.
pub const CREST_FACTOR_BASIC_LIMIT: f64 = 9.0;

/// The evaluation of one weighted acceleration signal.
#[derive(Debug, Clone, Serialize)]
pub struct ComfortReport {
    /// The weighting applied.
    pub weighting: Weighting,
    /// How the signal was weighted: the recursive filter where it matches |W(f)| within 0.5 % at
    /// the sample rate, otherwise exactly in the frequency domain.
    pub method: WeightingMethod,
    /// Weighted r.m.s. a_w (Eq. 1), m/s².
    pub aw_m_s2: f64,
    /// Unweighted r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Maximum transient vibration value, linear running r.m.s. with τ = 1 s (Eqs. 2, 4), m/s².
    pub mtvv_m_s2: f64,
    /// The same with the exponential running r.m.s. (Eq. 3), m/s².
    pub mtvv_exponential_m_s2: f64,
    /// Fourth-power vibration dose value (Eq. 5), m/s^1.75.
    pub vdv_m_s175: f64,
    /// Peak / r.m.s. of the weighted signal.
    pub crest_factor: f64,
    /// MTVV/a_w (ISO 2631-1 6.3.3: additional methods advised above 1.5).
    pub mtvv_ratio: f64,
    /// Warnings about the validity of the basic method.
    pub warnings: Vec<String>,
    /// Duration of the signal, s.
    pub duration_s: f64,
}

/// The largest acceleration evaluated, m/s² (10⁵ g).
pub const MAX_ACCEL_M_S2: f64 = 1e6;

/// The running r.m.s.'s integration time, s (ISO 2631-1 6.3.1: τ = 1 s for the MTVV).
const TAU_S: f64 = 1.0;

/// Sums over the samples of one acceleration; [`evaluate`](super::evaluate) is this over a
/// whole record, and a ride keeps one per signal instead of the record.
#[derive(Debug, Clone)]
pub struct RunningComfort {
    weighting: Weighting,
    /// The weighting filter; `None` when the samples come weighted ([`Self::push_weighted`]).
    filter: Option<WeightingFilter>,
    fs_hz: f64,
    n: usize,
    raw_sq: f64,
    raw_peak: f64,
    sq: f64,
    fourth: f64,
    peak: f64,
    /// The last τ·fs weighted samples, a ring; `slot` is the oldest.
    window: Vec<f64>,
    slot: usize,
    window_sq: f64,
    decay: f64,
    exp_ms: f64,
    lin_max: f64,
    exp_max: f64,
}

impl RunningComfort {
    /// Sums of `weighting` at `fs_hz`: weighted here by `filter` (time domain), or, with `None`,
    /// weighted by the caller.
    pub fn new(weighting: Weighting, fs_hz: f64, filter: Option<WeightingFilter>) -> Self {
        let w = (TAU_S * fs_hz).round().max(1.0) as usize;
        Self {
            weighting,
            filter,
            fs_hz,
            n: 0,
            raw_sq: 0.0,
            raw_peak: 0.0,
            sq: 0.0,
            fourth: 0.0,
            peak: 0.0,
            window: vec![0.0; w],
            slot: 0,
            window_sq: 0.0,
            decay: (-1.0 / (fs_hz * TAU_S)).exp(),
            exp_ms: 0.0,
            lin_max: 0.0,
            exp_max: 0.0,
        }
    }

    /// One raw sample, weighted by the filter (a no-op weighting without one).
    #[inline]
    pub fn push(&mut self, raw: f64) {
        let weighted = match self.filter.as_mut() {
            Some(f) => f.process(raw),
            None => raw,
        };
        self.push_weighted(raw, weighted);
    }

    /// One raw sample and its weighted value.
    #[inline]
    pub fn push_weighted(&mut self, raw: f64, v: f64) {
        self.raw_peak = if raw.is_finite() { self.raw_peak.max(raw.abs()) } else { f64::INFINITY };
        self.raw_sq += raw * raw;
        let v2 = v * v;
        self.sq += v2;
        self.fourth += v.powi(4);
        self.peak = self.peak.max(v.abs());
        let w = self.window.len();
        let old = self.window[self.slot];
        self.window_sq += v2;
        if self.n >= w {
            self.window_sq -= old * old;
        }
        self.window[self.slot] = v;
        self.slot = if self.slot + 1 == w { 0 } else { self.slot + 1 };
        // Exact recursion of (1/τ)∫ a²(ξ)·exp((ξ − t)/τ) dξ with a² held over each sample.
        self.exp_ms = self.exp_ms * self.decay + v2 * (1.0 - self.decay);
        self.n += 1;
        if self.n >= w {
            self.lin_max = self.lin_max.max(self.window_sq);
            self.exp_max = self.exp_max.max(self.exp_ms);
        }
    }

    /// The report over the samples pushed: an error for a peak beyond any accelerometer or a
    /// record shorter than τ.
    pub fn finish(&self) -> Result<ComfortReport> {
        let duration = check_record(self.raw_peak, self.n, self.fs_hz)?;
        let n = self.n as f64;
        let aw = (self.sq / n).sqrt();
        let mtvv = (self.lin_max.max(0.0) / self.window.len() as f64).sqrt();
        let vdv = (self.fourth / self.fs_hz).powf(0.25);
        let crest = if aw > 0.0 { self.peak / aw } else { 0.0 };
        let mut warnings = Vec::new();
        if crest > CREST_FACTOR_BASIC_LIMIT {
            warnings.push(format!(
                "crest factor {crest:.1} > 9: the basic (r.m.s.) method may underestimate the effect; use MTVV and VDV (ISO 2631-1 6.2.1)"
            ));
        }
        let ratio = if aw > 0.0 { mtvv / aw } else { 0.0 };
        if ratio > 1.5 {
            warnings
                .push(format!("MTVV/a_w = {ratio:.2} > 1.5: additional methods advised (ISO 2631-1 6.3.3)"));
        }
        Ok(ComfortReport {
            weighting: self.weighting,
            method: if self.filter.is_some() {
                WeightingMethod::TimeDomain
            } else {
                WeightingMethod::FrequencyDomain
            },
            aw_m_s2: aw,
            rms_m_s2: (self.raw_sq / n).sqrt(),
            mtvv_m_s2: mtvv,
            mtvv_exponential_m_s2: self.exp_max.sqrt(),
            vdv_m_s175: vdv,
            crest_factor: crest,
            mtvv_ratio: ratio,
            warnings,
            duration_s: duration,
        })
    }
}

/// Whether a record of `samples` at `fs_hz` with the peak |a| `raw_peak` (m/s², infinite for a
/// non-finite sample) can be rated; its duration, s. An error for a peak beyond any
/// accelerometer or a record shorter than τ.
pub(crate) fn check_record(raw_peak: f64, samples: usize, fs_hz: f64) -> Result<f64> {
    if raw_peak > MAX_ACCEL_M_S2 {
        // Beyond any accelerometer (and the fourth powers of the VDV would overflow): a unit
        // or scaling error in the data, not a ride to rate.
        return Err(Error::invalid(
            "acceleration samples",
            format!("finite and at most {MAX_ACCEL_M_S2:e} m/s² in magnitude (check the unit)"),
            format!("a peak of {raw_peak:e} m/s²"),
        ));
    }
    let duration = samples as f64 / fs_hz;
    if duration < TAU_S {
        return Err(Error::invalid(
            "signal duration (s)",
            ">= 1 s (the running r.m.s. has τ = 1 s)",
            duration,
        ));
    }
    Ok(duration)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    #[test]
    fn running_sums_are_the_definitions_evaluated_by_brute_force() {
        let fs = 200.0;
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(9);
        let normal = Normal::new(0.0, 1.0).unwrap();
        let x: Vec<f64> =
            (0..3000).map(|i| normal.sample(&mut rng) * (1.0 + (i as f64 / 400.0).sin())).collect();
        let mut r = RunningComfort::new(Weighting::Wk, fs, None);
        x.iter().for_each(|&v| r.push(v));
        let rep = r.finish().unwrap();
        let n = x.len() as f64;
        let w = fs as usize;
        // MTVV: the largest 1 s window's r.m.s., every window summed afresh (ISO 2631-1 Eq. 2).
        let mtvv = (w..=x.len())
            .map(|e| (x[e - w..e].iter().map(|v| v * v).sum::<f64>() / w as f64).sqrt())
            .fold(0.0, f64::max);
        assert!((rep.mtvv_m_s2 / mtvv - 1.0).abs() < 1e-12, "{} vs {mtvv}", rep.mtvv_m_s2);
        let vdv = (x.iter().map(|v| v.powi(4)).sum::<f64>() / fs).powf(0.25);
        assert!((rep.vdv_m_s175 / vdv - 1.0).abs() < 1e-12);
        let rms = (x.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
        assert!((rep.aw_m_s2 / rms - 1.0).abs() < 1e-12 && (rep.rms_m_s2 / rms - 1.0).abs() < 1e-12);
        let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((rep.crest_factor - peak / rms).abs() < 1e-12);
        // The exponential running r.m.s. of a constant approaches the constant (Eq. 3).
        let mut c = RunningComfort::new(Weighting::Wk, fs, None);
        (0..4000).for_each(|_| c.push(2.0));
        assert!((c.finish().unwrap().mtvv_exponential_m_s2 / 2.0 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn streaming_through_the_filter_is_the_filtered_record() {
        let fs = 1000.0;
        let f = crate::comfort::time_domain_filter(Weighting::Wk, fs).expect("Wk is within 0.5 % at 1 kHz");
        let x: Vec<f64> =
            (0..20_000).map(|i| (i as f64 * 0.013).sin() + 0.3 * (i as f64 * 0.29).cos()).collect();
        let mut r = RunningComfort::new(Weighting::Wk, fs, Some(f.clone()));
        x.iter().for_each(|&v| r.push(v));
        let y = f.apply(&x);
        let aw = (y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64).sqrt();
        assert_eq!(r.finish().unwrap().aw_m_s2, aw);
        assert_eq!(r.finish().unwrap().method, WeightingMethod::TimeDomain);
    }
}
