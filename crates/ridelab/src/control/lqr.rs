//! Clipped-optimal control: the linear-quadratic regulator of the nominal linear seat (Eq. 10)
//! with the floor velocity as its disturbance, its active force clipped by the semi-active stage
//! (Eq. 18) like every other demand.
//!
//! The regulator's state is z = [q1 − q0, q2 − q0, q̇1, q̇2]: Eq. 10's A maps it as it maps X (the
//! springs see only differences), and ż = A·z + B·u + G·q̇0 with G = [−1, −1, c1/m1, 0]. The cost
//! weights each term by Bryson's rule, J = ∫ (q̈2/a_ref)² + ((q1 − q0)/x_ref)² + (u/u_ref)² dt,
//! q̈2 = A₄·z the cushion acceleration (row 4 of A; u does not enter it). Its gain is
//! u = −K·z, K = Bᵀ·P/r, P the stabilising solution of the algebraic Riccati equation
//! Aᵀ·P + P·A − P·B·Bᵀ·P/r + Q = 0, found by Newton–Kleinman iteration from the passive seat.

use super::controller::{Controller, Demand, Observation};
use super::inputs::{CommandLimits, ControllerInputs};
use crate::error::{require_positive, Error, Result};
use crate::registry::{HasSection, ModelSection};
use crate::seat::LinearSeat;
use nalgebra::{DMatrix, DVector, RowVector4, Vector4};
use serde::{Deserialize, Serialize};

/// Scenario section `control.lqr`: the reference size of each term of the cost (Bryson's rule: a
/// term reaching its reference costs 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LqrConfig {
    /// a_ref, the cushion acceleration q̈2 that costs as much as the other references, m/s².
    pub accel_ref_m_s2: f64,
    /// x_ref, the suspension travel q1 − q0 that costs as much, m.
    pub travel_ref_m: f64,
    /// u_ref, the controllable force that costs as much, N.
    pub force_ref_n: f64,
}

impl Default for LqrConfig {
    /// a_ref 0.5 m/s² (ISO 2631-1 Annex C: "a little uncomfortable" begins at 0.315–0.63),
    /// x_ref 10 mm, u_ref 50 N (about the ER force at 5 kV/mm, F_ER ≤ 58 N).
    fn default() -> Self {
        Self { accel_ref_m_s2: 0.5, travel_ref_m: 0.01, force_ref_n: 50.0 }
    }
}

impl ModelSection for LqrConfig {
    type Context = CommandLimits;
    const DOC: &'static str =
        "clipped-optimal control: the LQR of the nominal linear seat (Eq. 10), its weights by Bryson's rule, clipped by Eq. 18";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("accel_ref_m_s2", "m/s²; lqr: cushion acceleration that costs 1 (Bryson's rule)"),
        ("travel_ref_m", "m; lqr: suspension travel q1 - q0 that costs 1"),
        ("force_ref_n", "N; lqr: controllable force that costs 1"),
    ];

    /// Checks the section; `p` is its scenario name (`control.lqr`).
    fn validate(&self, p: &str, _: &CommandLimits) -> Result<()> {
        require_positive(&format!("{p}.accel_ref_m_s2"), self.accel_ref_m_s2)?;
        require_positive(&format!("{p}.travel_ref_m"), self.travel_ref_m)?;
        require_positive(&format!("{p}.force_ref_n"), self.force_ref_n)
    }
}

impl LqrConfig {
    /// The weights of the cost for the seat `nominal`: Q (4 × 4, on z) and r (on u).
    pub fn weights(&self, nominal: &LinearSeat) -> (DMatrix<f64>, f64) {
        let a4 = DVector::from_iterator(4, nominal.a_matrix().row(3).iter().copied());
        let mut q = &a4 * a4.transpose() / self.accel_ref_m_s2.powi(2);
        q[(0, 0)] += 1.0 / self.travel_ref_m.powi(2);
        (q, 1.0 / self.force_ref_n.powi(2))
    }

    /// The regulator's problem for the seat `nominal`: A and B of Eq. 10, Q and r.
    pub fn model(&self, nominal: &LinearSeat) -> (DMatrix<f64>, DVector<f64>, DMatrix<f64>, f64) {
        let a = DMatrix::from_column_slice(4, 4, nominal.a_matrix().as_slice());
        let b = DVector::from_column_slice(nominal.b_vector().as_slice());
        let (q, r) = self.weights(nominal);
        (a, b, q, r)
    }

    /// K of u = −K·z for the seat `nominal` (the controller's model, driver mass m20).
    pub fn gain(&self, nominal: &LinearSeat) -> Result<RowVector4<f64>> {
        let (a, b, q, r) = self.model(nominal);
        let k = regulator_gain(&a, &b, &q, r, None)?;
        Ok(RowVector4::from_row_slice(k.as_slice()))
    }
}

/// Solves Aᵀ·P + P·A + M = 0 for P (A Hurwitz, M symmetric) by its Kronecker form.
pub fn lyapunov(a: &DMatrix<f64>, m: &DMatrix<f64>) -> Result<DMatrix<f64>> {
    let n = a.nrows();
    let eye = DMatrix::<f64>::identity(n, n);
    let at = a.transpose();
    // vec(Aᵀ·P + P·A) = (I ⊗ Aᵀ + Aᵀ ⊗ I)·vec(P), column-major vec.
    let op = eye.kronecker(&at) + at.kronecker(&eye);
    let rhs = -DVector::from_column_slice(m.as_slice());
    let p = op.lu().solve(&rhs).ok_or_else(|| Error::Numerical("Lyapunov equation is singular".into()))?;
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    Ok((&p + p.transpose()) * 0.5)
}

/// The regulator gain K = Bᵀ·P/r of ẋ = A·x + B·u with cost ∫ xᵀ·Q·x + r·u² dt, P the
/// stabilising solution of the Riccati equation, by Newton–Kleinman iteration from `k0` (a gain
/// that makes A − B·k0 Hurwitz; `None` = zero, for a stable A).
pub fn regulator_gain(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    q: &DMatrix<f64>,
    r: f64,
    k0: Option<DVector<f64>>,
) -> Result<DVector<f64>> {
    let n = a.nrows();
    let mut k = k0.unwrap_or_else(|| DVector::zeros(n));
    let closed = |k: &DVector<f64>| a - b * k.transpose();
    if crate::linear::eigenvalues(&closed(&k)).iter().any(|l| l.re >= 0.0) {
        return Err(Error::Numerical(
            "the regulator's starting loop is not stable (a passive seat without damping?)".into(),
        ));
    }
    let mut last_step = f64::INFINITY;
    for _ in 0..100 {
        let m = q + &k * k.transpose() * r;
        let p = lyapunov(&closed(&k), &m)?;
        let next = (b.transpose() * &p / r).transpose();
        let step = (&next - &k).norm();
        k = next;
        let size = k.norm().max(f64::MIN_POSITIVE);
        // Quadratic convergence, then round-off: done at 1e-12, or once the steps stop shrinking
        // below 1e-8.
        if step <= 1e-12 * size || (step >= last_step && step <= 1e-8 * size) {
            return Ok(k);
        }
        last_step = step;
    }
    Err(Error::Numerical("the Riccati iteration did not converge in 100 steps".into()))
}

/// Clipped-optimal control: u = −K·[q1 − q0, q2 − q0, q̇1, q̇2], the semi-active stage keeping
/// what the damper can do.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClippedLqr {
    /// K, in N/m for the first two entries and N·s/m for the others.
    pub gain: RowVector4<f64>,
}

impl ClippedLqr {
    /// The built-in `lqr` of `control.lqr` on the nominal linear seat.
    pub fn build(inputs: &ControllerInputs<impl HasSection<LqrConfig>>) -> Result<Self> {
        let cfg: &LqrConfig = inputs.section();
        Ok(Self { gain: cfg.gain(inputs.nominal)? })
    }
}

impl Controller for ClippedLqr {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        let z = Vector4::new(obs.x[0] - obs.q0, obs.x[1] - obs.q0, obs.x[2], obs.x[3]);
        Demand::Force(-(self.gain * z)[0])
    }
    fn name(&self) -> &str {
        super::kind::ControllerKind::Lqr.name()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::System;
    use approx::assert_relative_eq;

    fn m(n: usize, v: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(n, n, v)
    }

    /// The scalar Riccati equation 2·a·p − b²·p²/r + q = 0 has p = r·(a + √(a² + b²·q/r))/b²,
    /// = q/(√(a² + b²·q/r) − a) without the cancellation for a < 0.
    #[test]
    fn scalar_gain_is_the_closed_form() {
        for (a, b, q, r) in [(-1.0, 1.0, 1.0, 1.0), (-0.3, 2.0, 5.0, 0.1), (-7.0, 0.5, 0.01, 3.0)] {
            let k = regulator_gain(&m(1, &[a]), &DVector::from_element(1, b), &m(1, &[q]), r, None).unwrap();
            let p = q / ((a * a + b * b * q / r).sqrt() - a);
            assert_relative_eq!(k[0], b * p / r, max_relative = 1e-12);
        }
    }

    /// The double integrator with Q = diag(1, 0), r = 1 has K = [1, √2] (started from a
    /// stabilising gain, since A is not stable).
    #[test]
    fn double_integrator_gain_is_the_closed_form() {
        let a = m(2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DVector::from_column_slice(&[0.0, 1.0]);
        let k0 = DVector::from_column_slice(&[1.0, 1.0]);
        let k = regulator_gain(&a, &b, &m(2, &[1.0, 0.0, 0.0, 0.0]), 1.0, Some(k0)).unwrap();
        assert_relative_eq!(k[0], 1.0, max_relative = 1e-12);
        assert_relative_eq!(k[1], 2f64.sqrt(), max_relative = 1e-12);
        assert!(regulator_gain(&a, &b, &m(2, &[1.0, 0.0, 0.0, 0.0]), 1.0, None).is_err());
    }

    /// The cost of a gain K under white floor velocity of unit intensity through G is
    /// trace(P_K·G·Gᵀ), P_K from the closed loop's Lyapunov equation with Q + r·KᵀK; the
    /// regulator's K costs no more than any gain near it, and less than the passive seat (K = 0).
    #[test]
    fn seat_gain_is_optimal_against_perturbed_gains() {
        use rand::{RngExt, SeedableRng};
        let nominal = System::default().nominal_seat();
        let cfg = LqrConfig::default();
        let (a, b, q, r) = cfg.model(&nominal);
        let g = DVector::from_column_slice(&[-1.0, -1.0, nominal.c1 / nominal.m1, 0.0]);
        let cost = |k: &DVector<f64>| {
            let p = lyapunov(&(&a - &b * k.transpose()), &(&q + k * k.transpose() * r)).unwrap();
            (g.transpose() * p * &g)[0]
        };
        let k = cfg.gain(&nominal).unwrap();
        let k = DVector::from_column_slice(k.transpose().as_slice());
        let best = cost(&k);
        assert!(best < 0.99 * cost(&DVector::zeros(4)), "{best} vs passive {}", cost(&DVector::zeros(4)));
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..200 {
            let d = DVector::from_fn(4, |i, _| k[i].abs().max(1.0) * rng.random_range(-0.05..0.05));
            let other = &k + d;
            if crate::linear::eigenvalues(&(&a - &b * other.transpose())).iter().all(|l| l.re < 0.0) {
                assert!(cost(&other) >= best * (1.0 - 1e-12), "{} < {best}", cost(&other));
            }
        }
    }

    /// The closed loop's poles are the stable half of the Hamiltonian [[A, −B·Bᵀ/r], [−Q, −Aᵀ]].
    #[test]
    fn closed_loop_poles_are_the_stable_hamiltonian_eigenvalues() {
        let nominal = System::default().nominal_seat();
        let cfg = LqrConfig::default();
        let (a, b, q, r) = cfg.model(&nominal);
        let mut h = DMatrix::zeros(8, 8);
        h.view_mut((0, 0), (4, 4)).copy_from(&a);
        h.view_mut((0, 4), (4, 4)).copy_from(&(-&b * b.transpose() / r));
        h.view_mut((4, 0), (4, 4)).copy_from(&(-&q));
        h.view_mut((4, 4), (4, 4)).copy_from(&(-a.transpose()));
        let mut stable: Vec<_> = crate::linear::eigenvalues(&h).into_iter().filter(|l| l.re < 0.0).collect();
        let k = cfg.gain(&nominal).unwrap();
        let kd = DVector::from_column_slice(k.transpose().as_slice());
        let mut poles = crate::linear::eigenvalues(&(&a - &b * kd.transpose()));
        let key = |l: &nalgebra::Complex<f64>| (l.re, l.im);
        stable.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
        poles.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
        assert_eq!(stable.len(), 4);
        for (s, p) in stable.iter().zip(&poles) {
            assert!((s - p).norm() <= 1e-8 * s.norm(), "{s} vs {p}");
        }
    }

    #[test]
    fn demand_is_minus_k_z_in_the_floor_frame() {
        let mut c = ClippedLqr { gain: RowVector4::new(100.0, -50.0, 20.0, -3.0) };
        let obs = Observation { t_s: 0.0, x: Vector4::new(0.03, 0.05, 0.2, -0.1), q0: 0.01, v0: 0.4 };
        let expect = -(100.0 * 0.02 - 50.0 * 0.04 + 20.0 * 0.2 - 3.0 * -0.1);
        assert_eq!(c.demand(&obs), Demand::Force(expect));
    }

    #[test]
    fn bad_reference_is_named() {
        let limits =
            CommandLimits { field_max_kv_mm: 5.0, command: &crate::signals::FIELD_KV_MM, range: (0.0, 5.0) };
        let e = LqrConfig { travel_ref_m: 0.0, ..Default::default() }
            .validate("control.lqr", &limits)
            .unwrap_err();
        assert_eq!(e.to_string(), "control.lqr.travel_ref_m must be > 0, got 0");
    }
}
