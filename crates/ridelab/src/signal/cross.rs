//! Welch's cross-spectral estimate of a frequency response from a measured input and output:
//! the H1 estimator G_xy/G_xx and the ordinary coherence γ² = |G_xy|²/(G_xx·G_yy) (Bendat &
//! Piersol, *Random Data*, 4th ed., 2010, §9.2), Hann window, 50 % overlap, mean removed per
//! segment, as [`welch_psd`](super::welch_psd).

use crate::error::{Error, Result};
use realfft::num_complex::Complex;

/// The averaged one-sided spectra of an input `x` and an output `y`.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectra {
    /// Bin frequencies, Hz, from 0 to the Nyquist frequency.
    pub freq_hz: Vec<f64>,
    /// G_xx, the input's density, (unit of x)²/Hz.
    pub gxx: Vec<f64>,
    /// G_yy, the output's density, (unit of y)²/Hz.
    pub gyy: Vec<f64>,
    /// G_xy, the cross density (conj(X)·Y), (unit of x)·(unit of y)/Hz.
    pub gxy: Vec<Complex<f64>>,
    /// n_d, the number of segments averaged.
    pub segments: usize,
}

impl CrossSpectra {
    /// The spectra of `x` and `y` (equal lengths) sampled at `fs_hz`, in segments of
    /// `segment_len` samples; at least one full segment.
    pub fn estimate(x: &[f64], y: &[f64], fs_hz: f64, segment_len: usize) -> Result<Self> {
        if x.len() != y.len() {
            return Err(Error::invalid("cross spectra", "input and output of one length", y.len()));
        }
        if segment_len < 8 || segment_len > x.len() {
            return Err(Error::invalid(
                "cross-spectrum segment length (samples)",
                format!("8 to the record's {} samples", x.len()),
                segment_len,
            ));
        }
        if !(fs_hz.is_finite() && fs_hz > 0.0) {
            return Err(Error::invalid("sample rate (Hz)", "> 0", fs_hz));
        }
        let n = segment_len;
        let window = super::welch::hann(n);
        let fft = super::fft::forward_fft(n);
        let (mut input, mut scratch) = (fft.make_input_vec(), fft.make_scratch_vec());
        let (mut sx, mut sy) = (fft.make_output_vec(), fft.make_output_vec());
        let bins = n / 2 + 1;
        let (mut gxx, mut gyy, mut gxy) =
            (vec![0.0; bins], vec![0.0; bins], vec![Complex::new(0.0, 0.0); bins]);
        let mut transform = |seg: &[f64], out: &mut Vec<Complex<f64>>| {
            let mean = seg.iter().sum::<f64>() / n as f64;
            for ((dst, &v), &w) in input.iter_mut().zip(seg).zip(&window) {
                *dst = (v - mean) * w;
            }
            // The lengths are the plan's own: the transform cannot fail.
            fft.process_with_scratch(&mut input, out, &mut scratch).is_ok()
        };
        let mut segments = 0;
        let mut start = 0;
        while start + n <= x.len() {
            if transform(&x[start..start + n], &mut sx) && transform(&y[start..start + n], &mut sy) {
                for k in 0..bins {
                    gxx[k] += sx[k].norm_sqr();
                    gyy[k] += sy[k].norm_sqr();
                    gxy[k] += sx[k].conj() * sy[k];
                }
                segments += 1;
            }
            start += n / 2;
        }
        let scale = super::welch::density_scales(&window, fs_hz, segments);
        for k in 0..bins {
            let s = scale(k);
            gxx[k] *= s;
            gyy[k] *= s;
            gxy[k] *= s;
        }
        let freq_hz = (0..bins).map(|k| k as f64 * fs_hz / n as f64).collect();
        Ok(Self { freq_hz, gxx, gyy, gxy, segments })
    }

    /// H1 = G_xy/G_xx at each bin (0 where the input has no power).
    pub fn h1(&self) -> Vec<Complex<f64>> {
        self.gxx
            .iter()
            .zip(&self.gxy)
            .map(|(&g, &c)| if g > 0.0 { c / g } else { Complex::new(0.0, 0.0) })
            .collect()
    }

    /// γ² = |G_xy|²/(G_xx·G_yy) at each bin, in [0, 1] (0 where either has no power).
    pub fn coherence(&self) -> Vec<f64> {
        (0..self.gxx.len())
            .map(|k| {
                let d = self.gxx[k] * self.gyy[k];
                if d > 0.0 {
                    (self.gxy[k].norm_sqr() / d).min(1.0)
                } else {
                    0.0
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal};

    /// A first-order low-pass y' = (x − y)/τ driven by white noise, integrated exactly on the
    /// samples' grid: its discrete FRF is known in closed form, independent of the estimator.
    #[test]
    fn h1_equals_a_known_frf_and_coherence_falls_as_output_noise_is_added() {
        let (fs, n_samples, seg) = (200.0, 200_000, 1000);
        let a = (-1.0f64 / (fs * 0.05)).exp(); // y[k] = a·y[k−1] + (1 − a)·x[k]
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(7);
        let unit = Normal::new(0.0, 1.0).unwrap();
        let x: Vec<f64> = (0..n_samples).map(|_| unit.sample(&mut rng)).collect();
        let mut y = vec![0.0; n_samples];
        for k in 1..n_samples {
            y[k] = a * y[k - 1] + (1.0 - a) * x[k];
        }
        let s = CrossSpectra::estimate(&x, &y, fs, seg).unwrap();
        let (h, g) = (s.h1(), s.coherence());
        for k in (5..seg / 2).step_by(25) {
            let z = Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * s.freq_hz[k] / fs);
            let exact = (1.0 - a) / (1.0 - a * z);
            // The estimate's standard error is |H|·sqrt((1 − γ²)/(2 n_d γ²)); γ² ≈ 1 here.
            assert!((h[k] - exact).norm() < 2e-3 * exact.norm(), "bin {k}: {} vs {}", h[k], exact);
            // Without noise γ² = 1 but for the window's leakage over the system's memory
            // (τ = 0.05 s against 5 s segments): ≈ 1e-3 at the lowest bins.
            assert!(g[k] > 0.998, "bin {k}: γ² = {}", g[k]);
        }
        // Uncorrelated output noise of density N: γ² = |H|²G_xx/(|H|²G_xx + N).
        let sigma = 0.1;
        let noisy: Vec<f64> = y.iter().map(|v| v + sigma * unit.sample(&mut rng)).collect();
        let s = CrossSpectra::estimate(&x, &noisy, fs, seg).unwrap();
        let g = s.coherence();
        let (gxx, noise) = (2.0 / fs, sigma * sigma * 2.0 / fs);
        for k in (5..seg / 2).step_by(25) {
            let z = Complex::from_polar(1.0, -2.0 * std::f64::consts::PI * s.freq_hz[k] / fs);
            let h2 = ((1.0 - a) / (1.0 - a * z)).norm_sqr();
            let expected = h2 * gxx / (h2 * gxx + noise);
            // Coherence's own bias and scatter over n_d = 399 segments are ≈ 0.01–0.05.
            assert!(
                (g[k] - expected).abs() < 0.05 + 0.1 * (1.0 - expected),
                "bin {k}: {} vs {expected}",
                g[k]
            );
        }
        assert!(CrossSpectra::estimate(&x, &y[1..], fs, seg).is_err());
        assert!(CrossSpectra::estimate(&x[..500], &y[..500], fs, seg).is_err());
    }
}
