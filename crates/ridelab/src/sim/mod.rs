//! Time integration: a fixed-step classic Runge–Kutta 4 scheme over fixed-size state vectors,
//! its stability limit, and the coupled truck → cabin floor → seat system.
//!
//! Inputs that a controller computes (the damper force) are held over each step (zero-order
//! hold); the integrator itself never allocates.

pub mod closed_loop;
pub mod platform;
pub mod ride_plant;

pub use closed_loop::{er_force, opposing, ClosedLoop, Plant};
pub use platform::{PlatformInput, PlatformMotion, SeatOnPlatform, SinePlatform};
pub use ride_plant::RidePlant;

use crate::error::{Error, Result};
use crate::seat::{SeatModel, SeatState};
use crate::truck::{TruckConfig, TruckState};
use nalgebra::{Complex, DMatrix, SVector};

/// One classic RK4 step of ẋ = f(t, x) from `x` at `t` over `dt`.
#[inline(always)]
pub fn rk4_step<const N: usize, F>(x: &SVector<f64, N>, t: f64, dt: f64, f: F) -> SVector<f64, N>
where
    F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    rk4_step_with_slope(x, t, dt, f).0
}

/// One RK4 step that also returns the slope f(t, x) at its start (k1), for outputs that are
/// derivatives of the state (accelerations) without another evaluation.
#[inline(always)]
pub fn rk4_step_with_slope<const N: usize, F>(
    x: &SVector<f64, N>,
    t: f64,
    dt: f64,
    mut f: F,
) -> (SVector<f64, N>, SVector<f64, N>)
where
    F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    rk4_step_with_inputs(x, dt, [t, t + 0.5 * dt, t + dt], |&t, x| f(t, x))
}

/// One RK4 step of ẋ = f(u, x) where the time enters only through an input u known at the
/// step's start, middle and end (`inputs`): the two middle stages share one evaluation of it.
/// Returns the new state and the slope at the start (k1).
#[inline(always)]
pub fn rk4_step_with_inputs<const N: usize, U, F>(
    x: &SVector<f64, N>,
    dt: f64,
    inputs: [U; 3],
    mut f: F,
) -> (SVector<f64, N>, SVector<f64, N>)
where
    F: FnMut(&U, &SVector<f64, N>) -> SVector<f64, N>,
{
    // The four stages in one loop: one call site of `f`, which the compiler then inlines.
    const NODE: [f64; 4] = [0.0, 0.5, 0.5, 1.0];
    const INPUT: [usize; 4] = [0, 1, 1, 2];
    const WEIGHT: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
    let (mut sum, mut k, mut k1) = (*x, SVector::zeros(), SVector::zeros());
    for stage in 0..4 {
        k = f(&inputs[INPUT[stage]], &(x + k * (NODE[stage] * dt)));
        sum += k * (WEIGHT[stage] * dt);
        if stage == 0 {
            k1 = k;
        }
    }
    (sum, k1)
}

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

/// State of the coupled system: the truck's 12 states then the seat's 4.
pub type RideState = SVector<f64, 16>;

/// Road displacement under the front and rear tyres, m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoadInput {
    pub front_m: f64,
    pub rear_m: f64,
}

/// The truck carrying the seat: truck → cabin floor q0 → seat, with the controllable damper
/// force u (N) as input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideModel {
    pub truck: TruckConfig,
    pub seat: SeatModel,
    /// 1/m_p1, 1/m_p2, 1/m_b, 1/J_b, 1/m_c, 1/J_c, 1/m1, 1/m2: the hot loop multiplies.
    inverse: [f64; 8],
}

impl RideModel {
    /// The truck carrying the seat.
    pub fn new(truck: TruckConfig, seat: SeatModel) -> Self {
        let inverse = [
            truck.mp1_kg,
            truck.mp2_kg,
            truck.mb_kg,
            truck.jb_kg_m2,
            truck.mc_kg,
            truck.jc_kg_m2,
            seat.m1,
            seat.m2,
        ]
        .map(|m| 1.0 / m);
        Self { truck, seat, inverse }
    }

    /// The same model with the seat's parameters changed (e.g. c1 at another temperature).
    pub fn with_seat(&self, seat: SeatModel) -> Self {
        Self::new(self.truck, seat)
    }

    /// Splits a ride state into the truck's and the seat's.
    #[inline(always)]
    pub fn split(s: &RideState) -> (TruckState, SeatState) {
        (s.fixed_rows::<12>(0).into_owned(), s.fixed_rows::<4>(12).into_owned())
    }

    /// ṡ for road input `road` and controllable force `u` (N): Eqs. 21–22 for the truck (its
    /// [`generalized_forces`](TruckConfig::generalized_forces)), Eq. 9 for the seat on the floor
    /// point q0 = z9 − e·z11, on the 16-vector without copies.
    #[inline(always)]
    pub fn derivative(&self, s: &RideState, road: RoadInput, u: f64) -> RideState {
        let inv = &self.inverse;
        let (q0, v0) = self.truck.floor_point(s.as_slice());
        let (suspension, cushion) = self.seat.forces(&s.as_slice()[12..], q0, v0);
        let g = self.truck.generalized_forces(s.as_slice(), road.front_m, road.rear_m, suspension + u);
        RideState::from([
            s[1],
            g[0] * inv[0],
            s[3],
            g[1] * inv[1],
            s[5],
            g[2] * inv[2],
            s[7],
            g[3] * inv[3],
            s[9],
            g[4] * inv[4],
            s[11],
            g[5] * inv[5],
            s[14],
            s[15],
            (cushion - suspension - u) * inv[6],
            -cushion * inv[7],
        ])
    }

    /// ṡ assembled from the truck's and the seat's own derivatives (the reference for the fused
    /// [`derivative`](Self::derivative)).
    pub fn derivative_by_parts(&self, s: &RideState, road: RoadInput, u: f64) -> RideState {
        let (z, x) = Self::split(s);
        let (q0, v0) = self.truck.floor_point(z.as_slice());
        let seat_force = self.seat.floor_force(&x, q0, v0, u);
        let dz = self.truck.derivative(&z, road.front_m, road.rear_m, seat_force);
        let dx = self.seat.derivative(&x, q0, v0, u);
        let mut out = RideState::zeros();
        out.fixed_rows_mut::<12>(0).copy_from(&dz);
        out.fixed_rows_mut::<4>(12).copy_from(&dx);
        out
    }

    /// The state matrix of the linear part (field off), by columns of the derivative.
    pub fn state_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(16, 16, |i, j| {
            let mut s = RideState::zeros();
            s[j] = 1.0;
            self.derivative(&s, RoadInput::default(), 0.0)[i]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::{Matrix2, Vector2};

    #[test]
    fn rk4_converges_at_fourth_order_against_the_matrix_exponential() {
        // A damped oscillator ẋ = A·x; exact solution exp(A·t)·x0.
        let a = Matrix2::new(0.0, 1.0, -(2.0 * std::f64::consts::PI * 1.5).powi(2), -2.0);
        let x0 = Vector2::new(1.0, 0.0);
        let t_end = 2.0;
        let exact = (a * t_end).exp() * x0;
        let err = |n: usize| {
            let dt = t_end / n as f64;
            let mut x = x0;
            for i in 0..n {
                x = rk4_step(&x, i as f64 * dt, dt, |_, x| a * x);
            }
            (x - exact).norm()
        };
        let (e1, e2, e3) = (err(100), err(200), err(400));
        let (r1, r2) = ((e1 / e2).log2(), (e2 / e3).log2());
        assert!((r1 - 4.0).abs() < 0.15 && (r2 - 4.0).abs() < 0.15, "orders {r1} {r2}");
    }

    #[test]
    fn fused_ride_derivative_equals_truck_and_seat_by_parts() {
        for coupling in ["one-way", "two-way"] {
            let sc = crate::scenario::Scenario::from_toml_str(
                &format!("[truck]\ncoupling = \"{coupling}\"\n"),
                "t",
            )
            .unwrap();
            let m = sc.ride_model();
            let s = RideState::from_fn(|i, _| ((i * 37 % 11) as f64 - 5.0) * 0.013);
            let road = RoadInput { front_m: 0.012, rear_m: -0.007 };
            let (a, b) = (m.derivative(&s, road, 23.0), m.derivative_by_parts(&s, road, 23.0));
            assert!((a - b).norm() <= 1e-12 * b.norm(), "{coupling}");
            let _ = RideModel::new(m.truck, m.seat).with_seat(m.seat);
        }
    }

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
