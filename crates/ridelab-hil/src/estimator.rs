//! The state estimate the controller needs on a real rig: a steady-state Kalman filter on the
//! nominal seat model (Eq. 10) from the LVDT (q1 − q0) and the cushion accelerometer (q̈2).

use nalgebra::{DMatrix, Matrix2, Matrix4, Matrix4x2, Matrix4x3, RowVector4, Vector2, Vector3};
use ridelab::seat::{LinearSeat, PaperState};

/// A steady-state Kalman filter: x⁻ = Φ·x + Γ·[q0, q̇0, u], x = x⁻ + K·(z − H·x⁻), with
/// z = [LVDT + q0, accel] and H = [e1; row 4 of A].
#[derive(Debug, Clone)]
pub struct SeatEstimator {
    phi: Matrix4<f64>,
    gamma: Matrix4x3<f64>,
    h: nalgebra::Matrix2x4<f64>,
    k: Matrix4x2<f64>,
    x: PaperState,
}

impl SeatEstimator {
    /// The filter for the `nominal` seat, period `dt_s`, sensor noise variances (m², (m/s²)²) and
    /// an acceleration process noise `accel_process_m_s2` (model mismatch, floor motion).
    pub fn new(
        nominal: &LinearSeat,
        dt_s: f64,
        lvdt_var_m2: f64,
        accel_var: f64,
        accel_process_m_s2: f64,
    ) -> Self {
        let a = nominal.a_matrix();
        // Inputs: q0 and q̇0 enter row 3 as (k1·q0 + c1·q̇0)/m1; u enters as −u/m1 (Eq. 10).
        let b = Matrix4x3::new(
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            nominal.k1 / nominal.m1,
            nominal.c1 / nominal.m1,
            -1.0 / nominal.m1,
            0.0,
            0.0,
            0.0,
        );
        // exp([[A, B], [0, 0]]·T) = [[Φ, Γ], [0, I]].
        let mut aug = DMatrix::<f64>::zeros(7, 7);
        for i in 0..4 {
            for j in 0..4 {
                aug[(i, j)] = a[(i, j)] * dt_s;
            }
            for j in 0..3 {
                aug[(i, 4 + j)] = b[(i, j)] * dt_s;
            }
        }
        let e = aug.exp();
        let phi = Matrix4::from_fn(|i, j| e[(i, j)]);
        let gamma = Matrix4x3::from_fn(|i, j| e[(i, 4 + j)]);
        let mut h = nalgebra::Matrix2x4::zeros();
        h.set_row(0, &RowVector4::new(1.0, 0.0, 0.0, 0.0));
        h.set_row(1, &a.row(3).into_owned());
        let r = Matrix2::new(lvdt_var_m2.max(1e-14), 0.0, 0.0, accel_var.max(1e-10));
        let qa = (accel_process_m_s2 * dt_s).powi(2);
        let q = Matrix4::from_diagonal(&nalgebra::Vector4::new(1e-14, 1e-14, qa, qa));
        let mut p = Matrix4::identity() * 1e-4;
        let mut k = Matrix4x2::zeros();
        for _ in 0..5000 {
            let pm = phi * p * phi.transpose() + q;
            let s = h * pm * h.transpose() + r;
            let Some(s_inv) = s.try_inverse() else { break };
            k = pm * h.transpose() * s_inv;
            p = (Matrix4::identity() - k * h) * pm;
        }
        Self { phi, gamma, h, k, x: PaperState::zeros() }
    }

    /// The current estimate X̂ = [q1, q2, q̇1, q̇2].
    pub fn state(&self) -> PaperState {
        self.x
    }

    /// Corrects the current estimate with a sample (no prediction).
    pub fn correct(&mut self, lvdt: f64, accel: f64, platform: f64) {
        let z = Vector2::new(lvdt + platform, accel);
        self.x += self.k * (z - self.h * self.x);
    }

    /// Predicts one period ahead with the inputs held.
    pub fn predict(&mut self, q0: f64, v0: f64, u: f64) {
        self.x = self.phi * self.x + self.gamma * Vector3::new(q0, v0, u);
    }
}
