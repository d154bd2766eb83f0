//! An air spring on an ideal levelling valve (`seat.spring.model = "air"`): a closed volume of
//! gas under an effective area, compressed polytropically.
//!
//! The valve has restored the ride height, so the static absolute pressure carries the load of
//! the run: p_s = p_atm + M·g/A, M the seat frame and its load (the driver or the test mass).
//! About that height the gas follows p·Vⁿ = const, V = V0 + A·x, so the force on the frame is
//! F(x) = A·p_s·((V0/(V0 + A·x))ⁿ − 1): x > 0 extends the spring, lowers the pressure and pulls
//! the frame back. Its small-amplitude stiffness is n·p_s·A²/V0.
//!
//! Left out: the valve's own dynamics (it levels between rides, not during one), the change of
//! the bellows' effective area with height, and heat exchange beyond the one index n.

use super::spring::{Spring, SpringConfig, SpringInputs};
use crate::error::Result;

/// Standard gravity, m/s² (ISO 80000-3).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// An air spring carrying a given mass at its ride height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirSpring {
    /// A, m².
    pub effective_area_m2: f64,
    /// V0, m³.
    pub volume_m3: f64,
    /// n.
    pub polytropic_index: f64,
    /// p_atm, Pa.
    pub atmospheric_pa: f64,
    /// p_s, the static absolute pressure, Pa.
    pub static_pa: f64,
}

impl AirSpring {
    /// The spring of `cfg` carrying `mass_kg` (the seat frame and its load).
    pub fn new(cfg: &SpringConfig, mass_kg: f64) -> Self {
        Self {
            effective_area_m2: cfg.effective_area_m2,
            volume_m3: cfg.volume_m3,
            polytropic_index: cfg.polytropic_index,
            atmospheric_pa: cfg.atmospheric_pa,
            static_pa: 0.0,
        }
        .carrying(mass_kg)
    }

    /// The built-in `air` of `[seat.spring]`.
    pub fn build(inputs: &SpringInputs) -> Result<Self> {
        Ok(Self::new(inputs.config, inputs.carried_mass_kg))
    }

    /// The volume V0 (m³) that gives the air spring of `cfg` the small-amplitude stiffness
    /// `stiffness_n_m` (N/m) while it carries `mass_kg`: V0 = n·p_s·A²/k, p_s = p_atm + m·g/A.
    pub fn volume_for_stiffness_m3(cfg: &SpringConfig, mass_kg: f64, stiffness_n_m: f64) -> f64 {
        let a = cfg.effective_area_m2;
        let static_pa = cfg.atmospheric_pa + mass_kg * STANDARD_GRAVITY_M_S2 / a;
        cfg.polytropic_index * static_pa * a * a / stiffness_n_m
    }

    /// The absolute pressure at the travel `x_m`, Pa: p_s·(V0/(V0 + A·x))ⁿ.
    pub fn pressure_pa(&self, x_m: f64) -> f64 {
        let v = self.volume_m3 + self.effective_area_m2 * x_m;
        self.static_pa * (self.volume_m3 / v).powf(self.polytropic_index)
    }
}

impl Spring for AirSpring {
    /// A·(p_s − p(x)), on the floor; the frame feels A·(p(x) − p_s).
    #[inline(always)]
    fn force_n(&self, x_m: f64) -> f64 {
        self.effective_area_m2 * (self.static_pa - self.pressure_pa(x_m))
    }
    fn stiffness_n_m(&self) -> f64 {
        self.polytropic_index * self.static_pa * self.effective_area_m2.powi(2) / self.volume_m3
    }
    fn carrying(&self, mass_kg: f64) -> Self {
        let static_pa = self.atmospheric_pa + mass_kg * STANDARD_GRAVITY_M_S2 / self.effective_area_m2;
        Self { static_pa, ..*self }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spring() -> AirSpring {
        AirSpring::new(&SpringConfig::default(), 70.0)
    }

    #[test]
    fn the_force_is_the_polytropic_law_and_restores() {
        let s = spring();
        // p·Vⁿ is the same at every travel (the closed gas), and p_s carries the load.
        let pv = |x: f64| s.pressure_pa(x) * (s.volume_m3 + s.effective_area_m2 * x).powf(s.polytropic_index);
        for x in [-0.05, -0.01, 0.0, 0.02, 0.05] {
            assert!((pv(x) / pv(0.0) - 1.0).abs() < 1e-13, "{x}");
            let frame = -s.force_n(x);
            assert!(x == 0.0 && frame == 0.0 || frame * x < 0.0, "restores at {x}: {frame}");
        }
        let load = (s.static_pa - s.atmospheric_pa) * s.effective_area_m2;
        assert!((load - 70.0 * STANDARD_GRAVITY_M_S2).abs() < 1e-9);
        // Compressing is stiffer than extending (the hardening of a gas spring).
        assert!(-s.force_n(-0.04) > s.force_n(0.04));
    }

    #[test]
    fn the_small_amplitude_stiffness_is_n_ps_a2_over_v0() {
        let s = spring();
        let h = 1e-6;
        let slope = (s.force_n(h) - s.force_n(-h)) / (2.0 * h);
        let k = s.polytropic_index * s.static_pa * s.effective_area_m2.powi(2) / s.volume_m3;
        assert!((slope / k - 1.0).abs() < 1e-8, "{slope} vs {k}");
        assert_eq!(s.stiffness_n_m(), k);
        // About the paper's k_s at 20 + 50 kg with the defaults, and stiffer under a heavier load.
        assert!((k / 6300.0 - 1.0).abs() < 0.01, "{k}");
        assert!(s.carrying(120.0).stiffness_n_m() > k);
    }

    #[test]
    fn the_volume_for_a_stiffness_gives_that_stiffness_by_the_slope_of_the_force() {
        let cfg = SpringConfig { model: super::super::SpringModel::Air, ..SpringConfig::default() };
        let v0 = AirSpring::volume_for_stiffness_m3(&cfg, 70.0, 6300.0);
        let s = AirSpring::new(&SpringConfig { volume_m3: v0, ..cfg }, 70.0);
        let h = 1e-6;
        let slope = (s.force_n(h) - s.force_n(-h)) / (2.0 * h);
        assert!((slope / 6300.0 - 1.0).abs() < 1e-8, "{slope}");
    }
}
