//! The truck's scenario section (Table 1) and the forces of Eq. 22.

use crate::error::{require_non_negative, require_positive, Result};
use crate::lanes::Real;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Truck state z of Eq. 21.
pub type TruckState = SVector<f64, 12>;

/// How the cabin and seat load what carries them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Coupling {
    /// As printed in Eq. 21: the cabin mounts do not load the body, the seat does not load the cabin.
    #[default]
    OneWay,
    /// Newton's third law everywhere: mount reactions on the body, seat reaction on the cabin.
    TwoWay,
}

/// Scenario section of the truck: Table 1 of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TruckConfig {
    /// `one-way` (as printed, default) or `two-way`.
    pub coupling: Coupling,
    /// m_p1, front unsprung mass, kg.
    pub mp1_kg: f64,
    /// m_p2, rear unsprung mass, kg.
    pub mp2_kg: f64,
    /// m_b, body mass, kg.
    pub mb_kg: f64,
    /// m_c, cabin mass, kg.
    pub mc_kg: f64,
    /// J_b, body pitch inertia, kg·m².
    pub jb_kg_m2: f64,
    /// J_c, cabin pitch inertia, kg·m².
    pub jc_kg_m2: f64,
    /// k_t1 (k_r1 in Eq. 22), front tyre stiffness, N/m.
    pub kt1_n_m: f64,
    /// k_t2 (k_r2 in Eq. 22), rear tyre stiffness, N/m.
    pub kt2_n_m: f64,
    /// k_p1, front primary suspension stiffness, N/m.
    pub kp1_n_m: f64,
    /// k_p2, rear primary suspension stiffness, N/m.
    pub kp2_n_m: f64,
    /// c_p1, front primary suspension damping, N·s/m.
    pub cp1_ns_m: f64,
    /// c_p2, rear primary suspension damping, N·s/m.
    pub cp2_ns_m: f64,
    /// k_c1, front cabin mount stiffness, N/m.
    pub kc1_n_m: f64,
    /// k_c2, rear cabin mount stiffness, N/m.
    pub kc2_n_m: f64,
    /// c_c1, front cabin mount damping, N·s/m.
    pub cc1_ns_m: f64,
    /// c_c2, rear cabin mount damping, N·s/m.
    pub cc2_ns_m: f64,
    /// a, body C.G. to front (steer) axle, m.
    pub a_m: f64,
    /// b, body C.G. to rear axle, m.
    pub b_m: f64,
    /// a1, body C.G. to the front cabin mount ("front end"), m; lever +a1.
    pub a1_m: f64,
    /// b1, body C.G. to the rear cabin mount ("rear end"), m; lever +b1 as printed.
    pub b1_m: f64,
    /// c, cabin C.G. to the cabin's front mount, m.
    pub c_m: f64,
    /// d, cabin C.G. to the cabin's rear mount, m.
    pub d_m: f64,
    /// e, cabin C.G. to the seat, m (floor point q0 = z9 − e·z11).
    pub e_m: f64,
}

impl std::fmt::Display for Coupling {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Coupling::OneWay => "one-way",
            Coupling::TwoWay => "two-way",
        })
    }
}

impl Default for TruckConfig {
    fn default() -> Self {
        Self {
            coupling: Coupling::OneWay,
            mp1_kg: 803.0,
            mp2_kg: 1503.0,
            mb_kg: 3450.0,
            mc_kg: 950.0,
            jb_kg_m2: 9500.0,
            jc_kg_m2: 800.0,
            kt1_n_m: 4.0e6,
            kt2_n_m: 4.0e6,
            kp1_n_m: 40_000.0,
            kp2_n_m: 40_000.0,
            cp1_ns_m: 33_000.0,
            cp2_ns_m: 33_000.0,
            kc1_n_m: 63_757.5,
            kc2_n_m: 63_757.5,
            cc1_ns_m: 5073.5,
            cc2_ns_m: 5073.5,
            a_m: 1.15,
            b_m: 2.8,
            a1_m: 1.8,
            b1_m: 3.4,
            c_m: 0.85,
            d_m: 1.15,
            e_m: 0.01,
        }
    }
}

/// Forces of Eq. 22, N.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Forces<T> {
    f1: T,
    f2: T,
    f3: T,
    f4: T,
    f5: T,
    f6: T,
}

/// The cabin floor under the seat: q0 = z9 − e·z11 and its rates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FloorMotion {
    /// Displacement, m.
    pub q0_m: f64,
    /// Velocity, m/s.
    pub v0_m_s: f64,
    /// Acceleration, m/s².
    pub a0_m_s2: f64,
}

impl TruckConfig {
    /// Checks every parameter; `p` is the scenario section (`truck`).
    pub fn validate(&self, p: &str) -> Result<()> {
        let positive = [
            ("mp1_kg", self.mp1_kg),
            ("mp2_kg", self.mp2_kg),
            ("mb_kg", self.mb_kg),
            ("mc_kg", self.mc_kg),
            ("jb_kg_m2", self.jb_kg_m2),
            ("jc_kg_m2", self.jc_kg_m2),
            ("kt1_n_m", self.kt1_n_m),
            ("kt2_n_m", self.kt2_n_m),
            ("kp1_n_m", self.kp1_n_m),
            ("kp2_n_m", self.kp2_n_m),
            ("kc1_n_m", self.kc1_n_m),
            ("kc2_n_m", self.kc2_n_m),
        ];
        for (k, v) in positive {
            require_positive(&format!("{p}.{k}"), v)?;
        }
        let non_negative = [
            ("cp1_ns_m", self.cp1_ns_m),
            ("cp2_ns_m", self.cp2_ns_m),
            ("cc1_ns_m", self.cc1_ns_m),
            ("cc2_ns_m", self.cc2_ns_m),
            ("a_m", self.a_m),
            ("b_m", self.b_m),
            ("a1_m", self.a1_m),
            ("b1_m", self.b1_m),
            ("c_m", self.c_m),
            ("d_m", self.d_m),
            ("e_m", self.e_m),
        ];
        for (k, v) in non_negative {
            require_non_negative(&format!("{p}.{k}"), v)?;
        }
        Ok(())
    }

    #[inline(always)]
    fn forces<T: Real>(&self, z: &[T], qr1: T, qr2: T) -> Forces<T> {
        let p = T::splat;
        let (a, b, a1, b1, c, d) =
            (p(self.a_m), p(self.b_m), p(self.a1_m), p(self.b1_m), p(self.c_m), p(self.d_m));
        Forces {
            f1: p(self.kt1_n_m) * (qr1 - z[0]),
            f2: p(self.kp1_n_m) * (z[0] - (z[4] + a * z[6])) + p(self.cp1_ns_m) * (z[1] - (z[5] + a * z[7])),
            f3: p(self.kt2_n_m) * (qr2 - z[2]),
            f4: p(self.kp2_n_m) * (z[2] - (z[4] - b * z[6])) + p(self.cp2_ns_m) * (z[3] - (z[5] - b * z[7])),
            f5: p(self.kc1_n_m) * ((z[4] + a1 * z[6]) - (z[8] + c * z[10]))
                + p(self.cc1_ns_m) * ((z[5] + a1 * z[7]) - (z[9] + c * z[11])),
            f6: p(self.kc2_n_m) * ((z[4] + b1 * z[6]) - (z[8] - d * z[10]))
                + p(self.cc2_ns_m) * ((z[5] + b1 * z[7]) - (z[9] - d * z[11])),
        }
    }

    /// The net force or moment on each degree of freedom [q_p1, q_p2, q_bc, φ, q_cc, θ] (N, N·m)
    /// of Eqs. 21–22, for the truck states `z` (the first 12 entries are used), road inputs `qr1`,
    /// `qr2` (m) and the seat's force on the cabin floor `seat_force_n` (two-way coupling only).
    #[inline(always)]
    pub fn generalized_forces<T: Real>(&self, z: &[T], qr1: T, qr2: T, seat_force_n: T) -> [T; 6] {
        let p = T::splat;
        let f = self.forces(z, qr1, qr2);
        let (mut body_f, mut body_m) = (f.f2 + f.f4, p(self.a_m) * f.f2 - p(self.b_m) * f.f4);
        let (mut cab_f, mut cab_m) = (f.f5 + f.f6, p(self.c_m) * f.f5 - p(self.d_m) * f.f6);
        if self.coupling == Coupling::TwoWay {
            body_f = body_f - (f.f5 + f.f6);
            body_m = body_m - (p(self.a1_m) * f.f5 + p(self.b1_m) * f.f6);
            cab_f = cab_f + seat_force_n;
            cab_m = cab_m - p(self.e_m) * seat_force_n;
        }
        [f.f1 - f.f2, f.f3 - f.f4, body_f, body_m, cab_f, cab_m]
    }

    /// The cabin floor point under the seat, q0 = z9 − e·z11 (q_cc − e·θ), and its rate q̇0, from
    /// the truck's states `z` (the first 12 entries are used; m, m/s). Given ż it gives q̇0, q̈0.
    #[inline(always)]
    pub fn floor_point<T: Real>(&self, z: &[T]) -> (T, T) {
        let e = T::splat(self.e_m);
        (z[8] - e * z[10], z[9] - e * z[11])
    }

    /// The cabin floor point under the seat, from the state and its derivative.
    #[inline(always)]
    pub fn floor(&self, z: &TruckState, z_dot: &TruckState) -> FloorMotion {
        let (q0_m, v0_m_s) = self.floor_point(z.as_slice());
        FloorMotion { q0_m, v0_m_s, a0_m_s2: self.floor_point(z_dot.as_slice()).1 }
    }
}
