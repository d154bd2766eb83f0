//! Scenario keys fitted to a measured seat test (`ridelab fit`): bounded Levenberg–Marquardt
//! (the `levenberg-marquardt` crate, MINPACK's algorithm) on the residuals of
//! [`Objective::Transmissibility`] or [`Objective::Time`].
//!
//! - **Bounds** by the transform p = lo + (hi − lo)·(1 + sin θ)/2 (as MINUIT does): θ is free,
//!   p never leaves [lo, hi]. The Jacobian is by forward differences in θ, its columns on the
//!   thread pool: p + 1 replays of the test per iteration.
//! - **Standard errors** from the Jacobian in the keys' own units at the optimum (central
//!   differences), cov = s²·(JᵀJ)⁻¹ with s² the residual variance (the weights' overall scale
//!   does not matter); for the time objective the residuals are correlated over the band's
//!   correlation length L (from their autocorrelation, summed to its first zero), so cov is
//!   multiplied by L (n_eff = n/L degrees of freedom).
//! - **Identifiability**: the singular values of J with unit columns; a direction whose singular
//!   value is below 1e-3 of the largest cannot be told from the data (two keys that act only as
//!   their sum, such as `seat.ks_n_m` and `damper.ke_n_m`): its keys are flagged and their errors
//!   are not finite. A key within 0.1 % of the range from a bound is flagged at its bound.
//! - **Starts**: the scenario's values, then `starts` more from a seeded Latin hypercube within
//!   the bounds; the best is kept.

use super::compare::window;
use super::measured::{driven_floor, DrivenFloor, MeasuredTest};
use super::predict::predict;
use crate::control::ControllerKind;
use crate::error::{Error, Num, Result};
use crate::scenario::sections::ValidationConfig;
use crate::scenario::Scenario;
use crate::signal::{highpass, CrossSpectra};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use lm_nalgebra::storage::Owned;
use lm_nalgebra::{DMatrix as LmMatrix, DVector as LmVector, Dyn};
use nalgebra::DMatrix;
use rand::seq::SliceRandom;
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;
use realfft::num_complex::Complex;
use serde::Serialize;

/// What the residuals compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Objective {
    /// The complex H1 at every other scored bin (independent bins), each weighted by the
    /// inverse variance of the estimate, n_d·γ²/((1 − γ²)·|H|²).
    Transmissibility,
    /// The cushion acceleration in the band, sample by sample after the settling.
    Time,
}

impl std::str::FromStr for Objective {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "transmissibility" => Ok(Self::Transmissibility),
            "time" => Ok(Self::Time),
            other => Err(Error::invalid("objective", "transmissibility or time", format!("\"{other}\""))),
        }
    }
}

/// A key to fit and its bounds (`--fit KEY=LO:HI`; the application layer checks it as a design
/// search's `--vary`).
#[derive(Debug, Clone, PartialEq)]
pub struct FitKey {
    /// A numeric scenario key.
    pub key: String,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// How the fit runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitConfig {
    /// The residuals.
    pub objective: Objective,
    /// Starts beyond the scenario's values, from a Latin hypercube.
    pub starts: usize,
    /// The hypercube's seed.
    pub seed: u64,
}

/// One fitted key.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FittedKey {
    /// The key.
    pub key: String,
    /// Its fitted value.
    pub value: f64,
    /// Its standard error (not finite where it is not identifiable).
    pub stderr: f64,
    /// The scenario's value, the first start.
    pub start: f64,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// Within 0.1 % of the range from a bound.
    pub at_bound: bool,
    /// In a direction the data cannot tell.
    pub identifiable: bool,
}

/// The fit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitResult {
    /// The residuals compared.
    pub objective: Objective,
    /// The keys, fitted.
    pub params: Vec<FittedKey>,
    /// Their correlation matrix, in the order of `params`.
    pub correlation: Vec<Vec<f64>>,
    /// Σ r² at the scenario's values.
    pub residual_before: f64,
    /// Σ r² at the fit.
    pub residual_after: f64,
    /// The number of residuals and the degrees of freedom they carry (less for correlated ones).
    pub residuals: usize,
    /// n_eff − p.
    pub degrees_of_freedom: f64,
    /// Replays of the test in all.
    pub evaluations: usize,
    /// The starts run.
    pub starts: usize,
    /// Why the best start stopped.
    pub termination: String,
    /// The singular values of the unit-column Jacobian, largest first.
    pub singular_values: Vec<f64>,
}

/// What every evaluation shares: the measurement, the floor, the reference spectra.
struct Problem<'a> {
    base: &'a Scenario,
    kind: ControllerKind,
    keys: &'a [FitKey],
    m: &'a MeasuredTest,
    floor: DrivenFloor,
    cfg: ValidationConfig,
    objective: Objective,
    start: usize,
    segment: usize,
    /// (bin, measured H1, √weight) of the transmissibility objective.
    bins: Vec<(usize, Complex<f64>, f64)>,
}

impl Problem<'_> {
    /// The scenario at the keys' values `p`.
    fn scenario(&self, p: &[f64]) -> Result<Scenario> {
        let mut s = self.base.clone();
        let values: Vec<(&str, f64)> = self.keys.iter().zip(p).map(|(k, &v)| (k.key.as_str(), v)).collect();
        s.set_many(&values)?;
        Ok(s)
    }

    /// The residuals at the keys' values `p`.
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>> {
        let s = self.scenario(p)?;
        let system = s.system()?;
        let prediction = predict(&system, system.controller(self.kind)?, self.m, &self.floor)?;
        let fs = self.m.fs_hz();
        let y = highpass(&prediction.cushion_accel_m_s2, fs, self.cfg.highpass_hz)?;
        Ok(match self.objective {
            Objective::Time => y[self.start..]
                .iter()
                .zip(&self.floor.cushion_m_s2[self.start..])
                .map(|(a, b)| a - b)
                .collect(),
            Objective::Transmissibility => {
                let sp = CrossSpectra::estimate(
                    &self.floor.accel_m_s2[self.start..],
                    &y[self.start..],
                    fs,
                    self.segment,
                )?;
                let h = sp.h1();
                self.bins.iter().flat_map(|&(k, hm, w)| [(h[k] - hm).re * w, (h[k] - hm).im * w]).collect()
            }
        })
    }
}

/// θ of p within [lo, hi] (the transform of the module's doc; every start is checked within the
/// bounds, so the clamp only absorbs rounding at a bound).
fn theta(p: f64, k: &FitKey) -> f64 {
    (2.0 * (p - k.lo) / (k.hi - k.lo) - 1.0).clamp(-1.0, 1.0).asin()
}

/// p of θ.
fn value(theta: f64, k: &FitKey) -> f64 {
    k.lo + (k.hi - k.lo) * (1.0 + theta.sin()) / 2.0
}

/// One start of Levenberg–Marquardt in θ.
struct Start<'a, 'b> {
    problem: &'b Problem<'a>,
    theta: LmVector<f64>,
    residuals: Option<Vec<f64>>,
    evaluations: std::sync::atomic::AtomicUsize,
}

impl Start<'_, '_> {
    fn values(&self, theta: &[f64]) -> Vec<f64> {
        theta.iter().zip(self.problem.keys).map(|(&t, k)| value(t, k)).collect()
    }

    fn eval(&self, theta: &[f64]) -> Option<Vec<f64>> {
        self.evaluations.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        self.problem.residuals(&self.values(theta)).ok()
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Start<'_, '_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, theta: &LmVector<f64>) {
        self.theta.copy_from(theta);
        self.residuals = self.eval(theta.as_slice());
    }

    fn params(&self) -> LmVector<f64> {
        self.theta.clone()
    }

    fn residuals(&self) -> Option<LmVector<f64>> {
        self.residuals.as_ref().map(|r| LmVector::from_column_slice(r))
    }

    fn jacobian(&self) -> Option<LmMatrix<f64>> {
        let r0 = self.residuals.as_ref()?;
        let h = 1e-4;
        let columns: Vec<Option<Vec<f64>>> = (0..self.theta.len())
            .into_par_iter()
            .map(|j| {
                let mut t = self.theta.as_slice().to_vec();
                t[j] += h;
                self.eval(&t).map(|r| r.iter().zip(r0).map(|(a, b)| (a - b) / h).collect())
            })
            .collect();
        let columns: Vec<Vec<f64>> = columns.into_iter().collect::<Option<_>>()?;
        Some(LmMatrix::from_fn(r0.len(), columns.len(), |i, j| columns[j][i]))
    }
}

/// The keys `keys` of `scenario` (its seat under `kind`) fitted to the measured test `m`.
pub fn fit(
    scenario: &Scenario,
    kind: ControllerKind,
    m: &MeasuredTest,
    keys: &[FitKey],
    cfg: &FitConfig,
) -> Result<FitResult> {
    if keys.is_empty() {
        return Err(Error::invalid("fit", "at least one KEY=LO:HI", "none"));
    }
    let mut start_values = Vec::with_capacity(keys.len());
    for (i, k) in keys.iter().enumerate() {
        if keys[..i].iter().any(|o| o.key == k.key) {
            return Err(Error::invalid(&k.key, "one --fit per key", "twice"));
        }
        if !(k.lo.is_finite() && k.hi.is_finite() && k.lo < k.hi) {
            return Err(Error::invalid(
                &k.key,
                "finite bounds LO < HI",
                format!("{}:{}", Num(k.lo), Num(k.hi)),
            ));
        }
        let v = scenario.get_f64(&k.key)?;
        if !(k.lo..=k.hi).contains(&v) {
            return Err(Error::invalid(
                &k.key,
                format!("a scenario value within its bounds {}:{}", Num(k.lo), Num(k.hi)),
                v,
            ));
        }
        start_values.push(v);
    }
    let vcfg = scenario.validate;
    let (start, segment) = window(m, &vcfg)?;
    let floor = driven_floor(m, &vcfg)?;
    let sm =
        CrossSpectra::estimate(&floor.accel_m_s2[start..], &floor.cushion_m_s2[start..], m.fs_hz(), segment)?;
    let (hm, gm) = (sm.h1(), sm.coherence());
    let scored = (1..sm.freq_hz.len()).filter(|&k| {
        sm.freq_hz[k] <= vcfg.max_freq_hz && sm.freq_hz[k] >= vcfg.highpass_hz && gm[k] >= vcfg.min_coherence
    });
    // Every other scored bin: Hann windows make neighbours correlated, bins two apart nearly not.
    let mut bins: Vec<(usize, Complex<f64>, f64)> = Vec::new();
    for k in scored {
        if bins.last().is_none_or(|&(last, _, _)| k >= last + 2) {
            let g = gm[k].min(1.0 - 1e-9);
            let w = sm.segments as f64 * g / ((1.0 - g) * hm[k].norm_sqr());
            bins.push((k, hm[k], w.sqrt()));
        }
    }
    if cfg.objective == Objective::Transmissibility && bins.len() < keys.len() + 1 {
        return Err(Error::invalid(
            "the measured record",
            format!(
                "more coherent bins than keys (coherence >= validate.min_coherence = {})",
                vcfg.min_coherence
            ),
            format!("{} bins", bins.len()),
        ));
    }
    let problem = Problem {
        base: scenario,
        kind,
        keys,
        m,
        floor,
        cfg: vcfg,
        objective: cfg.objective,
        start,
        segment,
        bins,
    };
    let before = problem.residuals(&start_values)?;
    let residual_before = before.iter().map(|r| r * r).sum::<f64>();
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(cfg.seed);
    let mut starts = vec![start_values.clone()];
    let strata: Vec<Vec<usize>> = keys
        .iter()
        .map(|_| {
            let mut s: Vec<usize> = (0..cfg.starts).collect();
            s.shuffle(&mut rng);
            s
        })
        .collect();
    for i in 0..cfg.starts {
        starts.push(
            keys.iter()
                .zip(&strata)
                .map(|(k, s)| k.lo + (k.hi - k.lo) * (s[i] as f64 + rng.random::<f64>()) / cfg.starts as f64)
                .collect(),
        );
    }
    let mut best: Option<(f64, Vec<f64>, String)> = None;
    let mut evaluations = 1;
    for p0 in &starts {
        let t0: Vec<f64> = p0.iter().zip(keys).map(|(&p, k)| theta(p, k)).collect();
        let mut s = Start {
            problem: &problem,
            theta: LmVector::from_column_slice(&t0),
            residuals: None,
            evaluations: Default::default(),
        };
        s.set_params(&LmVector::from_column_slice(&t0));
        if s.residuals.is_none() {
            continue;
        }
        let (done, report) = LevenbergMarquardt::new().with_patience(50).minimize(s);
        evaluations += done.evaluations.load(std::sync::atomic::Ordering::Relaxed);
        let cost = 2.0 * report.objective_function;
        if cost.is_finite() && best.as_ref().is_none_or(|(c, _, _)| cost < *c) {
            best = Some((cost, done.values(done.theta.as_slice()), format!("{:?}", report.termination)));
        }
    }
    let Some((residual_after, p, termination)) = best else {
        return Err(Error::Numerical("no start of the fit could be evaluated".into()));
    };
    let (jacobian, r) = jacobian_at(&problem, &p)?;
    evaluations += 2 * keys.len() + 1;
    let n = r.len();
    let correlation_length = match cfg.objective {
        Objective::Time => correlation_length(&r),
        Objective::Transmissibility => 1.0,
    };
    let dof = n as f64 / correlation_length - keys.len() as f64;
    let s2 = r.iter().map(|x| x * x).sum::<f64>() / (n as f64 - keys.len() as f64) * correlation_length;
    let (cov, singular_values, weak) = covariance(&jacobian, s2);
    let params: Vec<FittedKey> = keys
        .iter()
        .enumerate()
        .map(|(i, k)| FittedKey {
            key: k.key.clone(),
            value: p[i],
            stderr: if weak[i] { f64::INFINITY } else { cov[(i, i)].sqrt() },
            start: start_values[i],
            lo: k.lo,
            hi: k.hi,
            at_bound: (p[i] - k.lo).min(k.hi - p[i]) <= 1e-3 * (k.hi - k.lo),
            identifiable: !weak[i],
        })
        .collect();
    let correlation = (0..keys.len())
        .map(|i| (0..keys.len()).map(|j| cov[(i, j)] / (cov[(i, i)] * cov[(j, j)]).sqrt()).collect())
        .collect();
    Ok(FitResult {
        objective: cfg.objective,
        params,
        correlation,
        residual_before,
        residual_after,
        residuals: n,
        degrees_of_freedom: dof,
        evaluations,
        starts: starts.len(),
        termination,
        singular_values,
    })
}

/// The residuals at `p` and their Jacobian in the keys' units, by central differences (one-sided
/// at a bound).
fn jacobian_at(problem: &Problem, p: &[f64]) -> Result<(DMatrix<f64>, Vec<f64>)> {
    let r0 = problem.residuals(p)?;
    let columns: Vec<Result<Vec<f64>>> = (0..p.len())
        .into_par_iter()
        .map(|j| {
            let k = &problem.keys[j];
            let h = 1e-3 * (k.hi - k.lo);
            let (lo, hi) = ((p[j] - h).max(k.lo), (p[j] + h).min(k.hi));
            let at = |v: f64| {
                let mut q = p.to_vec();
                q[j] = v;
                problem.residuals(&q)
            };
            let (a, b) = (at(lo)?, at(hi)?);
            Ok(a.iter().zip(&b).map(|(x, y)| (y - x) / (hi - lo)).collect())
        })
        .collect();
    let columns = columns.into_iter().collect::<Result<Vec<_>>>()?;
    Ok((DMatrix::from_fn(r0.len(), p.len(), |i, j| columns[j][i]), r0))
}

/// cov = s²·(JᵀJ)⁻¹ through the SVD of J with unit columns, the singular values (largest first)
/// and which keys take part in a direction the data cannot tell.
fn covariance(j: &DMatrix<f64>, s2: f64) -> (DMatrix<f64>, Vec<f64>, Vec<bool>) {
    let n = j.ncols();
    let norms: Vec<f64> = (0..n).map(|c| j.column(c).norm()).collect();
    let scaled =
        DMatrix::from_fn(j.nrows(), n, |r, c| if norms[c] > 0.0 { j[(r, c)] / norms[c] } else { 0.0 });
    let svd = scaled.svd(false, true);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let singular_values: Vec<f64> = order.iter().map(|&i| svd.singular_values[i]).collect();
    let largest = singular_values.first().copied().unwrap_or(0.0);
    let v_t = svd.v_t.unwrap_or_else(|| DMatrix::identity(n, n));
    let mut weak = vec![false; n];
    // (JᵀJ)⁻¹ of the scaled J is V·Σ⁻²·Vᵀ; a weak direction's keys are flagged, its term left out.
    let mut inv = DMatrix::zeros(n, n);
    for i in 0..n {
        let sv = svd.singular_values[i];
        let row = v_t.row(i);
        if sv <= 1e-3 * largest {
            for c in 0..n {
                weak[c] |= row[c].abs() > 0.1;
            }
            continue;
        }
        inv += row.transpose() * row / (sv * sv);
    }
    let cov = DMatrix::from_fn(n, n, |a, b| {
        let d = norms[a] * norms[b];
        if d > 0.0 {
            s2 * inv[(a, b)] / d
        } else {
            f64::INFINITY
        }
    });
    (cov, singular_values, weak)
}

/// 1 + 2·Σ ρ_k over the lags up to the autocorrelation's first zero: how many consecutive
/// residuals carry one degree of freedom.
fn correlation_length(r: &[f64]) -> f64 {
    let n = r.len();
    let var = r.iter().map(|x| x * x).sum::<f64>();
    if var == 0.0 {
        return 1.0;
    }
    let mut total = 1.0;
    for lag in 1..n / 4 {
        let rho = r[..n - lag].iter().zip(&r[lag..]).map(|(a, b)| a * b).sum::<f64>() / var;
        if rho <= 0.0 {
            break;
        }
        total += 2.0 * rho;
    }
    total
}
