//! Welch's power spectral density: Hann window, 50 % overlap, one-sided density.

use crate::error::{Error, Result};
use serde::Serialize;

/// A one-sided power spectral density.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Psd {
    /// Bin frequencies, Hz, from 0 to the Nyquist frequency.
    pub freq_hz: Vec<f64>,
    /// Density, (unit of the signal)²/Hz; ∫ density df equals the signal's mean square.
    pub density: Vec<f64>,
}

impl Psd {
    /// Frequency resolution, Hz.
    pub fn df(&self) -> f64 {
        if self.freq_hz.len() > 1 {
            self.freq_hz[1] - self.freq_hz[0]
        } else {
            0.0
        }
    }

    /// ∫ density·g(f) df over the bins (rectangle rule), e.g. a weighted mean square.
    pub fn integrate(&self, g: impl Fn(f64) -> f64) -> f64 {
        let df = self.df();
        self.freq_hz.iter().zip(&self.density).map(|(&f, &d)| d * g(f) * df).sum()
    }
}

/// Welch PSD of `x` sampled at `fs_hz`, with segments of `segment_len` samples (Hann window,
/// 50 % overlap, mean removed per segment). The one-sided density is scaled so that its integral
/// is the mean square of the (de-meaned) signal.
pub fn welch_psd(x: &[f64], fs_hz: f64, segment_len: usize) -> Result<Psd> {
    let mut w = WelchStream::new(fs_hz, segment_len)?;
    x.iter().for_each(|&v| w.push(v));
    w.finish()
}

/// [`welch_psd`] one sample at a time: one segment is kept, each full segment is transformed and
/// added to the average as it completes (the same numbers as the whole record, in O(segment)
/// memory).
#[derive(Clone)]
pub struct WelchStream {
    fs_hz: f64,
    window: Vec<f64>,
    fft: std::sync::Arc<dyn realfft::RealToComplex<f64>>,
    input: Vec<f64>,
    spectrum: Vec<realfft::num_complex::Complex<f64>>,
    scratch: Vec<realfft::num_complex::Complex<f64>>,
    acc: Vec<f64>,
    segments: usize,
    pending: Vec<f64>,
    samples: usize,
}

impl std::fmt::Debug for WelchStream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WelchStream")
            .field("fs_hz", &self.fs_hz)
            .field("segment_len", &self.window.len())
            .field("segments", &self.segments)
            .finish()
    }
}

impl WelchStream {
    /// An empty average of segments of `segment_len` samples at `fs_hz`.
    pub fn new(fs_hz: f64, segment_len: usize) -> Result<Self> {
        if segment_len < 8 {
            return Err(Error::invalid("psd segment length", ">= 8 samples", segment_len));
        }
        if !(fs_hz.is_finite() && fs_hz > 0.0) {
            return Err(Error::invalid("sample rate (Hz)", "> 0", fs_hz));
        }
        let n = segment_len;
        let window = hann(n);
        let fft = super::fft::forward_fft(n);
        Ok(Self {
            fs_hz,
            window,
            input: fft.make_input_vec(),
            spectrum: fft.make_output_vec(),
            scratch: fft.make_scratch_vec(),
            fft,
            acc: vec![0.0; n / 2 + 1],
            segments: 0,
            pending: Vec::with_capacity(n),
            samples: 0,
        })
    }

    /// One sample.
    #[inline]
    pub fn push(&mut self, v: f64) {
        self.pending.push(v);
        self.samples += 1;
        if self.pending.len() == self.window.len() {
            self.add_segment();
        }
    }

    fn add_segment(&mut self) {
        let n = self.window.len();
        let seg = &self.pending[..n];
        let mean = seg.iter().sum::<f64>() / n as f64;
        for ((dst, &v), &w) in self.input.iter_mut().zip(seg).zip(&self.window) {
            *dst = (v - mean) * w;
        }
        // The lengths are the plan's own: the transform cannot fail.
        if self.fft.process_with_scratch(&mut self.input, &mut self.spectrum, &mut self.scratch).is_ok() {
            for (a, c) in self.acc.iter_mut().zip(&self.spectrum) {
                *a += c.norm_sqr();
            }
            self.segments += 1;
        }
        self.pending.drain(..n / 2);
    }

    /// The average over the full segments pushed.
    pub fn finish(self) -> Result<Psd> {
        let n = self.window.len();
        if self.segments == 0 {
            return Err(Error::invalid(
                "psd segment length",
                format!("<= the signal's length ({} samples)", self.samples),
                n,
            ));
        }
        let last = n / 2;
        let scale = density_scales(&self.window, self.fs_hz, self.segments);
        let density = self.acc.iter().enumerate().map(|(k, &p)| p * scale(k)).collect();
        let freq_hz = (0..=last).map(|k| k as f64 * self.fs_hz / n as f64).collect();
        Ok(Psd { freq_hz, density })
    }
}

/// The periodic Hann window of `n` samples.
pub(super) fn hann(n: usize) -> Vec<f64> {
    (0..n).map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos()).collect()
}

/// What turns the sum over `segments` segments of |X_k|² (windowed by `window`, at `fs_hz`) into
/// the one-sided density, bin by bin: every bin doubled but DC and (for an even length) Nyquist.
pub(super) fn density_scales(window: &[f64], fs_hz: f64, segments: usize) -> impl Fn(usize) -> f64 {
    let n = window.len();
    let u: f64 = window.iter().map(|w| w * w).sum();
    let scale = 1.0 / (fs_hz * u * segments as f64);
    move |k| if k == 0 || (n.is_multiple_of(2) && k == n / 2) { scale } else { 2.0 * scale }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    #[test]
    fn white_noise_has_a_flat_density_of_two_sigma_squared_over_fs() {
        let (fs, sigma) = (200.0, 0.7);
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(3);
        let normal = Normal::new(0.0, sigma).unwrap();
        let x: Vec<f64> = (0..(1 << 18)).map(|_| normal.sample(&mut rng)).collect();
        let p = welch_psd(&x, fs, 1024).unwrap();
        let expected = 2.0 * sigma * sigma / fs;
        let inner = &p.density[5..p.density.len() - 5];
        let mean = inner.iter().sum::<f64>() / inner.len() as f64;
        assert!((mean / expected - 1.0).abs() < 0.01, "{mean} vs {expected}");
        // 511 segments with 50 % Hann overlap: each bin scatters by ≈ 1/√(0.9·511) ≈ 5 %.
        let worst = inner.iter().map(|d| (d / expected - 1.0).abs()).fold(0.0, f64::max);
        assert!(worst < 0.3, "worst bin {worst}");
        let total = p.integrate(|_| 1.0);
        assert!((total / (sigma * sigma) - 1.0).abs() < 0.01);
    }

    #[test]
    fn a_tone_puts_its_mean_square_at_its_frequency() {
        let (fs, f0, a) = (100.0, 12.5, 2.0);
        let x: Vec<f64> =
            (0..8192).map(|i| a * (2.0 * std::f64::consts::PI * f0 * i as f64 / fs).sin()).collect();
        let p = welch_psd(&x, fs, 512).unwrap();
        let k = p.density.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap().0;
        assert!((p.freq_hz[k] - f0).abs() < p.df());
        let near = p.integrate(|f| if (f - f0).abs() < 4.0 * p.df() { 1.0 } else { 0.0 });
        assert!((near / (a * a / 2.0) - 1.0).abs() < 0.01, "{near}");
    }

    #[test]
    fn too_short_a_signal_is_an_error() {
        assert!(welch_psd(&[0.0; 100], 10.0, 256).is_err());
    }
}
