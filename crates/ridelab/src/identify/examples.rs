//! Synthetic measurements made from the paper's parameters with noise, so that a new user can
//! try every kind of identification (`ridelab identify --example KIND`).

use crate::damper::{AnyDamper, Damper, SpencerConfig, SpencerDamper, Stroke};
use crate::error::{Error, Result};
use crate::system::System;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use std::f64::consts::PI;

/// The kinds of identification (an MR damper is `damper` with its model).
pub const KINDS: [&str; 4] = ["fluid", "spring", "cushion", "damper"];
/// The kinds of example data: the identifications' and an MR damper's dyno loops.
pub const EXAMPLES: [&str; 5] = ["fluid", "spring", "cushion", "damper", "mr-spencer"];

/// A synthetic data file: column names (with units) and rows.
#[derive(Debug, Clone, PartialEq)]
pub struct ExampleData {
    /// Column names, units in them.
    pub headers: Vec<&'static str>,
    /// The rows.
    pub rows: Vec<Vec<f64>>,
    /// What was used to make it.
    pub description: String,
}

/// Noise (standard deviation) of the fluid example, Pa.
pub const FLUID_NOISE_PA: f64 = 2.0;
/// Noise of the spring example, N.
pub const SPRING_NOISE_N: f64 = 2.0;
/// Noise of the cushion example, N.
pub const CUSHION_NOISE_N: f64 = 1.0;
/// Noise of the damper example, N.
pub const DAMPER_NOISE_N: f64 = 3.0;
/// Noise of the MR damper example, N.
pub const MR_NOISE_N: f64 = 5.0;

/// A dyno record of `damper`: for each voltage of `voltages`, `cycles` cycles of a 2.5 Hz, 15 mm
/// sine at 1 kHz from rest (the voltage settled), the preload included, with Gaussian noise of
/// standard deviation `noise_n` from `rng`. Columns: time_s (each voltage 10 s after the last),
/// coil_voltage_v, displacement_m, force_n.
pub fn mr_dyno<D: Damper>(
    damper: &D,
    voltages: &[f64],
    cycles: usize,
    noise_n: f64,
    rng: &mut impl rand::Rng,
) -> [Vec<f64>; 4] {
    let noise = Normal::new(0.0, noise_n.max(0.0)).ok();
    let (w, dt, n) = (2.0 * PI * 2.5, 1e-3, 400 * cycles);
    let [mut t, mut u, mut x, mut f] = [vec![], vec![], vec![], vec![]];
    let at = |k: usize| Stroke {
        x_m: 0.015 * (w * k as f64 * dt).sin(),
        v_m_s: 0.015 * w * (w * k as f64 * dt).cos(),
    };
    for (j, &v) in voltages.iter().enumerate() {
        let mut s = damper.initial_state();
        damper.hold(&mut s, v);
        damper.begin_step(&mut s, 1e3);
        for k in 0..n {
            t.push(j as f64 * 10.0 + k as f64 * dt);
            u.push(v);
            x.push(at(k).x_m);
            f.push(damper.force_n(&s, at(k)) + damper.preload_n() + noise.map_or(0.0, |d| d.sample(rng)));
            damper.begin_step(&mut s, dt);
            damper.end_step(&mut s, at(k), at(k + 1), dt);
        }
    }
    [t, u, x, f]
}

/// Makes the example of `kind` from the system's parameters with seeded Gaussian noise.
pub fn make(kind: &str, system: &System, seed: u64) -> Result<ExampleData> {
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(seed);
    let mut noise = |sd: f64| Normal::new(0.0, sd).map(|n| n.sample(&mut rng)).unwrap_or(0.0);
    let fl = &system.er_damper.fluid;
    Ok(match kind {
        "mr-spencer" => {
            let d = match system.damper {
                AnyDamper::MrSpencer(d) => d,
                _ => SpencerDamper::new(&SpencerConfig::default()),
            };
            let [t, u, x, f] = mr_dyno(&d, &[0.0, 0.5, 1.0, 1.5, 2.0], 3, MR_NOISE_N, &mut rng);
            ExampleData {
                headers: vec!["time_s", "coil_voltage_v", "displacement_m", "force_n"],
                rows: (0..t.len()).map(|i| vec![t[i], u[i], x[i], f[i]]).collect(),
                description: format!(
                    "Spencer MR damper (damper.mr_spencer), 0-2 V, 2.5 Hz ±15 mm, 3 cycles each, noise {MR_NOISE_N} N"
                ),
            }
        }
        "fluid" => {
            // Viscometer sweep as in Section 2.1: 0.5 to 5 kV/mm, shear rates up to ~1000 1/s.
            let eta = 0.05; // Pa·s: a particle-laden ER fluid, well above the base oil's 0.0027
            let mut rows = Vec::new();
            for k in 1..=10 {
                let e = 0.5 * k as f64;
                for j in 1..=20 {
                    let g = 50.0 * j as f64;
                    rows.push(vec![e, g, eta * g + fl.yield_stress_pa(e) + noise(FLUID_NOISE_PA)]);
                }
            }
            ExampleData {
                headers: vec!["field_kv_mm", "shear_rate_1_s", "shear_stress_pa"],
                rows,
                description: format!(
                    "τ = {eta}·γ̇ + {}·E^{} Pa, noise {FLUID_NOISE_PA} Pa",
                    fl.alpha_pa, fl.chi
                ),
            }
        }
        "spring" => {
            let k = system.seat.ks_n_m;
            let rows = (0..=25).map(|i| {
                let d = 0.002 * i as f64;
                vec![d, k * d + noise(SPRING_NOISE_N)]
            });
            ExampleData {
                headers: vec!["deflection_m", "force_n"],
                rows: rows.collect(),
                description: format!("F = {k}·d N, noise {SPRING_NOISE_N} N"),
            }
        }
        "cushion" => {
            let (k2, c2) = (system.seat.k2_n_m, system.seat.c2_ns_m);
            let (f, x0, fs) = (2.0, 0.01, 500.0);
            let w = 2.0 * PI * f;
            let rows = (0..(5.0 * fs) as usize).map(|i| {
                let t = i as f64 / fs;
                let x = x0 * (w * t).sin();
                vec![t, x, k2 * x + c2 * x0 * w * (w * t).cos() + noise(CUSHION_NOISE_N)]
            });
            ExampleData {
                headers: vec!["time_s", "displacement_m", "force_n"],
                rows: rows.collect(),
                description: format!("{f} Hz, ±{x0} m; F = {k2}·x + {c2}·ẋ N, noise {CUSHION_NOISE_N} N"),
            }
        }
        "damper" => {
            let d = system.er_damper;
            let (f, x0, fs, per_field) = (1.5, 0.02, 200.0, 4.0);
            let w = 2.0 * PI * f;
            let mut rows = Vec::new();
            for (j, e) in [0.0, 1.0, 2.0, 3.0, 4.0, 5.0].into_iter().enumerate() {
                for i in 0..(per_field * fs) as usize {
                    let t = j as f64 * per_field + i as f64 / fs;
                    let (x, v) = (x0 * (w * t).sin(), x0 * w * (w * t).cos());
                    rows.push(vec![t, e, x, d.force_at_field_n(x, v, e) + noise(DAMPER_NOISE_N)]);
                }
            }
            ExampleData {
                headers: vec!["time_s", "field_kv_mm", "displacement_m", "force_n"],
                rows,
                description: format!(
                    "{f} Hz, ±{x0} m, Eq. 7 with k_e = {}, c_e = {}, noise {DAMPER_NOISE_N} N",
                    d.ke_n_m, d.ce_ns_m
                ),
            }
        }
        _ => {
            return Err(Error::invalid(
                "example kind",
                format!("one of {}", EXAMPLES.join(", ")),
                format!("\"{kind}\""),
            ))
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::identify;

    fn col(d: &ExampleData, name: &str) -> Vec<f64> {
        let j = d.headers.iter().position(|h| *h == name).unwrap();
        d.rows.iter().map(|r| r[j]).collect()
    }

    /// |estimate − truth| within 4 standard errors.
    fn within(id: &identify::Identification, key: &str, truth: f64) {
        let p = id.get(key).unwrap();
        assert!(
            (p.value - truth).abs() < 4.0 * p.stderr.max(1e-12),
            "{key}: {} ± {} vs {truth}",
            p.value,
            p.stderr
        );
    }

    #[test]
    fn synthetic_data_give_back_the_parameters() {
        let s = System::default();
        for seed in [1, 2, 3] {
            let d = make("fluid", &s, seed).unwrap();
            let id = identify::fluid(
                &col(&d, "field_kv_mm"),
                &col(&d, "shear_rate_1_s"),
                &col(&d, "shear_stress_pa"),
            )
            .unwrap();
            within(&id, "fluid.alpha_pa", 35.19);
            within(&id, "fluid.chi", 1.5);
            let d = make("spring", &s, seed).unwrap();
            within(
                &identify::spring(&col(&d, "deflection_m"), &col(&d, "force_n")).unwrap(),
                "seat.ks_n_m",
                6300.0,
            );
            let d = make("cushion", &s, seed).unwrap();
            let id =
                identify::cushion(&col(&d, "time_s"), &col(&d, "displacement_m"), &col(&d, "force_n"), None)
                    .unwrap();
            within(&id, "seat.k2_n_m", 8228.78);
            within(&id, "seat.c2_ns_m", 152.8);
            let d = make("damper", &s, seed).unwrap();
            let id = identify::damper(
                &col(&d, "time_s"),
                &col(&d, "field_kv_mm"),
                &col(&d, "displacement_m"),
                &col(&d, "force_n"),
                &s.er_damper,
            )
            .unwrap();
            within(&id, "damper.ke_n_m", 1114.86);
            within(&id, "damper.ce_ns_m", 1429.84);
            within(&id, "fluid.chi", 1.5);
            within(&id, "fluid.alpha_pa", 35.19);
        }
    }
}
