//! MR dampers from dyno loops at several held coil voltages: bounded nonlinear least squares of
//! the simulated force against the measured one (argmin's Nelder–Mead on parameters mapped into
//! their bounds), the parameters that enter linearly solved exactly at every step of the search
//! (variable projection).
//!
//! - Spencer's model: k1 and the preload −k1·x0 enter linearly; c0a, c0b, k0, c1a, c1b, αa, αb, γ
//!   and β are searched within [start/5, start·5]. A, n and η stay at the starting set's values:
//!   (A, γ, β, α) → (s·A, γ/s^(n−1), β/s^(n−1), α/s) leaves the force unchanged, so A is not
//!   identifiable beside the others, and held voltages say nothing of the driver's filter.
//! - The tanh model: β and δ are searched; c_a, c_b, k, α_a, α_b and f0 enter linearly. The lag
//!   stays at the starting set's.
//!
//! The model is stepped along each voltage's record as in a ride (velocity from the sine fit of
//! the record's displacement), from rest with the voltage settled.

use super::lsq::fit;
use super::methods::{param, sine_velocity, voltage_groups, FitCurve, Identification};
use crate::damper::{Damper, SpencerConfig, SpencerDamper, Stroke, TanhConfig};
use crate::error::{Error, Result};
use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;
use nalgebra::DMatrix;

/// The most Nelder–Mead iterations of a fit.
const MAX_ITERS: u64 = 4000;

/// The records of a fit: per held voltage, the sample indices, their strokes and time steps.
struct Records {
    groups: Vec<(f64, Vec<usize>)>,
    stroke: Vec<Stroke>,
    dt: Vec<f64>,
    force: Vec<f64>,
}

impl Records {
    fn new(t: &[f64], voltage_v: &[f64], x: &[f64], force: &[f64]) -> Result<Self> {
        let groups = voltage_groups(voltage_v, 2)?;
        let v = sine_velocity(t, x, &groups, "V")?;
        let stroke = x.iter().zip(&v).map(|(&x_m, &v_m_s)| Stroke { x_m, v_m_s }).collect();
        let mut dt = vec![0.0; t.len()];
        for (_, rows) in &groups {
            for w in rows.windows(2) {
                dt[w[0]] = t[w[1]] - t[w[0]];
            }
        }
        Ok(Self { groups, stroke, dt, force: force.to_vec() })
    }

    /// The force of `damper` along every record (preload excluded), N.
    fn simulate<D: Damper>(&self, damper: &D) -> Vec<f64> {
        let mut out = vec![0.0; self.force.len()];
        for (u, rows) in &self.groups {
            let mut s = damper.initial_state();
            damper.hold(&mut s, *u);
            damper.begin_step(&mut s, 1.0e3);
            for (k, &i) in rows.iter().enumerate() {
                out[i] = damper.force_n(&s, self.stroke[i]);
                if let Some(&next) = rows.get(k + 1) {
                    damper.begin_step(&mut s, self.dt[i]);
                    damper.end_step(&mut s, self.stroke[i], self.stroke[next], self.dt[i]);
                }
            }
        }
        out
    }
}

/// A parameter searched within [lo, hi] through p = lo + (hi − lo)·(1 + tanh u)/2.
#[derive(Clone, Copy)]
struct Bounded {
    lo: f64,
    hi: f64,
}

impl Bounded {
    fn around(start: f64) -> Self {
        Self { lo: start / 5.0, hi: start * 5.0 }
    }
    fn value(&self, u: f64) -> f64 {
        self.lo + (self.hi - self.lo) * 0.5 * (1.0 + u.tanh())
    }
    fn unit(&self, p: f64) -> f64 {
        let r = ((p - self.lo) / (self.hi - self.lo)).clamp(1e-9, 1.0 - 1e-9);
        (2.0 * r - 1.0).atanh()
    }
}

/// The sum of squared residuals of the best linear part for the nonlinear parameters `u`.
struct Projected<'a, F: Fn(&[f64]) -> Result<(Vec<f64>, Vec<Vec<f64>>)>> {
    records: &'a Records,
    /// From the nonlinear parameters: the model's force without its linear part, and the
    /// columns of the linear part.
    model: F,
}

impl<F: Fn(&[f64]) -> Result<(Vec<f64>, Vec<Vec<f64>>)>> Projected<'_, F> {
    /// The linear coefficients, the fitted force and the sum of squares.
    fn solve(&self, u: &[f64]) -> Result<(Vec<f64>, Vec<f64>, f64)> {
        let (base, cols) = (self.model)(u)?;
        let y: Vec<f64> = self.records.force.iter().zip(&base).map(|(f, b)| f - b).collect();
        let names: Vec<String> = (0..cols.len()).map(|i| format!("linear parameter {i}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let lf = fit(&cols, &names, "force_n", &y)?;
        let fitted: Vec<f64> = base.iter().zip(&lf.fitted).map(|(b, l)| b + l).collect();
        let ss = fitted.iter().zip(&self.records.force).map(|(a, b)| (a - b).powi(2)).sum();
        Ok((lf.coef, fitted, ss))
    }
}

impl<F: Fn(&[f64]) -> Result<(Vec<f64>, Vec<Vec<f64>>)>> CostFunction for &Projected<'_, F> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        Ok(self.solve(u).map(|(_, _, ss)| ss).unwrap_or(f64::MAX))
    }
}

/// Nelder–Mead from `start` (in the unit coordinates), restarted from its best point with a
/// fresh simplex (steps 0.3, then 0.1, 0.03) while a round still improves the sum of squares by
/// more than 1e-6 of it; each round converges when its simplex's sums of squares agree to
/// 1e-12 N² a sample. Returns the best point and the iterations spent.
fn search<F: Fn(&[f64]) -> Result<(Vec<f64>, Vec<Vec<f64>>)>>(
    p: &Projected<'_, F>,
    start: Vec<f64>,
) -> Result<(Vec<f64>, u64)> {
    use argmin::core::State;
    let (mut best, mut iters) = (start, 0u64);
    let mut cost = (&p).cost(&best).unwrap_or(f64::MAX);
    for step in [0.3, 0.1, 0.03] {
        let mut simplex = vec![best.clone()];
        for i in 0..best.len() {
            let mut v = best.clone();
            v[i] += step;
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(1e-12 * p.records.force.len() as f64)
            .map_err(|e| Error::Numerical(format!("the MR fit could not start: {e}")))?;
        let res = Executor::new(p, solver)
            .configure(|s| s.max_iters(MAX_ITERS))
            .run()
            .map_err(|e| Error::Numerical(format!("the MR fit failed: {e}")))?;
        iters += res.state().get_iter();
        let Some(b) = res.state().get_best_param().cloned() else { break };
        let c = res.state().get_best_cost();
        let improved = c < cost * (1.0 - 1e-6);
        if c < cost {
            (best, cost) = (b, c);
        }
        if !improved {
            break;
        }
    }
    Ok((best, iters))
}

/// Standard errors of `values` from the residuals' Jacobian (forward differences) at the
/// optimum: σ²·(JᵀJ)⁻¹, σ² the residual variance.
fn stderrs(
    values: &[f64],
    residual: impl Fn(&[f64]) -> Result<Vec<f64>>,
    ss: f64,
    n: usize,
) -> Result<Vec<f64>> {
    let r0 = residual(values)?;
    let p = values.len();
    let mut j = DMatrix::<f64>::zeros(n, p);
    for k in 0..p {
        let mut v = values.to_vec();
        let h = 1e-6 * values[k].abs().max(1e-9);
        v[k] += h;
        let r = residual(&v)?;
        for i in 0..n {
            j[(i, k)] = (r[i] - r0[i]) / h;
        }
    }
    let sigma2 = ss / (n.saturating_sub(p)).max(1) as f64;
    let cov = (j.transpose() * &j).try_inverse().ok_or_else(|| {
        Error::Numerical("the MR fit's parameters are not determined by the data (singular Jacobian)".into())
    })?;
    Ok((0..p).map(|k| (sigma2 * cov[(k, k)]).sqrt()).collect())
}

/// The Spencer parameters the fit searches, in the order of their names.
fn searched(c: &mut SpencerConfig) -> [&mut f64; 9] {
    [
        &mut c.c0a_ns_m,
        &mut c.c0b_ns_m_v,
        &mut c.k0_n_m,
        &mut c.c1a_ns_m,
        &mut c.c1b_ns_m_v,
        &mut c.alpha_a_n_m,
        &mut c.alpha_b_n_m_v,
        &mut c.gamma_per_m_n,
        &mut c.beta_per_m_n,
    ]
}

/// Spencer's parameters from dyno loops; `start` is the starting set (and gives A, n, η).
pub fn spencer(
    t: &[f64],
    voltage_v: &[f64],
    x: &[f64],
    force: &[f64],
    start: &SpencerConfig,
) -> Result<Identification> {
    let rec = Records::new(t, voltage_v, x, force)?;
    let names = [
        "c0a_ns_m",
        "c0b_ns_m_v",
        "k0_n_m",
        "c1a_ns_m",
        "c1b_ns_m_v",
        "alpha_a_n_m",
        "alpha_b_n_m_v",
        "gamma_per_m_n",
        "beta_per_m_n",
    ];
    let get = |c: &SpencerConfig| {
        let mut c = *c;
        searched(&mut c).map(|v| *v)
    };
    let bounds: Vec<Bounded> = get(start).iter().map(|v| Bounded::around(*v)).collect();
    let with = |p: &[f64]| {
        let mut c = SpencerConfig { k1_n_m: 0.0, x0_m: 0.0, ..*start };
        searched(&mut c).into_iter().zip(p).for_each(|(field, v)| *field = *v);
        c
    };
    let values = |u: &[f64]| -> Vec<f64> { u.iter().zip(&bounds).map(|(u, b)| b.value(*u)).collect() };
    let x_col: Vec<f64> = rec.stroke.iter().map(|s| s.x_m).collect();
    let problem = Projected {
        records: &rec,
        // k1·x and the preload's constant are the linear part.
        model: |u: &[f64]| {
            Ok((
                rec.simulate(&SpencerDamper::new(&with(&values(u)))),
                vec![x_col.clone(), vec![1.0; x_col.len()]],
            ))
        },
    };
    let (best, iters) = search(&problem, bounds.iter().zip(get(start)).map(|(b, v)| b.unit(v)).collect())?;
    let (lin, fitted, ss) = problem.solve(&best)?;
    let p = values(&best);
    let (k1, preload) = (lin[0], lin[1]);
    let mut all = p.clone();
    all.extend([k1, preload]);
    let n = rec.force.len();
    let residual = |v: &[f64]| -> Result<Vec<f64>> {
        let sim = rec.simulate(&SpencerDamper::new(&with(&v[..9])));
        Ok(sim.iter().zip(&x_col).zip(&rec.force).map(|((s, x), f)| s + v[9] * x + v[10] - f).collect())
    };
    let se = stderrs(&all, residual, ss, n)?;
    let mut params: Vec<_> = names
        .iter()
        .enumerate()
        .map(|(i, k)| param(&format!("damper.mr_spencer.{k}"), p[i], se[i]))
        .collect();
    params.push(param("damper.mr_spencer.k1_n_m", k1, se[9]));
    // x0 = −preload/k1, its error by first-order propagation.
    let x0 = -preload / k1;
    params.push(param("damper.mr_spencer.x0_m", x0, (se[10] / k1).hypot(x0 * se[9] / k1).abs()));
    finish("mr-spencer", &rec, fitted, ss, params, vec![
        format!(
            "A = {}, n = {}, η = {} 1/s kept from the starting set (A trades exactly against γ, β and α; held voltages do not show the driver's filter)",
            start.a_ratio, start.n_exponent, start.eta_per_s
        ),
        "k1 trades against the y-branch's k0·c1/(c0 + c1) at dyno frequencies: their sum and the preload −k1·x0 are what loops determine".into(),
        format!("{iters} Nelder–Mead iterations (at most {MAX_ITERS})"),
    ])
}

/// The tanh model's parameters from dyno loops; `start` gives the starting β, δ, the lag and the
/// voltage range (without one: β 20 s/m, δ 0, no lag, the largest voltage of the data).
pub fn tanh(
    t: &[f64],
    voltage_v: &[f64],
    x: &[f64],
    force: &[f64],
    start: Option<&TanhConfig>,
) -> Result<Identification> {
    let rec = Records::new(t, voltage_v, x, force)?;
    let v_max = voltage_v.iter().copied().fold(0.0, f64::max);
    let generic = TanhConfig {
        ca_ns_m: 0.0,
        cb_ns_m_v: 0.0,
        k_n_m: 0.0,
        alpha_a_n: 0.0,
        alpha_b_n_v: 0.0,
        beta_s_m: 20.0,
        delta_ratio: 0.0,
        f0_n: 0.0,
        lag_s: 0.0,
        voltage_max_v: v_max,
    };
    let start = start.unwrap_or(&generic);
    let bounds = [Bounded::around(start.beta_s_m.max(1e-3)), Bounded { lo: -5.0, hi: 5.0 }];
    let u_of: Vec<f64> = {
        let mut u = vec![0.0; rec.force.len()];
        for (v, rows) in &rec.groups {
            rows.iter().for_each(|&i| u[i] = *v);
        }
        u
    };
    let columns = |beta: f64, delta: f64| {
        let shape: Vec<f64> = rec
            .stroke
            .iter()
            .map(|s| {
                (beta * s.v_m_s
                    + delta
                        * if s.x_m > 0.0 {
                            1.0
                        } else if s.x_m < 0.0 {
                            -1.0
                        } else {
                            0.0
                        })
                .tanh()
            })
            .collect();
        let v: Vec<f64> = rec.stroke.iter().map(|s| s.v_m_s).collect();
        vec![
            v.clone(),
            v.iter().zip(&u_of).map(|(v, u)| v * u).collect(),
            rec.stroke.iter().map(|s| s.x_m).collect(),
            shape.clone(),
            shape.iter().zip(&u_of).map(|(s, u)| s * u).collect(),
            vec![1.0; v.len()],
        ]
    };
    let problem = Projected {
        records: &rec,
        model: |u: &[f64]| {
            Ok((vec![0.0; rec.force.len()], columns(bounds[0].value(u[0]), bounds[1].value(u[1]))))
        },
    };
    let (best, iters) =
        search(&problem, vec![bounds[0].unit(start.beta_s_m.max(1e-3)), bounds[1].unit(start.delta_ratio)])?;
    let (lin, fitted, ss) = problem.solve(&best)?;
    let (beta, delta) = (bounds[0].value(best[0]), bounds[1].value(best[1]));
    let mut all = lin.clone();
    all.extend([beta, delta]);
    let residual = |v: &[f64]| -> Result<Vec<f64>> {
        let cols = columns(v[6], v[7]);
        Ok((0..rec.force.len())
            .map(|i| (0..6).map(|k| v[k] * cols[k][i]).sum::<f64>() - rec.force[i])
            .collect())
    };
    let se = stderrs(&all, residual, ss, rec.force.len())?;
    let keys =
        ["ca_ns_m", "cb_ns_m_v", "k_n_m", "alpha_a_n", "alpha_b_n_v", "f0_n", "beta_s_m", "delta_ratio"];
    let params =
        keys.iter().enumerate().map(|(i, k)| param(&format!("damper.mr_tanh.{k}"), all[i], se[i])).collect();
    finish("mr-tanh", &rec, fitted, ss, params, vec![
        format!(
            "lag_s = {} s and voltage_max_v = {} V kept from the starting set (held voltages do not show the lag)",
            start.lag_s, start.voltage_max_v
        ),
        format!("{iters} Nelder–Mead iterations over β and δ (at most {MAX_ITERS})"),
    ])
}

fn finish(
    kind: &'static str,
    rec: &Records,
    fitted: Vec<f64>,
    ss: f64,
    params: Vec<super::methods::Param>,
    mut notes: Vec<String>,
) -> Result<Identification> {
    let n = rec.force.len() as f64;
    let mean = rec.force.iter().sum::<f64>() / n;
    let tot: f64 = rec.force.iter().map(|f| (f - mean).powi(2)).sum();
    notes.insert(0, format!("r.m.s. residual {:.4} N over {} samples; velocity from the sine fit of each voltage's displacement", (ss / n).sqrt(), rec.force.len()));
    let table = rec
        .groups
        .iter()
        .map(|(u, rows)| {
            let r = (rows.iter().map(|&i| (fitted[i] - rec.force[i]).powi(2)).sum::<f64>()
                / rows.len() as f64)
                .sqrt();
            serde_json::json!({ "coil_voltage_v": u, "samples": rows.len(), "residual_rms_n": r })
        })
        .collect();
    let v: Vec<f64> = rec.stroke.iter().map(|s| s.v_m_s).collect();
    let id = Identification {
        kind,
        params,
        r2: 1.0 - ss / tot,
        notes,
        table,
        curves: vec![FitCurve { label: "force".into(), x: v, measured: rec.force.clone(), fitted }],
        x_label: "piston velocity (m/s)".into(),
        y_label: "damper force (N)".into(),
    };
    super::methods::checked(id)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn dyno<D: Damper>(
        damper: &D,
        voltages: &[f64],
        cycles: usize,
        sigma_n: f64,
        seed: u64,
    ) -> [Vec<f64>; 4] {
        super::super::examples::mr_dyno(
            damper,
            voltages,
            cycles,
            sigma_n,
            &mut rand::rngs::ChaCha8Rng::seed_from_u64(seed),
        )
    }

    #[test]
    fn the_tanh_model_is_found_again_from_noisy_loops() {
        let truth: TanhConfig = toml::from_str(include_str!("../../tests/data/mr_tanh_test.toml")).unwrap();
        let d = crate::damper::TanhDamper::new(&TanhConfig { lag_s: 0.0, ..truth });
        let [t, u, x, f] = dyno(&d, &[0.0, 0.5, 1.0, 1.5, 2.0], 3, 3.0, 7);
        let start = TanhConfig { beta_s_m: 20.0, delta_ratio: 0.0, ..truth };
        let id = tanh(&t, &u, &x, &f, Some(&start)).unwrap();
        for (key, want) in [
            ("ca_ns_m", 800.0),
            ("cb_ns_m_v", 1500.0),
            ("k_n_m", 500.0),
            ("alpha_a_n", 100.0),
            ("alpha_b_n_v", 400.0),
            ("f0_n", -15.0),
            ("beta_s_m", 40.0),
            ("delta_ratio", 0.3),
        ] {
            let p = id.get(&format!("damper.mr_tanh.{key}")).unwrap();
            assert!(
                (p.value - want).abs() < 4.0 * p.stderr + 1e-3 * want.abs(),
                "{key}: {} ± {} vs {want}",
                p.value,
                p.stderr
            );
        }
    }

    #[test]
    fn spencers_model_is_found_again_from_noisy_loops() {
        let truth = SpencerConfig::default();
        let [t, u, x, f] = dyno(&SpencerDamper::new(&truth), &[0.0, 0.5, 1.0, 1.5, 2.0], 3, 5.0, 11);
        let k = [1.3, 0.8, 1.2, 0.85, 1.25, 0.8, 1.2, 0.8, 1.25];
        let start = SpencerConfig {
            c0a_ns_m: truth.c0a_ns_m * k[0],
            c0b_ns_m_v: truth.c0b_ns_m_v * k[1],
            k0_n_m: truth.k0_n_m * k[2],
            c1a_ns_m: truth.c1a_ns_m * k[3],
            c1b_ns_m_v: truth.c1b_ns_m_v * k[4],
            alpha_a_n_m: truth.alpha_a_n_m * k[5],
            alpha_b_n_m_v: truth.alpha_b_n_m_v * k[6],
            gamma_per_m_n: truth.gamma_per_m_n * k[7],
            beta_per_m_n: truth.beta_per_m_n * k[8],
            k1_n_m: 500.0,
            x0_m: 0.0,
            ..truth
        };
        let id = spencer(&t, &u, &x, &f, &start).unwrap();
        let rms: f64 = id.table.iter().map(|r| r["residual_rms_n"].as_f64().unwrap()).fold(0.0, f64::max);
        // The fit reaches the noise: every voltage's residual within 10 % of the 5 N added.
        assert!(rms < 1.1 * 5.0, "residual {rms} N against 5 N of noise: {:?}", id.notes);
        // The parameters the loops determine come back within 3 % (k0, c1 and k1 trade against
        // each other at dyno frequencies: not asserted).
        for (key, want) in [
            ("c0a_ns_m", truth.c0a_ns_m),
            ("c0b_ns_m_v", truth.c0b_ns_m_v),
            ("alpha_a_n_m", truth.alpha_a_n_m),
            ("alpha_b_n_m_v", truth.alpha_b_n_m_v),
            ("gamma_per_m_n", truth.gamma_per_m_n),
            ("beta_per_m_n", truth.beta_per_m_n),
        ] {
            let p = id.get(&format!("damper.mr_spencer.{key}")).unwrap();
            assert!((p.value / want - 1.0).abs() < 0.03, "{key}: {} ± {} vs {want}", p.value, p.stderr);
        }
        let preload = -id.get("damper.mr_spencer.k1_n_m").unwrap().value
            * id.get("damper.mr_spencer.x0_m").unwrap().value;
        assert!((preload / (-truth.k1_n_m * truth.x0_m) - 1.0).abs() < 0.05, "preload {preload} N");
    }
}
