//! Drift-free integration of a measured acceleration to velocity and displacement, and the
//! zero-phase high-pass that goes with it, both in the frequency domain.
//!
//! The record (mean removed) is zero-padded to at least twice its length, transformed, and
//! each bin of frequency f is multiplied by the real gain
//! G(f) = (f/f_c)⁴ / (1 + (f/f_c)⁴): the squared magnitude of a second-order Butterworth
//! high-pass at the corner f_c, which is what running that filter forwards and backwards
//! (`filtfilt`) applies, with no phase. Velocity is A·G/(j2πf) and displacement −A·G/(2πf)²; the
//! DC bin is zero. The same [`highpass`] applied to any other signal (the predicted seat
//! acceleration) puts it in the same band. Integration's 1/f² amplifies what is near the corner;
//! G falls as f⁴ below it, so the displacement's gain G/(2πf)² stays bounded and low-frequency
//! noise and offsets do not drift. Above 3·f_c, G is within 1.3 % of 1.

use crate::error::{Error, Result};
use realfft::num_complex::Complex;

/// Velocity, m/s, and displacement, m, of an acceleration record, m/s², all in one band.
#[derive(Debug, Clone, PartialEq)]
pub struct Integrated {
    /// The acceleration high-passed, m/s².
    pub accel_m_s2: Vec<f64>,
    /// Its velocity, m/s.
    pub velocity_m_s: Vec<f64>,
    /// Its displacement, m.
    pub displacement_m: Vec<f64>,
}

/// G(f) of the module's doc.
pub fn highpass_gain(freq_hz: f64, corner_hz: f64) -> f64 {
    let r4 = (freq_hz / corner_hz).powi(4);
    r4 / (1.0 + r4)
}

/// `x` sampled at `fs_hz` through the zero-phase high-pass at `corner_hz`.
pub fn highpass(x: &[f64], fs_hz: f64, corner_hz: f64) -> Result<Vec<f64>> {
    Ok(filtered(x, fs_hz, corner_hz, &[Complex::new(1.0, 0.0)])?.remove(0))
}

/// The acceleration `accel_m_s2` sampled at `fs_hz` integrated once and twice, drift-free
/// through the zero-phase high-pass at `corner_hz`.
pub fn integrate_twice(accel_m_s2: &[f64], fs_hz: f64, corner_hz: f64) -> Result<Integrated> {
    // Orders of j2πf: 0 (acceleration), −1 (velocity), −2 (displacement).
    let mut out = filtered(
        accel_m_s2,
        fs_hz,
        corner_hz,
        &[Complex::new(1.0, 0.0), Complex::new(0.0, -1.0), Complex::new(-1.0, 0.0)],
    )?;
    let displacement_m = out.pop().unwrap_or_default();
    let velocity_m_s = out.pop().unwrap_or_default();
    let accel_m_s2 = out.pop().unwrap_or_default();
    Ok(Integrated { accel_m_s2, velocity_m_s, displacement_m })
}

/// `x` through G(f)·c_k/(2πf)^k for each `factors[k]` = c_k (k = 0, 1, 2, …).
fn filtered(x: &[f64], fs_hz: f64, corner_hz: f64, factors: &[Complex<f64>]) -> Result<Vec<Vec<f64>>> {
    if !(fs_hz.is_finite() && fs_hz > 0.0) {
        return Err(Error::invalid("sample rate (Hz)", "> 0", fs_hz));
    }
    if !(corner_hz.is_finite() && corner_hz > 0.0 && corner_hz < fs_hz / 2.0) {
        return Err(Error::invalid(
            "high-pass corner (Hz)",
            format!("> 0 and below the Nyquist frequency {}", fs_hz / 2.0),
            corner_hz,
        ));
    }
    if x.len() < 2 {
        return Err(Error::invalid("record (samples)", ">= 2", x.len()));
    }
    let n = (2 * x.len()).next_multiple_of(2);
    let (forward, inverse) = (super::fft::forward_fft(n), super::fft::inverse_fft(n));
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut input = forward.make_input_vec();
    for (d, &v) in input.iter_mut().zip(x) {
        *d = v - mean;
    }
    let mut spectrum = forward.make_output_vec();
    forward.process(&mut input, &mut spectrum).map_err(|e| Error::Numerical(e.to_string()))?;
    let df = fs_hz / n as f64;
    let mut outputs = Vec::with_capacity(factors.len());
    for (order, &c) in factors.iter().enumerate() {
        let mut s: Vec<Complex<f64>> = spectrum
            .iter()
            .enumerate()
            .map(|(k, &a)| {
                if k == 0 {
                    return Complex::new(0.0, 0.0);
                }
                let f = k as f64 * df;
                a * c * highpass_gain(f, corner_hz) / (2.0 * std::f64::consts::PI * f).powi(order as i32)
            })
            .collect();
        // A real signal's Nyquist bin is real.
        if let Some(last) = s.last_mut() {
            last.im = 0.0;
        }
        let mut time = inverse.make_output_vec();
        inverse.process(&mut s, &mut time).map_err(|e| Error::Numerical(e.to_string()))?;
        outputs.push(time[..x.len()].iter().map(|v| v / n as f64).collect());
    }
    Ok(outputs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_sum_of_sines_is_integrated_to_its_displacement_above_the_corner() {
        // Three sines on an offset and a slow drift (a sensor's), 60 s at 500 Hz.
        let (fs, fc) = (500.0, 0.3);
        let parts = [(0.010, 1.2, 0.3), (0.004, 3.1, 1.0), (0.001, 8.0, 2.0)]; // m, Hz, rad
        let t: Vec<f64> = (0..30_000).map(|i| i as f64 / fs).collect();
        let q = |t: f64| parts.iter().map(|&(a, f, p)| a * (2.0 * PI * f * t + p).sin()).sum::<f64>();
        let v = |t: f64| {
            parts.iter().map(|&(a, f, p)| a * 2.0 * PI * f * (2.0 * PI * f * t + p).cos()).sum::<f64>()
        };
        let acc: Vec<f64> = t
            .iter()
            .map(|&t| {
                let a: f64 = parts
                    .iter()
                    .map(|&(a, f, p)| -a * (2.0 * PI * f).powi(2) * (2.0 * PI * f * t + p).sin())
                    .sum();
                a + 0.05 + 0.002 * t
            })
            .collect();
        let r = integrate_twice(&acc, fs, fc).unwrap();
        // Away from the record's ends (5 s each), within 2 % of the largest amplitude (the 1.2 Hz
        // sine is attenuated by G = 0.996) and no drift.
        let interior = 2500..27_500;
        let (mut dq, mut dv) = (0.0f64, 0.0f64);
        for i in interior {
            dq = dq.max((r.displacement_m[i] - q(t[i])).abs());
            dv = dv.max((r.velocity_m_s[i] - v(t[i])).abs());
        }
        assert!(dq < 2e-2 * 0.010, "displacement error {dq} m");
        assert!(dv < 2e-2 * 0.010 * 2.0 * PI * 1.2, "velocity error {dv} m/s");
        assert!(highpass_gain(3.0 * fc, fc) > 0.987 && highpass_gain(fc, fc) == 0.5);
        assert!(integrate_twice(&acc, fs, 300.0).is_err(), "a corner above Nyquist");
    }
}
