//! The truck's linearisation: mass, stiffness and damping matrices assembled independently from
//! the springs' end points, and the 12 × 12 state matrix from Eq. 22.

use super::config::{Coupling, TruckConfig, TruckState};
use super::model::Truck;
use nalgebra::{DMatrix, SMatrix, SVector};

impl TruckConfig {
    /// Mass matrix of the six degrees of freedom [q_p1, q_p2, q_bc, φ, q_cc, θ].
    pub fn mass_matrix(&self) -> SMatrix<f64, 6, 6> {
        SMatrix::<f64, 6, 6>::from_diagonal(&SVector::<f64, 6>::from_column_slice(&[
            self.mp1_kg,
            self.mp2_kg,
            self.mb_kg,
            self.jb_kg_m2,
            self.mc_kg,
            self.jc_kg_m2,
        ]))
    }

    /// Stiffness matrix of the six degrees of freedom, built element by element from the
    /// springs' end points (independent of [`Truck::derivative`](crate::truck::Truck::derivative)); with one-way
    /// coupling the cabin mounts' reactions are left out of the body's rows.
    pub fn stiffness_matrix(&self) -> SMatrix<f64, 6, 6> {
        self.assemble([
            (self.kt1_n_m, false),
            (self.kp1_n_m, false),
            (self.kt2_n_m, false),
            (self.kp2_n_m, false),
            (self.kc1_n_m, true),
            (self.kc2_n_m, true),
        ])
    }

    /// Damping matrix of the six degrees of freedom, as [`stiffness_matrix`](Self::stiffness_matrix).
    pub fn damping_matrix(&self) -> SMatrix<f64, 6, 6> {
        self.assemble([
            (0.0, false),
            (self.cp1_ns_m, false),
            (0.0, false),
            (self.cp2_ns_m, false),
            (self.cc1_ns_m, true),
            (self.cc2_ns_m, true),
        ])
    }

    /// Σ k·g·gᵀ over the elements, g the element's elongation per unit DOF displacement.
    fn assemble(&self, coeffs: [(f64, bool); 6]) -> SMatrix<f64, 6, 6> {
        let g = |v: [f64; 6]| SVector::<f64, 6>::from_column_slice(&v);
        let (a, b, a1, b1, c, d) = (self.a_m, self.b_m, self.a1_m, self.b1_m, self.c_m, self.d_m);
        let elements = [
            g([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]), // tyre 1: q_p1 against the road
            g([1.0, 0.0, -1.0, -a, 0.0, 0.0]), // primary 1
            g([0.0, 1.0, 0.0, 0.0, 0.0, 0.0]), // tyre 2
            g([0.0, 1.0, -1.0, b, 0.0, 0.0]),  // primary 2
            g([0.0, 0.0, 1.0, a1, -1.0, -c]),  // cabin mount 1
            g([0.0, 0.0, 1.0, b1, -1.0, d]),   // cabin mount 2
        ];
        let mut k = SMatrix::<f64, 6, 6>::zeros();
        for (gv, (coef, is_mount)) in elements.iter().zip(coeffs) {
            let mut contribution = *gv * gv.transpose() * coef;
            if is_mount && self.coupling == Coupling::OneWay {
                for j in 0..6 {
                    contribution[(2, j)] = 0.0;
                    contribution[(3, j)] = 0.0;
                }
            }
            k += contribution;
        }
        k
    }
}

/// The truck's 12 × 12 state matrix, by columns of Eqs. 21–22 (no road, no seat force).
pub fn state_matrix(truck: &Truck) -> DMatrix<f64> {
    DMatrix::from_fn(12, 12, |i, j| {
        let mut z = TruckState::zeros();
        z[j] = 1.0;
        truck.derivative(&z, 0.0, 0.0, 0.0)[i]
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The first-order matrix built from M, K, C against the columns of `derivative`.
    fn check_derivative_against_mkc(cfg: &TruckConfig) {
        let m_inv = cfg.mass_matrix().try_inverse().unwrap();
        let (mk, mc) = (m_inv * cfg.stiffness_matrix(), m_inv * cfg.damping_matrix());
        for j in 0..12 {
            let mut z = TruckState::zeros();
            z[j] = 1.0;
            let col = Truck::new(*cfg).derivative(&z, 0.0, 0.0, 0.0);
            for dof in 0..6 {
                let expected_vel = if j == 2 * dof + 1 { 1.0 } else { 0.0 };
                assert_relative_eq!(col[2 * dof], expected_vel);
                let expected_acc = if j % 2 == 0 { -mk[(dof, j / 2)] } else { -mc[(dof, j / 2)] };
                assert_relative_eq!(col[2 * dof + 1], expected_acc, epsilon = 1e-9, max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn eq22_matches_the_assembled_matrices_one_way() {
        check_derivative_against_mkc(&TruckConfig::default());
    }

    #[test]
    fn eq22_matches_the_assembled_matrices_two_way() {
        let cfg = TruckConfig { coupling: Coupling::TwoWay, ..Default::default() };
        check_derivative_against_mkc(&cfg);
        // Two-way coupling is reciprocal: K and C are symmetric.
        let k = cfg.stiffness_matrix();
        assert_relative_eq!(k, k.transpose(), max_relative = 1e-12);
    }

    #[test]
    fn static_road_lift_moves_everything_rigidly() {
        // A constant road lift of both tyres is a rigid heave: the derivative vanishes.
        let cfg = TruckConfig::default();
        let mut z = TruckState::zeros();
        for i in [0, 2, 4, 8] {
            z[i] = 0.05;
        }
        let dz = Truck::new(cfg).derivative(&z, 0.05, 0.05, 0.0);
        assert!(dz.norm() < 1e-12, "{dz}");
    }

    #[test]
    fn one_way_body_ignores_the_cabin() {
        let cfg = TruckConfig::default();
        let mut z = TruckState::zeros();
        z[8] = 0.1; // lift the cabin only
        let dz = Truck::new(cfg).derivative(&z, 0.0, 0.0, 500.0);
        assert_eq!(dz[5], 0.0);
        assert_eq!(dz[7], 0.0);
        assert!(dz[9] < 0.0);
    }
}
