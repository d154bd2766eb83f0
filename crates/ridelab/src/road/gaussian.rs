//! The paper's homogeneous Gaussian road: an Ornstein–Uhlenbeck process in time,
//! dq/dt = −β·q + w, β = αV, noise intensity 2βσ², stationary variance σ².

use rand::rngs::ChaCha8Rng;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use std::f64::consts::PI;

/// Samples of the stationary process at step `dt_s`: the exact discretisation
/// `q[k+1] = e^{−β·dt}·q[k] + σ·√(1 − e^{−2β·dt})·N(0, 1)`, started from the stationary law.
pub fn sample(
    roughness_1_m: f64,
    variance_m2: f64,
    speed_m_s: f64,
    dt_s: f64,
    n: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<f64> {
    let beta = roughness_1_m * speed_m_s;
    let phi = (-beta * dt_s).exp();
    let sigma = variance_m2.sqrt();
    let kick = sigma * (1.0 - phi * phi).sqrt();
    let z0: f64 = StandardNormal.sample(rng);
    let mut q = sigma * z0;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        out.push(q);
        let w: f64 = StandardNormal.sample(rng);
        q = phi * q + kick * w;
    }
    out
}

/// The one-sided temporal PSD of the process, m²/Hz: G(f) = 4σ²β/(β² + (2πf)²).
pub fn psd(roughness_1_m: f64, variance_m2: f64, speed_m_s: f64, freq_hz: f64) -> f64 {
    let beta = roughness_1_m * speed_m_s;
    4.0 * variance_m2 * beta / (beta * beta + (2.0 * PI * freq_hz).powi(2))
}

/// A generator for stream `stream` of a run seeded with `seed` (parallel runs get their own).
pub fn rng(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(stream);
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::welch_psd;

    #[test]
    fn stationary_variance_is_sigma_squared_at_any_step() {
        // Var of the sample variance of an OU record of length T ≈ 2σ⁴/(βT): 5 standard errors.
        for dt in [1e-3, 0.05, 0.4] {
            let (alpha, var, v) = (0.15, 9e-6, 20.0);
            let n = (20_000.0 / dt) as usize;
            let x = sample(alpha, var, v, dt, n.min(4_000_000), &mut rng(5, 0));
            let t = x.len() as f64 * dt;
            let mean = x.iter().sum::<f64>() / x.len() as f64;
            let s2 = x.iter().map(|q| (q - mean).powi(2)).sum::<f64>() / (x.len() - 1) as f64;
            let rel_se = (2.0 / (alpha * v * t)).sqrt().max((2.0 / x.len() as f64).sqrt());
            assert!((s2 / var - 1.0).abs() < 5.0 * rel_se, "dt {dt}: {s2} vs {var} (±{})", 5.0 * rel_se);
        }
    }

    #[test]
    fn spectrum_matches_the_analytic_psd() {
        let (alpha, var, v, dt) = (0.45, 300e-6, 7.0, 0.01);
        let x = sample(alpha, var, v, dt, 1 << 20, &mut rng(9, 0));
        let p = welch_psd(&x, 1.0 / dt, 2048).unwrap();
        // Average the estimate over bands of 20 bins (≈ 1000 segments × 20: ±1 % noise) where the
        // spectrum is well above the leakage floor.
        for start in [4usize, 40, 200] {
            let (mut est, mut exact) = (0.0, 0.0);
            for k in start..start + 20 {
                est += p.density[k];
                exact += psd(alpha, var, v, p.freq_hz[k]);
            }
            assert!((est / exact - 1.0).abs() < 0.05, "bins {start}..: {est} vs {exact}");
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_road() {
        let a = sample(0.15, 9e-6, 20.0, 1e-3, 1000, &mut rng(1, 0));
        let b = sample(0.15, 9e-6, 20.0, 1e-3, 1000, &mut rng(1, 0));
        let c = sample(0.15, 9e-6, 20.0, 1e-3, 1000, &mut rng(1, 1));
        assert_eq!(a, b);
        assert_ne!(a, c);
    }
}
