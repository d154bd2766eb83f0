//! The paper's driver: a rigid mass m2 on the cushion (Eq. 9).

use super::interface::{Cushion, Occupant};
use nalgebra::Vector2;

/// A rigid occupant of mass m2: state [q2, q̇2] (m, m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidOccupant {
    mass_kg: f64,
    inverse_mass: f64,
}

impl RigidOccupant {
    /// An occupant of `mass_kg` (> 0).
    pub fn new(mass_kg: f64) -> Self {
        Self { mass_kg, inverse_mass: 1.0 / mass_kg }
    }

    /// The built-in `rigid` at its reference mass of 1 kg
    /// ([`AnyOccupant::for_driver`](super::AnyOccupant::for_driver) gives it the driver's).
    pub fn build<I: ?Sized>(_: &I) -> crate::error::Result<Self> {
        Ok(Self::new(1.0))
    }

    /// The same occupant with its mass times `factor`.
    pub fn scaled(&self, factor: f64) -> Self {
        Self::new(self.mass_kg * factor)
    }

    /// Its one mass, kg, all of it fixed to the cushion.
    pub fn masses_kg(&self) -> &[f64] {
        std::slice::from_ref(&self.mass_kg)
    }

    /// A rigid occupant has no massless contact point: `None`.
    pub fn massless_contact_damping_ns_m(&self) -> Option<f64> {
        None
    }

    /// The response on any support: the mass itself, moving with the cushion, no head.
    pub fn response(
        &self,
        _freq_hz: f64,
        _support: super::lumped::Support,
    ) -> crate::error::Result<super::lumped::Response> {
        use nalgebra::Complex;
        Ok(super::lumped::Response {
            apparent_mass_kg: Complex::new(self.mass_kg, 0.0),
            contact: Complex::new(1.0, 0.0),
            head: None,
        })
    }
}

impl Occupant for RigidOccupant {
    type State = Vector2<f64>;

    fn mass_kg(&self) -> f64 {
        self.mass_kg
    }

    #[inline(always)]
    fn contact(&self, s: &Vector2<f64>, _: f64, _: f64, _: &Cushion) -> (f64, f64) {
        (s[0], s[1])
    }

    /// m2·q̈2 = −k2·(q2 − q1) − c2·(q̇2 − q̇1) (Eq. 9).
    #[inline(always)]
    fn derivative(&self, s: &Vector2<f64>, q1: f64, v1: f64, cushion: &Cushion) -> (Vector2<f64>, f64) {
        let f = cushion.force_n(s[0] - q1, s[1] - v1);
        (Vector2::new(s[1], -f * self.inverse_mass), f)
    }

    #[inline(always)]
    fn contact_accel(&self, ds: &Vector2<f64>, _: f64, _: f64, _: &Cushion) -> f64 {
        ds[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stretched_cushion_pulls_the_occupant_down_and_the_frame_up() {
        let o = RigidOccupant::new(50.0);
        let c = Cushion { stiffness_n_m: 8000.0, damping_ns_m: 150.0 };
        let (ds, on_frame) = o.derivative(&Vector2::new(0.01, 0.0), 0.0, 0.0, &c);
        assert_eq!(on_frame, 80.0);
        assert_eq!(o.contact_accel(&ds, 0.0, 0.0, &c), -80.0 / 50.0);
    }
}
