//! The least-squares sine fit.

use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// y(t) ≈ offset + amplitude·sin(2πf·t + phase).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineFit {
    /// Amplitude of the fundamental, unit of y.
    pub amplitude: f64,
    /// Phase, rad, in (−π, π].
    pub phase_rad: f64,
    /// Mean, unit of y.
    pub offset: f64,
}

/// Least-squares fit of a sine of known frequency `freq_hz` to samples (t, y), by the normal
/// equations of [sin, cos, 1]. Fit over whole periods for an unbiased fundamental.
/// Returns `None` with fewer than three samples or a singular fit.
pub fn fit_sine(t: &[f64], y: &[f64], freq_hz: f64) -> Option<SineFit> {
    if t.len() != y.len() || t.len() < 3 {
        return None;
    }
    let w = 2.0 * PI * freq_hz;
    let mut ata = Matrix3::zeros();
    let mut aty = Vector3::zeros();
    for (&ti, &yi) in t.iter().zip(y) {
        let row = Vector3::new((w * ti).sin(), (w * ti).cos(), 1.0);
        ata += row * row.transpose();
        aty += row * yi;
    }
    let p = ata.cholesky()?.solve(&aty);
    Some(SineFit { amplitude: p[0].hypot(p[1]), phase_rad: p[1].atan2(p[0]), offset: p[2] })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn recovers_a_known_amplitude_and_phase_under_a_harmonic() {
        let f = 1.6;
        let t: Vec<f64> = (0..5000).map(|i| i as f64 * 1e-3).collect();
        // 8 whole periods of 1.6 Hz are 5 s; a third harmonic must not bias the fit.
        let y: Vec<f64> = t
            .iter()
            .map(|&t| 0.3 + 0.02 * (2.0 * PI * f * t + 0.7).sin() + 0.005 * (6.0 * PI * f * t).sin())
            .collect();
        let fit = fit_sine(&t, &y, f).unwrap();
        assert_relative_eq!(fit.amplitude, 0.02, max_relative = 1e-3);
        assert_relative_eq!(fit.phase_rad, 0.7, epsilon = 1e-3);
        assert_relative_eq!(fit.offset, 0.3, epsilon = 1e-4);
    }

    #[test]
    fn too_few_samples_give_none() {
        assert!(fit_sine(&[0.0, 1.0], &[1.0, 2.0], 1.0).is_none());
    }
}
