//! The frequency weightings of ISO 2631-1:1997 Annex A (and Wb of ISO 2631-4 / BS 6841):
//! the exact analog |W(f)| and a digital filter that matches it across the band.
//!
//! W(s) = K·Hh(s)·Hl(s)·Ht(s)·Hs(s) with the band-limiting high-pass Hh and low-pass Hl
//! (Q = 1/√2), the acceleration–velocity transition Ht and the upward step Hs (DC gain
//! (f5/f6)²). Constants: `../shared/standards/README.md` (from ISO 8041-1 and public
//! implementations).

use super::biquad::Biquad;
use crate::error::{Error, Result};
use nalgebra::Complex;
use serde::Serialize;
use std::f64::consts::{FRAC_1_SQRT_2, PI};
use std::sync::{Arc, Mutex, OnceLock};

/// The weightings by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum Weighting {
    /// Vertical z on the seat surface (health, comfort).
    Wk,
    /// Horizontal x, y.
    Wd,
    /// Motion sickness (vertical).
    Wf,
    /// Seat back, x.
    Wc,
    /// Rotational.
    We,
    /// Head, recumbent (vertical).
    Wj,
    /// ISO 2631-4 / BS 6841 vertical.
    Wb,
}

/// The parameters of a weighting (∞ = that factor is 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParams {
    /// f1, high-pass corner, Hz.
    pub f1: f64,
    /// f2, low-pass corner, Hz.
    pub f2: f64,
    /// f3, a-v transition numerator, Hz.
    pub f3: f64,
    /// f4, a-v transition denominator, Hz.
    pub f4: f64,
    /// Q4.
    pub q4: f64,
    /// f5, upward step numerator, Hz.
    pub f5: f64,
    /// Q5.
    pub q5: f64,
    /// f6, upward step denominator, Hz.
    pub f6: f64,
    /// Q6.
    pub q6: f64,
    /// K, the gain.
    pub k: f64,
}

const INF: f64 = f64::INFINITY;

impl Weighting {
    /// Every weighting.
    pub const ALL: [Weighting; 7] = [
        Weighting::Wk,
        Weighting::Wd,
        Weighting::Wf,
        Weighting::Wc,
        Weighting::We,
        Weighting::Wj,
        Weighting::Wb,
    ];

    /// The table of ISO 2631-1 Annex A (Wb: ISO 2631-4).
    pub fn params(self) -> WeightingParams {
        let p =
            |f1, f2, f3, f4, q4, f5, q5, f6, q6, k| WeightingParams { f1, f2, f3, f4, q4, f5, q5, f6, q6, k };
        match self {
            Weighting::Wk => p(0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0),
            Weighting::Wd => p(0.4, 100.0, 2.0, 2.0, 0.63, INF, 1.0, INF, 1.0, 1.0),
            Weighting::Wf => p(0.08, 0.63, INF, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1.0),
            Weighting::Wc => p(0.4, 100.0, 8.0, 8.0, 0.63, INF, 1.0, INF, 1.0, 1.0),
            Weighting::We => p(0.4, 100.0, 1.0, 1.0, 0.63, INF, 1.0, INF, 1.0, 1.0),
            Weighting::Wj => p(0.4, 100.0, INF, INF, 1.0, 3.75, 0.91, 5.32, 0.91, 1.0),
            Weighting::Wb => p(0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.90, 4.0, 0.95, 1.024),
        }
    }

    /// The name as in the standard (`Wk`).
    pub fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wf => "Wf",
            Weighting::Wc => "Wc",
            Weighting::We => "We",
            Weighting::Wj => "Wj",
            Weighting::Wb => "Wb",
        }
    }

    /// The frequency range over which the weighting is used, Hz: 0.1–0.5 Hz for motion sickness
    /// (Wf), 0.5–80 Hz for the others (ISO 2631-1 clauses 7–9).
    pub fn band_hz(self) -> (f64, f64) {
        match self {
            Weighting::Wf => (0.1, 0.5),
            _ => (0.5, 80.0),
        }
    }

    /// The second-order analog sections [Hh, Hl, Ht, Hs] as (numerator, denominator)
    /// coefficients in ascending powers of s, K folded into the first.
    fn sections(self) -> [([f64; 3], [f64; 3]); 4] {
        let p = self.params();
        let w = |f: f64| 2.0 * PI * f;
        let (w1, w2) = (w(p.f1), w(p.f2));
        let q = FRAC_1_SQRT_2;
        // Hh = s²/(s² + s·ω1/Q + ω1²) written as (s/ω1)² / ((s/ω1)² + (s/ω1)/Q + 1).
        let hh = ([0.0, 0.0, p.k / (w1 * w1)], [1.0, 1.0 / (q * w1), 1.0 / (w1 * w1)]);
        let hl = ([1.0, 0.0, 0.0], [1.0, 1.0 / (q * w2), 1.0 / (w2 * w2)]);
        let ht = if p.f4.is_infinite() {
            ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0])
        } else {
            let (w3, w4) = (w(p.f3), w(p.f4));
            let num1 = if p.f3.is_infinite() { 0.0 } else { 1.0 / w3 };
            ([1.0, num1, 0.0], [1.0, 1.0 / (p.q4 * w4), 1.0 / (w4 * w4)])
        };
        let hs = if p.f5.is_infinite() {
            ([1.0, 0.0, 0.0], [1.0, 0.0, 0.0])
        } else {
            let (w5, w6) = (w(p.f5), w(p.f6));
            let g = (w5 / w6).powi(2);
            ([g, g / (p.q5 * w5), g / (w5 * w5)], [1.0, 1.0 / (p.q6 * w6), 1.0 / (w6 * w6)])
        };
        [hh, hl, ht, hs]
    }

    /// The analog response W(j2πf).
    pub fn response(self, freq_hz: f64) -> Complex<f64> {
        self.response_fn()(freq_hz)
    }

    /// W(j2πf) as a function with the sections computed once (for evaluating many frequencies).
    pub fn response_fn(self) -> impl Fn(f64) -> Complex<f64> {
        let sections = self.sections();
        move |freq_hz: f64| {
            let w = 2.0 * PI * freq_hz;
            let (num, den) =
                sections.iter().fold((Complex::new(1.0, 0.0), Complex::new(1.0, 0.0)), |(an, ad), (n, d)| {
                    // p(jω) = p0 − p2·ω² + j·p1·ω
                    (
                        an * Complex::new(n[0] - n[2] * w * w, n[1] * w),
                        ad * Complex::new(d[0] - d[2] * w * w, d[1] * w),
                    )
                });
            num / den
        }
    }

    /// |W(f)|, the weighting factor at `freq_hz`.
    pub fn factor(self, freq_hz: f64) -> f64 {
        self.response(freq_hz).norm()
    }
}

impl std::str::FromStr for Weighting {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL.into_iter().find(|w| w.name().eq_ignore_ascii_case(s)).ok_or_else(|| {
            Error::invalid("weighting", "one of Wk, Wd, Wf, Wc, We, Wj, Wb", format!("\"{s}\""))
        })
    }
}

impl std::fmt::Display for Weighting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Largest deviation of the digital weighting from the analog allowed over its band.
pub const MAX_FILTER_DEVIATION: f64 = 0.005;

/// A weighting as a cascade of biquads (bilinear transform with pre-warping), checked against the
/// analog response over the weighting's band at construction.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    /// The weighting.
    pub weighting: Weighting,
    /// Sample rate, Hz.
    pub fs_hz: f64,
    sections: Vec<Biquad>,
}

impl WeightingFilter {
    /// Builds the filter for sample rate `fs_hz`; an error if the rate is too low for the band
    /// (the digital response would deviate from |W(f)| by more than 0.5 % within it).
    pub fn new(weighting: Weighting, fs_hz: f64) -> Result<Self> {
        let sections = Self::design(weighting, fs_hz)?;
        let f = Self { weighting, fs_hz, sections };
        let (dev, at) = f.max_deviation();
        if dev > MAX_FILTER_DEVIATION {
            return Err(Self::too_slow(weighting, fs_hz, dev, at));
        }
        Ok(f)
    }

    /// The filter if it matches |W(f)| within 0.5 % at this rate, without the search for the rate
    /// that would (which only the error message needs).
    pub fn try_new(weighting: Weighting, fs_hz: f64) -> Option<Self> {
        let f = Self { weighting, fs_hz, sections: Self::design(weighting, fs_hz).ok()? };
        (f.max_deviation().0 <= MAX_FILTER_DEVIATION).then_some(f)
    }

    fn too_slow(weighting: Weighting, fs_hz: f64, dev: f64, at: f64) -> Error {
        let mut need = fs_hz;
        while need < 1e6
            && Self::design(weighting, need)
                .map(|s| {
                    Self { weighting, fs_hz: need, sections: s }.max_deviation().0 > MAX_FILTER_DEVIATION
                })
                .unwrap_or(true)
        {
            need *= 1.25;
        }
        Error::invalid(
                "sample rate (Hz)",
                format!(
                    "high enough for {weighting} over {}–{} Hz: the digital filter deviates from |W(f)| by {:.1} % at {at:.3} Hz (limit {} %); resample to ≥ {:.0} Hz or evaluate from a PSD",
                    weighting.band_hz().0,
                    weighting.band_hz().1,
                    100.0 * dev,
                    100.0 * MAX_FILTER_DEVIATION,
                    need.ceil()
                ),
                fs_hz,
            )
    }

    /// Each section by the bilinear transform, pre-warped at its own frequency; the pre-warp
    /// frequencies (each from a log grid between half the band's lower end and 0.45·fs) are chosen
    /// together, by coordinate descent, to minimise the whole cascade's largest deviation from |W|
    /// over the band: the sections' errors then cancel instead of adding up (Wk at 1 kHz: 0.16 %
    /// against 1.2 % with each section pre-warped for itself).
    fn design(weighting: Weighting, fs_hz: f64) -> Result<Vec<Biquad>> {
        if !(fs_hz.is_finite() && fs_hz > 0.0) {
            return Err(Error::invalid("sample rate (Hz)", "> 0", fs_hz));
        }
        let (lo, hi) = weighting.band_hz();
        if hi >= 0.45 * fs_hz {
            return Err(Error::invalid(
                "sample rate (Hz)",
                format!("above {:.0} Hz for {weighting}, whose band reaches {hi} Hz", hi / 0.45),
                fs_hz,
            ));
        }
        let t = 1.0 / fs_hz;
        let probe: Vec<f64> = (0..=200).map(|i| lo * (hi / lo).powf(i as f64 / 200.0)).collect();
        let z: Vec<Complex<f64>> =
            probe.iter().map(|&f| Complex::from_polar(1.0, 2.0 * PI * f * t)).collect();
        let target: Vec<f64> = probe.iter().map(|&f| weighting.factor(f)).collect();
        let (p_lo, p_hi) = (0.5 * lo, 0.45 * fs_hz);
        let prewarps: Vec<f64> = (0..=160).map(|i| p_lo * (p_hi / p_lo).powf(i as f64 / 160.0)).collect();
        // Per dynamic section, every candidate's biquad and its |H| on the probe grid; the
        // constant gains multiply in.
        let mut gain = 1.0;
        let mut candidates: Vec<Vec<(Biquad, Vec<f64>)>> = Vec::new();
        for (num, den) in weighting.sections() {
            if den[1] == 0.0 && den[2] == 0.0 && num[1] == 0.0 && num[2] == 0.0 {
                gain *= num[0] / den[0];
                continue;
            }
            candidates.push(
                prewarps
                    .iter()
                    .map(|&fp| {
                        let wp = 2.0 * PI * fp;
                        let b = Biquad::bilinear(num, den, wp / (wp * t / 2.0).tan());
                        let mag = z.iter().map(|&z| b.response(z).norm()).collect();
                        (b, mag)
                    })
                    .collect(),
            );
        }
        let worst = |choice: &[usize]| {
            (0..probe.len())
                .map(|k| {
                    let d: f64 = choice.iter().zip(&candidates).map(|(&c, s)| s[c].1[k]).product();
                    (gain * d / target[k] - 1.0).abs()
                })
                .fold(0.0, f64::max)
        };
        // Start from each section pre-warped near the band's geometric centre; sweep until no
        // section's choice improves the cascade.
        let mid = prewarps.iter().position(|&f| f >= (lo * hi).sqrt()).unwrap_or(0);
        let mut choice = vec![mid; candidates.len()];
        let mut best = worst(&choice);
        for _ in 0..8 {
            let before = best;
            for i in 0..choice.len() {
                for c in 0..prewarps.len() {
                    let mut next = choice.clone();
                    next[i] = c;
                    let d = worst(&next);
                    if d < best {
                        (best, choice) = (d, next);
                    }
                }
            }
            if best >= before {
                break;
            }
        }
        let mut out: Vec<Biquad> = choice.iter().zip(&candidates).map(|(&c, s)| s[c].0).collect();
        if gain != 1.0 {
            out.push(Biquad::gain(gain));
        }
        Ok(out)
    }

    /// The largest relative deviation |H_digital|/|W| − 1 over the band (200 log-spaced points)
    /// and where it is.
    pub fn max_deviation(&self) -> (f64, f64) {
        let (lo, hi) = self.weighting.band_hz();
        let mut worst = (0.0, lo);
        for i in 0..=200 {
            let f = lo * (hi / lo).powf(i as f64 / 200.0);
            let d = (self.digital_factor(f) / self.weighting.factor(f) - 1.0).abs();
            if d > worst.0 {
                worst = (d, f);
            }
        }
        worst
    }

    /// |H(e^{jωT})| of the digital filter at `freq_hz`.
    pub fn digital_factor(&self, freq_hz: f64) -> f64 {
        let z = Complex::from_polar(1.0, 2.0 * PI * freq_hz / self.fs_hz);
        self.sections.iter().map(|b| b.response(z).norm()).product()
    }

    /// Filters a signal from rest.
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let mut f = self.clone();
        x.iter().map(|&v| f.process(v)).collect()
    }

    /// One sample through the filter, which keeps its state (a new filter is at rest).
    #[inline]
    pub fn process(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |acc, b| b.process(acc))
    }

    /// The second-order sections, in the order a sample goes through them.
    pub fn sections(&self) -> &[Biquad] {
        &self.sections
    }
}

/// How a signal is weighted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WeightingMethod {
    /// The recursive digital filter [`WeightingFilter`] (causal, streaming).
    TimeDomain,
    /// Multiplication by the exact analog W(f) in the frequency domain (FFT of the zero-padded
    /// record): exact magnitude and phase at any sample rate up to Nyquist.
    FrequencyDomain,
}

impl WeightingMethod {
    /// Every method.
    pub const ALL: [Self; 2] = [Self::TimeDomain, Self::FrequencyDomain];

    /// The scenario's name (`ride.weighting_method`), as serde writes it.
    pub fn name(self) -> &'static str {
        match self {
            Self::TimeDomain => "time-domain",
            Self::FrequencyDomain => "frequency-domain",
        }
    }
}

/// A process-wide memo: the value for `key` from `cache`, or `compute`d and kept (the oldest
/// entry makes room once `keep` are kept). A poisoned lock only costs a recomputation.
fn remembered<K: PartialEq, V: Clone>(
    cache: &Mutex<Vec<(K, V)>>,
    key: K,
    keep: usize,
    compute: impl FnOnce() -> V,
) -> V {
    if let Some(v) = cache.lock().ok().and_then(|c| c.iter().find(|e| e.0 == key).map(|e| e.1.clone())) {
        return v;
    }
    let v = compute();
    if let Ok(mut c) = cache.lock() {
        if c.len() >= keep {
            c.remove(0);
        }
        c.push((key, v.clone()));
    }
    v
}

/// Filter designs remembered: (weighting, sample rate bits) → the filter if valid.
type DesignMemo = ((Weighting, u64), Option<WeightingFilter>);

/// The time-domain filter of `w` at `fs_hz` (at rest) if it matches |W(f)| within
/// [`MAX_FILTER_DEVIATION`] there; the design (a pre-warp search of a few ms) is remembered per
/// weighting and sample rate.
pub fn time_domain_filter(w: Weighting, fs_hz: f64) -> Option<WeightingFilter> {
    static DESIGNS: OnceLock<Mutex<Vec<DesignMemo>>> = OnceLock::new();
    let cache = DESIGNS.get_or_init(Default::default);
    remembered(cache, (w, fs_hz.to_bits()), 64, || WeightingFilter::try_new(w, fs_hz))
}

/// Weights a record: with the time-domain filter when it matches |W(f)| within 0.5 % at this
/// sample rate, otherwise in the frequency domain. Returns the weighted signal and the method.
pub fn weight_signal(w: Weighting, x: &[f64], fs_hz: f64) -> Result<(Vec<f64>, WeightingMethod)> {
    match time_domain_filter(w, fs_hz) {
        Some(f) => Ok((f.apply(x), WeightingMethod::TimeDomain)),
        None => Ok((weight_in_frequency_domain(w, x, fs_hz)?, WeightingMethod::FrequencyDomain)),
    }
}

/// Weights a record by W(f) in the frequency domain, zero-padded by 20 time constants of the
/// weighting's slowest pole (the band-limiting high-pass, 1/(ζ·2π·f1)) so that the response
/// does not wrap around (e^−20 of it does).
pub fn weight_in_frequency_domain(w: Weighting, x: &[f64], fs_hz: f64) -> Result<Vec<f64>> {
    if !(fs_hz.is_finite() && fs_hz > 0.0) {
        return Err(Error::invalid("sample rate (Hz)", "> 0", fs_hz));
    }
    let slowest_tau_s = 1.0 / (FRAC_1_SQRT_2 * 2.0 * PI * w.params().f1);
    let pad = (20.0 * slowest_tau_s * fs_hz).ceil() as usize;
    let n = (x.len() + pad).next_power_of_two().max(2);
    let (fwd, inv) = (crate::signal::forward_fft(n), crate::signal::inverse_fft(n));
    let mut buf = vec![0.0; n];
    buf[..x.len()].copy_from_slice(x);
    let table = response_table(w, fs_hz, n);
    WORKSPACE.with(|cell| -> Result<()> {
        let ws = &mut *cell.borrow_mut();
        ws.prepare(n, fwd.get_scratch_len().max(inv.get_scratch_len()));
        let (spec, scratch) = (&mut ws.spectrum, &mut ws.scratch);
        fwd.process_with_scratch(&mut buf, spec, scratch)
            .map_err(|e| Error::Numerical(format!("FFT: {e}")))?;
        for (c, wk) in spec.iter_mut().zip(table.iter()) {
            *c *= *wk;
        }
        // The inverse of a real signal's spectrum needs real DC and Nyquist bins.
        spec[0].im = 0.0;
        if let Some(last) = spec.last_mut() {
            last.im = 0.0;
        }
        let done = inv
            .process_with_scratch(spec, &mut buf, scratch)
            .map_err(|e| Error::Numerical(format!("inverse FFT: {e}")));
        ws.release_if_large();
        done
    })?;
    buf.truncate(x.len());
    Ok(buf)
}

/// A W(f)/n table and what it is for: weighting, sample rate (bits), FFT length.
type ResponseTable = ((Weighting, u64, usize), Arc<[Complex<f64>]>);

/// W(k·fs/n)/n for k = 0 … n/2 (0 at DC), computed once per (w, fs, n) in the process and
/// shared by its threads; the last few are kept.
fn response_table(w: Weighting, fs_hz: f64, n: usize) -> Arc<[Complex<f64>]> {
    static TABLES: OnceLock<Mutex<Vec<ResponseTable>>> = OnceLock::new();
    remembered(TABLES.get_or_init(Default::default), (w, fs_hz.to_bits(), n), 8, || {
        let response = w.response_fn();
        std::iter::once(Complex::new(0.0, 0.0))
            .chain((1..=n / 2).map(|k| response(k as f64 * fs_hz / n as f64) / n as f64))
            .collect()
    })
}

/// This thread's frequency-domain weighting buffers, kept between calls (a ride weights
/// cushion and floor records of one length; a sweep runs many rides on each thread).
#[derive(Default)]
struct Workspace {
    spectrum: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl Workspace {
    /// Complex values kept between calls at most (16 MiB per buffer).
    const KEEP_MAX: usize = 1 << 20;

    /// Sizes the buffers for FFT length `n`.
    fn prepare(&mut self, n: usize, scratch_len: usize) {
        self.spectrum.resize(n / 2 + 1, Complex::new(0.0, 0.0));
        self.scratch.resize(scratch_len, Complex::new(0.0, 0.0));
    }

    /// Gives the buffers back after a record longer than `KEEP_MAX` (hours at 1 kHz).
    fn release_if_large(&mut self) {
        if self.spectrum.len() > Self::KEEP_MAX {
            *self = Self::default();
        }
    }
}

thread_local! {
    static WORKSPACE: std::cell::RefCell<Workspace> = std::cell::RefCell::new(Workspace::default());
}

/// The nominal one-third-octave frequencies of ISO 2631-1 Table 3, 0.02 to 400 Hz, with the
/// band number n (exact centre 10^(n/10) Hz).
pub fn nominal_third_octaves() -> Vec<(i32, f64)> {
    const MANTISSA: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];
    (-17..=26)
        .map(|n: i32| {
            let decade = n.div_euclid(10);
            let m = MANTISSA[n.rem_euclid(10) as usize];
            // Through the decimal text, so that 0.16 is the double nearest 0.16.
            (n, format!("{m}e{decade}").parse().unwrap_or(m * 10f64.powi(decade)))
        })
        .collect()
}

#[cfg(test)]
mod tests {

    #[test]
    fn a_methods_name_is_the_one_serde_reads_and_writes() {
        for m in WeightingMethod::ALL {
            assert_eq!(serde_json::to_value(m).unwrap(), m.name());
            assert_eq!(serde_json::from_value::<WeightingMethod>(m.name().into()).unwrap(), m);
        }
    }
    use super::*;

    /// ISO 2631-1:1997 Table 3 weighting factors (×1000) at nominal frequencies. The Wk values at
    /// 0.5, 1, 4, 6.3, 16 and 80 Hz are those quoted in the project's standards notes; the rest
    /// are the published table as reproduced in public sources.
    const WK: &[(f64, f64)] = &[
        (0.1, 31.2),
        (0.125, 48.6),
        (0.16, 79.0),
        (0.2, 121.0),
        (0.25, 182.0),
        (0.315, 263.0),
        (0.4, 352.0),
        (0.5, 418.0),
        (0.63, 459.0),
        (0.8, 477.0),
        (1.0, 482.0),
        (1.25, 484.0),
        (1.6, 494.0),
        (2.0, 531.0),
        (2.5, 631.0),
        (3.15, 804.0),
        (4.0, 967.0),
        (5.0, 1039.0),
        (6.3, 1054.0),
        (8.0, 1036.0),
        (10.0, 988.0),
        (12.5, 902.0),
        (16.0, 768.0),
        (20.0, 636.0),
        (25.0, 513.0),
        (31.5, 405.0),
        (40.0, 314.0),
        (50.0, 246.0),
        (63.0, 186.0),
        (80.0, 132.0),
    ];
    const WD: &[(f64, f64)] = &[
        (0.5, 853.0),
        (1.0, 1011.0),
        (2.0, 890.0),
        (4.0, 512.0),
        (8.0, 253.0),
        (16.0, 125.0),
        (31.5, 63.2),
        (63.0, 29.5),
    ];
    const WF: &[(f64, f64)] = &[
        (0.1, 695.0),
        (0.125, 895.0),
        (0.16, 1006.0),
        (0.2, 992.0),
        (0.25, 854.0),
        (0.315, 619.0),
        (0.4, 384.0),
        (0.5, 224.0),
    ];

    fn check(w: Weighting, table: &[(f64, f64)]) {
        for &(f, v) in table {
            let got = 1000.0 * w.factor(f);
            assert!((got / v - 1.0).abs() < 0.005, "{w} at {f} Hz: {got:.2} vs table {v}");
        }
    }

    #[test]
    fn analog_factors_match_table_3() {
        check(Weighting::Wk, WK);
        check(Weighting::Wd, WD);
        check(Weighting::Wf, WF);
    }

    #[test]
    fn digital_filter_at_2_khz_matches_the_analog_across_the_band() {
        for w in Weighting::ALL {
            let f = WeightingFilter::new(w, 2000.0).unwrap();
            assert!(f.max_deviation().0 < MAX_FILTER_DEVIATION);
            // Checked independently of max_deviation's own grid, at the nominal frequencies.
            let (lo, hi) = w.band_hz();
            for (_, fr) in nominal_third_octaves().into_iter().filter(|&(_, fr)| fr >= lo && fr <= hi) {
                assert!((f.digital_factor(fr) / w.factor(fr) - 1.0).abs() < MAX_FILTER_DEVIATION, "{w} {fr}");
            }
        }
    }

    #[test]
    fn frequency_domain_weighting_equals_the_time_domain_filter() {
        let fs = 2000.0;
        // A multisine inside the band, 0.7 to 60 Hz.
        let x: Vec<f64> = (0..40_000)
            .map(|i| {
                let t = i as f64 / fs;
                (0..12).map(|k| (2.0 * PI * 0.7 * 1.45f64.powi(k) * t + k as f64).sin()).sum::<f64>()
            })
            .collect();
        let a = WeightingFilter::new(Weighting::Wk, fs).unwrap().apply(&x);
        let b = weight_in_frequency_domain(Weighting::Wk, &x, fs).unwrap();
        let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
        let diff: Vec<f64> = a.iter().zip(&b).map(|(p, q)| p - q).collect();
        assert!(rms(&diff) / rms(&a) < 0.02, "{}", rms(&diff) / rms(&a));
        // The thread's workspace carries nothing from one call to the next: the same record
        // weighted again, after others of other lengths, weightings and rates, is the same.
        let _ = weight_in_frequency_domain(Weighting::Wd, &x[..7000], 500.0).unwrap();
        let _ = weight_in_frequency_domain(Weighting::Wk, &x[..30_000], fs).unwrap();
        assert_eq!(weight_in_frequency_domain(Weighting::Wk, &x, fs).unwrap(), b);
    }

    #[test]
    fn too_low_a_sample_rate_is_an_error() {
        let e = WeightingFilter::new(Weighting::Wk, 120.0).unwrap_err().to_string();
        assert!(e.contains("sample rate (Hz) must be"), "{e}");
        // At 500 Hz the bilinear design misses |Wk| near 80 Hz by more than 0.5 %: refused, not
        // silently wrong; at a ride's 1 kHz the jointly pre-warped cascade is within 0.2 %.
        let e = WeightingFilter::new(Weighting::Wk, 500.0).unwrap_err().to_string();
        assert!(e.contains("resample to"), "{e}");
        let f = WeightingFilter::new(Weighting::Wk, 1000.0).unwrap();
        assert!(f.max_deviation().0 < 0.002, "{:?}", f.max_deviation());
        // Between the design's own probe frequencies too: a grid ten times as fine.
        let worst = (0..=2000)
            .map(|i| 0.5 * 160f64.powf(i as f64 / 2000.0))
            .map(|fr| (f.digital_factor(fr) / Weighting::Wk.factor(fr) - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.002, "{worst}");
    }

    #[test]
    fn filtered_sine_has_the_weighted_amplitude() {
        let fs = 2000.0;
        let filt = WeightingFilter::new(Weighting::Wk, fs).unwrap();
        for f0 in [1.0, 5.0, 40.0] {
            let x: Vec<f64> = (0..80_000).map(|i| (2.0 * PI * f0 * i as f64 / fs).sin()).collect();
            let y = filt.apply(&x);
            let tail = &y[40_000..];
            let peak = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!((peak / Weighting::Wk.factor(f0) - 1.0).abs() < 0.01, "{f0} Hz: {peak}");
        }
    }

    #[test]
    fn nominal_frequencies_run_from_0_02_to_400() {
        let f = nominal_third_octaves();
        assert_eq!(f.first().unwrap().1, 0.02);
        assert_eq!(f.last().unwrap().1, 400.0);
        assert!(f.iter().any(|&(n, v)| n == 5 && v == 3.15));
    }
}
