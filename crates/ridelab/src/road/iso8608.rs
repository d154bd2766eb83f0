//! ISO 8608 road classes A–H, synthesised by a sum of sinusoids with random phases.
//!
//! Convention (stated in the help and the output): displacement PSD in spatial frequency n in
//! **cycles/m**, Gd(n) = Gd(n0)·(n/n0)^−2 with n0 = 0.1 cycles/m and the **geometric-mean**
//! Gd(n0) of each class (A 16, B 64, C 256, D 1024, E 4096, F 16384, G 65536, H 262144 × 10⁻⁶ m³).
//! The sinusoids sit on the FFT grid n_k = k/L of the synthesised length L, inside the band
//! [n_min, n_max] (default 0.011–2.83 cycles/m, the range ISO 8608 classifies over), each with
//! amplitude √(2·Gd(n_k)·Δn) and a uniform random phase; one inverse FFT gives the profile.

use crate::error::{Error, Result};
use rand::rngs::ChaCha8Rng;
use rand::RngExt;
use realfft::num_complex::Complex;

/// Gd(n0) of a class, m³ (geometric mean, n0 = 0.1 cycles/m).
pub fn class_gd_n0(class: char) -> Result<f64> {
    let k = "ABCDEFGH"
        .find(class.to_ascii_uppercase())
        .ok_or_else(|| Error::invalid("ISO 8608 class", "one of A to H", format!("\"{class}\"")))?;
    Ok(16e-6 * 4f64.powi(k as i32))
}

/// Reference spatial frequency n0, cycles/m.
pub const N0_CYCLES_M: f64 = 0.1;

/// Gd(n) = Gd(n0)·(n/n0)^−2, m³.
pub fn gd(gd_n0: f64, n_cycles_m: f64) -> f64 {
    gd_n0 * (n_cycles_m / N0_CYCLES_M).powi(-2)
}

/// A profile of `n` samples at spacing `dx_m` (periodic over n·dx).
pub fn synthesise(
    gd_n0: f64,
    n_min: f64,
    n_max: f64,
    dx_m: f64,
    n: usize,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<f64>> {
    let n_fft = n.max(2).next_power_of_two();
    let length = n_fft as f64 * dx_m;
    let dn = 1.0 / length;
    let ifft = crate::signal::inverse_fft(n_fft);
    let mut spec = ifft.make_input_vec();
    for (k, c) in spec.iter_mut().enumerate() {
        let nk = k as f64 * dn;
        let phase = rng.random_range(0.0..std::f64::consts::TAU);
        if k == 0 || k == n_fft / 2 || nk < n_min || nk > n_max {
            *c = Complex::new(0.0, 0.0);
            continue;
        }
        // z(x) = Σ A_k·cos(2π n_k x + φ_k): the inverse real FFT sums c_k·e^{i2πkj/N} + conj,
        // so c_k = A_k/2·e^{iφ_k}.
        let amp = (2.0 * gd(gd_n0, nk) * dn).sqrt();
        *c = Complex::from_polar(0.5 * amp, phase);
    }
    let mut out = ifft.make_output_vec();
    ifft.process(&mut spec, &mut out).map_err(|e| Error::Numerical(format!("inverse FFT: {e}")))?;
    out.truncate(n);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::gaussian::rng;
    use super::*;
    use crate::signal::welch_psd;

    #[test]
    fn class_levels_are_the_geometric_means() {
        assert_eq!(class_gd_n0('A').unwrap(), 16e-6);
        assert!((class_gd_n0('c').unwrap() - 256e-6).abs() < 1e-15);
        assert!((class_gd_n0('H').unwrap() - 262_144e-6).abs() < 1e-12);
        assert!(class_gd_n0('Z').is_err());
    }

    #[test]
    fn a_class_c_profile_has_its_gd_at_n0() {
        let (dx, n) = (0.05, 1 << 20);
        let g0 = class_gd_n0('C').unwrap();
        let z = synthesise(g0, 0.011, 2.83, dx, n, &mut rng(4, 0)).unwrap();
        // Spatial Welch PSD (samples per metre 1/dx): one-sided density in m²/(cycles/m) = m³.
        let p = welch_psd(&z, 1.0 / dx, 1 << 14).unwrap();
        let band: Vec<usize> =
            (0..p.freq_hz.len()).filter(|&k| p.freq_hz[k] > 0.08 && p.freq_hz[k] < 0.125).collect();
        let ratio: f64 =
            band.iter().map(|&k| p.density[k] / gd(g0, p.freq_hz[k])).sum::<f64>() / band.len() as f64;
        assert!((ratio - 1.0).abs() < 0.1, "PSD / Gd around n0 = {ratio}");
        // And the −2 slope: an octave higher the level is a quarter.
        let at = |n0: f64| {
            let k = (n0 / p.df()).round() as usize;
            (k - 3..=k + 3).map(|k| p.density[k]).sum::<f64>() / 7.0
        };
        let slope = (at(1.0) / at(0.5)).log2();
        assert!((slope + 2.0).abs() < 0.25, "slope {slope}");
    }
}
