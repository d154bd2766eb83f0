//! The truck as simulated: Eqs. 21–22 with the inverse masses and inertias cached.

use super::config::{Coupling, TruckConfig, TruckState};
use crate::lanes::Real;

/// The truck of a [`TruckConfig`], ready to integrate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truck {
    /// Its parameters (Table 1).
    pub config: TruckConfig,
    /// 1/m_p1, 1/m_p2, 1/m_b, 1/J_b, 1/m_c, 1/J_c: the hot loop multiplies.
    inverse: [f64; 6],
}

impl Truck {
    /// The truck of `config`.
    pub fn new(config: TruckConfig) -> Self {
        let c = &config;
        let inverse = [c.mp1_kg, c.mp2_kg, c.mb_kg, c.jb_kg_m2, c.mc_kg, c.jc_kg_m2].map(|m| 1.0 / m);
        Self { config, inverse }
    }

    /// ż of Eqs. 21–22 for road inputs `qr1`, `qr2` (m) under the front and rear tyres and the
    /// seat's force on the cabin floor `seat_force_n` (N; felt only with two-way coupling).
    #[inline(always)]
    pub fn derivative(&self, z: &TruckState, qr1: f64, qr2: f64, seat_force_n: f64) -> TruckState {
        TruckState::from(self.slope(z.as_slice(), qr1, qr2, seat_force_n))
    }

    /// [`derivative`](Self::derivative) over any [`Real`] (one ride's `f64`, or lanes of rides):
    /// ż of the twelve states `z` (the first 12 entries are used).
    #[inline(always)]
    pub fn slope<T: Real>(&self, z: &[T], qr1: T, qr2: T, seat_force_n: T) -> [T; 12] {
        let inv = self.inverse.map(T::splat);
        let g = self.config.generalized_forces(z, qr1, qr2, seat_force_n);
        [
            z[1],
            g[0] * inv[0],
            z[3],
            g[1] * inv[1],
            z[5],
            g[2] * inv[2],
            z[7],
            g[3] * inv[3],
            z[9],
            g[4] * inv[4],
            z[11],
            g[5] * inv[5],
        ]
    }

    /// Whether the seat's force on the cabin floor moves the truck (two-way coupling). With the
    /// paper's one-way coupling it does not, and the truck can be integrated once for any number
    /// of seats ([`FloorTrack`](crate::sim::FloorTrack), the batched kernel's floors).
    pub fn feels_seat(&self) -> bool {
        self.config.coupling == Coupling::TwoWay
    }

    /// The cabin floor point under the seat, q0 = z9 − e·z11, and its rate q̇0 (m, m/s); given
    /// ż, q̇0 and q̈0.
    #[inline(always)]
    pub fn floor_point(&self, z: &TruckState) -> (f64, f64) {
        self.config.floor_point(z.as_slice())
    }
}
