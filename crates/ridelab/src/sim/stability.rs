//! The stability limit of RK4: the largest step for which no decaying mode of the linear part
//! grows, and the check that rejects a larger step with that limit in the message.

use crate::error::{Error, Result};
use nalgebra::Complex;

/// |R(z)| of RK4, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24: the step multiplies a mode by R(λ·dt).
pub fn rk4_amplification(z: Complex<f64>) -> f64 {
    let one = Complex::new(1.0, 0.0);
    (one + z * (one + z * (one / 2.0 + z * (one / 6.0 + z / 24.0)))).norm()
}

/// The largest step for which RK4 keeps every mode with Re λ < 0 from growing, s
/// (∞ when there is no such mode). Found along each eigenvalue's ray by a scan and a bisection.
pub fn max_stable_step(eigenvalues: &[Complex<f64>]) -> f64 {
    let mut h_max = f64::INFINITY;
    for &lambda in eigenvalues {
        if lambda.re >= 0.0 || lambda.norm() == 0.0 {
            continue;
        }
        let grows = |h: f64| rk4_amplification(lambda * h) > 1.0 + 1e-12;
        // The RK4 region lies within |z| < 3: scan (0, 3/|λ|] for the first growth.
        let top = 3.0 / lambda.norm();
        let n = 3000;
        let mut lo = 0.0;
        let mut hi = None;
        for i in 1..=n {
            let h = top * i as f64 / n as f64;
            if grows(h) {
                hi = Some(h);
                break;
            }
            lo = h;
        }
        let Some(mut hi) = hi else { continue };
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if grows(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        h_max = h_max.min(lo);
    }
    h_max
}

/// Rejects a step `dt_s` that is not positive and finite, or too large for RK4 on the
/// eigenvalues of the `model`'s linear part.
pub fn check_step(model: &str, dt_s: f64, eigenvalues: &[Complex<f64>]) -> Result<()> {
    if !dt_s.is_finite() || dt_s <= 0.0 {
        return Err(Error::invalid("sim.dt_s", "> 0", dt_s));
    }
    let h_max = max_stable_step(eigenvalues);
    if dt_s > h_max {
        let fastest = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
        return Err(Error::UnstableStep {
            model: model.to_string(),
            dt_s,
            max_dt_s: h_max,
            fastest_rad_s: fastest,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn stability_limit_of_a_real_mode_is_2_785() {
        // Textbook: RK4 is stable on the negative real axis down to z ≈ −2.7853.
        let h = max_stable_step(&[Complex::new(-10.0, 0.0)]);
        assert_relative_eq!(h * 10.0, 2.785_293_563, max_relative = 1e-6);
        // And on the imaginary axis the bound is 2√2 (approached from the left half-plane).
        let h = max_stable_step(&[Complex::new(-1e-9, 100.0)]);
        assert_relative_eq!(h * 100.0, 2.0 * 2f64.sqrt(), max_relative = 1e-4);
    }

    #[test]
    fn an_unstable_step_is_rejected_with_the_largest_stable_step() {
        let e = check_step("seat", 0.5, &[Complex::new(-10.0, 0.0)]).unwrap_err().to_string();
        assert!(e.contains("largest stable RK4 step is 2.785e-1 s"), "{e}");
        assert!(check_step("seat", 0.2, &[Complex::new(-10.0, 0.0)]).is_ok());
        assert!(check_step("seat", -1.0, &[]).is_err());
        assert!(check_step("seat", f64::NAN, &[]).is_err());
    }
}
