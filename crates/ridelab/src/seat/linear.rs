//! The paper's linear seat model (Eqs. 9–13): the matrices of Eq. 10 and the driver-mass
//! uncertainty of the sliding-mode design.

use super::config::SeatConfig;
use crate::damper::LinearCoefficients;
use nalgebra::{Complex, Matrix2, Matrix4, Vector4};
use std::f64::consts::PI;

/// Seat state of the paper, X = [q1, q2, q̇1, q̇2] (m, m, m/s, m/s).
pub type PaperState = Vector4<f64>;

/// The paper's seat as a linear model (Eqs. 9–10): a rigid driver on the cushion and the
/// damper's passive part folded into k1 and c1. The controller's model, the estimator's and the
/// linear analyses use it; the simulations use [`Seat`](super::Seat).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSeat {
    /// m1, kg.
    pub m1: f64,
    /// m2, kg.
    pub m2: f64,
    /// k1 = k_s + k_e, N/m.
    pub k1: f64,
    /// c1 = c_e, N·s/m.
    pub c1: f64,
    /// k2, N/m.
    pub k2: f64,
    /// c2, N·s/m.
    pub c2: f64,
}

impl LinearSeat {
    /// The passive (field-off) seat's displacement transmissibility q2/q0 at `freq_hz` (Eq. 10 with
    /// u = 0, q̇0 = jω·q0). For a sinusoid the acceleration transmissibility q̈2/q̈0 is the same.
    pub fn transmissibility(&self, freq_hz: f64) -> Complex<f64> {
        let w = 2.0 * PI * freq_hz;
        let s = Complex::new(0.0, w);
        // Closed form of the two equations of Eq. 9 in the frequency domain.
        let z1 = Complex::new(self.k1, self.c1 * w);
        let z2 = Complex::new(self.k2, self.c2 * w);
        let d1 = s * s * self.m1 + z1 + z2;
        let d2 = s * s * self.m2 + z2;
        // d1·Q1 − z2·Q2 = z1·Q0 ; −z2·Q1 + d2·Q2 = 0
        let q1 = z1 / (d1 - z2 * z2 / d2);
        q1 * z2 / d2
    }

    /// The seat of `cfg` with the driver mass `driver_mass_kg`, its suspension made of the
    /// spring `spring_n_m` (k_s, or an air spring's small-amplitude stiffness) and the damper's
    /// passive linear part (k_e, c_e for the ER damper).
    pub fn new(cfg: &SeatConfig, spring_n_m: f64, damper: &LinearCoefficients, driver_mass_kg: f64) -> Self {
        Self {
            m1: cfg.m1_kg,
            m2: driver_mass_kg,
            k1: spring_n_m + damper.stiffness_n_m,
            c1: damper.damping_ns_m,
            k2: cfg.k2_n_m,
            c2: cfg.c2_ns_m,
        }
    }

    /// The same seat with another driver mass.
    pub fn with_driver_mass(&self, m2: f64) -> Self {
        Self { m2, ..*self }
    }

    /// Ẋ of Eq. 9 for floor displacement `q0` (m), velocity `q0_dot` (m/s) and controllable
    /// damper force `u` (N).
    #[inline(always)]
    pub fn derivative(&self, x: &PaperState, q0: f64, q0_dot: f64, u: f64) -> PaperState {
        let (suspension, cushion) = self.forces(x.as_slice(), q0, q0_dot);
        Vector4::new(x[2], x[3], (cushion - suspension - u) / self.m1, -cushion / self.m2)
    }

    /// The passive forces of Eq. 9 for the seat states `x` = [q1, q2, q̇1, q̇2] (the first 4
    /// entries are used; m, m/s) on the floor at `q0` (m), `q0_dot` (m/s): the suspension's
    /// k1·(q1 − q0) + c1·(q̇1 − q̇0) and the cushion's k2·(q2 − q1) + c2·(q̇2 − q̇1), N.
    #[inline(always)]
    pub fn forces(&self, x: &[f64], q0: f64, q0_dot: f64) -> (f64, f64) {
        (self.k1 * (x[0] - q0) + self.c1 * (x[2] - q0_dot), self.k2 * (x[1] - x[0]) + self.c2 * (x[3] - x[2]))
    }

    /// Force of the seat suspension on the cabin floor, N: the reaction of the spring, the
    /// viscous damping and the controllable force (used by the two-way coupled truck).
    #[inline(always)]
    pub fn floor_force(&self, x: &PaperState, q0: f64, q0_dot: f64, u: f64) -> f64 {
        self.forces(x.as_slice(), q0, q0_dot).0 + u
    }

    /// A of Eq. 10.
    #[rustfmt::skip]
    pub fn a_matrix(&self) -> Matrix4<f64> {
        let (m1, m2, k1, c1, k2, c2) = (self.m1, self.m2, self.k1, self.c1, self.k2, self.c2);
        Matrix4::new(
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            -(k1 + k2) / m1, k2 / m1, -(c1 + c2) / m1, c2 / m1,
            k2 / m2, -k2 / m2, c2 / m2, -c2 / m2,
        )
    }

    /// B of Eq. 10 (the controllable force enters m1 with a minus sign).
    pub fn b_vector(&self) -> Vector4<f64> {
        Vector4::new(0.0, 0.0, -1.0 / self.m1, 0.0)
    }

    /// D of Eq. 10 for floor displacement `q0` and velocity `q0_dot`.
    pub fn d_vector(&self, q0: f64, q0_dot: f64) -> Vector4<f64> {
        Vector4::new(0.0, 0.0, (self.c1 * q0_dot + self.k1 * q0) / self.m1, 0.0)
    }

    /// Mass matrix of the two degrees of freedom (q1, q2), kg.
    pub fn mass_matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.m1, 0.0, 0.0, self.m2)
    }

    /// Stiffness matrix of (q1, q2) with the floor held still, N/m.
    pub fn stiffness_matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.k1 + self.k2, -self.k2, -self.k2, self.k2)
    }

    /// Damping matrix of (q1, q2) with the floor held still, N·s/m.
    pub fn damping_matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.c1 + self.c2, -self.c2, -self.c2, self.c2)
    }
}

/// The driver-mass uncertainty of Eqs. 11–13: Ẋ = (A0 + ΔA)·X + B·u + D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassUncertainty {
    /// A0, the system matrix at the nominal driver mass m20.
    pub a0: Matrix4<f64>,
    /// ΔA = A(m2) − A0 for the actual mass; only row 4 is non-zero.
    pub delta_a: Matrix4<f64>,
    /// γ_u of Eq. 12: 1/(m20 + Δm) = (1/m20)·(1 + γ_u).
    pub gamma: f64,
}

impl MassUncertainty {
    /// The uncertainty of an actual driver mass `m2_kg` against the nominal model.
    pub fn new(nominal: &LinearSeat, m2_kg: f64) -> Self {
        let a0 = nominal.a_matrix();
        let actual = nominal.with_driver_mass(m2_kg).a_matrix();
        Self { a0, delta_a: actual - a0, gamma: nominal.m2 / m2_kg - 1.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::damper::{Damper, DamperConfig, ErDamper};
    use crate::fluid::BinghamFluid;
    use approx::assert_relative_eq;

    fn paper_seat() -> LinearSeat {
        let d = ErDamper::new(&DamperConfig::default(), &BinghamFluid::default());
        LinearSeat::new(&SeatConfig::default(), 6300.0, &d.linear(), 50.0)
    }

    #[test]
    fn derivative_matches_the_matrices_of_eq10() {
        let s = paper_seat();
        let x = Vector4::new(0.01, -0.02, 0.3, -0.1);
        let (q0, v0, u) = (0.005, -0.2, 17.0);
        let from_matrices = s.a_matrix() * x + s.b_vector() * u + s.d_vector(q0, v0);
        assert_relative_eq!(s.derivative(&x, q0, v0, u), from_matrices, max_relative = 1e-12);
    }

    #[test]
    fn k1_is_spring_plus_gas_stiffness() {
        let s = paper_seat();
        assert_relative_eq!(s.k1, 6300.0 + 1114.86);
        assert_relative_eq!(s.c1, 1429.84);
    }

    #[test]
    fn printed_a_bar_is_half_of_row_four() {
        // The paper's Ā row 4: 82.29, −82.29, 1.53, −1.53 (NOTES: 0.5 × row 4 of A0).
        let a0 = paper_seat().a_matrix();
        assert_relative_eq!(0.5 * a0[(3, 0)], 82.29, max_relative = 1e-4);
        assert_relative_eq!(0.5 * a0[(3, 2)], 1.528, max_relative = 1e-4);
    }

    #[test]
    fn delta_a_is_gamma_times_row_four() {
        let nominal = paper_seat();
        let u = MassUncertainty::new(&nominal, 65.0);
        assert_relative_eq!(u.gamma, 50.0 / 65.0 - 1.0);
        for j in 0..4 {
            assert_relative_eq!(u.delta_a[(3, j)], u.gamma * u.a0[(3, j)], max_relative = 1e-12);
            for i in 0..3 {
                assert_eq!(u.delta_a[(i, j)], 0.0);
            }
        }
    }
}
