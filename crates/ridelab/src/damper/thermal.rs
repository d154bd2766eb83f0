//! A lumped thermal model of the damper for the durability test (the paper's Fig. 8 shows the
//! fluid heating with no law or numbers; NOTES: "a lumped thermal model ... is needed").
//!
//! C·dT/dt = P − G·(T − T_amb): heat in is the power the damper dissipates, heat out is
//! convection to ambient. Defaults (engineering estimates, not from the paper):
//! - C = 470 J/K: about 0.8 kg of steel (490 J/(kg·K)) and 0.05 kg of silicone-oil ER fluid
//!   (≈ 1500 J/(kg·K)) for a damper of the printed size;
//! - G = 0.31 W/K: natural convection h ≈ 10 W/(m²·K) (handbook range 5–25) over the outer
//!   surface of a 50 mm × 200 mm cylinder (≈ 0.031 m²).
//!
//! The time constant C/G ≈ 25 min, so a 30 min test sees most of the warming.

use crate::error::{require_finite, require_positive, Result};
use serde::{Deserialize, Serialize};

/// Lumped thermal parameters of the damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ThermalModel {
    /// C, heat capacity of damper and fluid, J/K.
    pub heat_capacity_j_k: f64,
    /// G, thermal conductance to ambient, W/K.
    pub conductance_w_k: f64,
    /// T_amb, ambient temperature, °C.
    pub ambient_temp_c: f64,
    /// Fluid temperature at the start, °C.
    pub initial_temp_c: f64,
}

impl Default for ThermalModel {
    fn default() -> Self {
        Self { heat_capacity_j_k: 470.0, conductance_w_k: 0.31, ambient_temp_c: 25.0, initial_temp_c: 25.0 }
    }
}

impl ThermalModel {
    /// Checks the parameters; `p` is the scenario section.
    pub fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.heat_capacity_j_k"), self.heat_capacity_j_k)?;
        require_positive(&format!("{p}.conductance_w_k"), self.conductance_w_k)?;
        require_finite(&format!("{p}.ambient_temp_c"), self.ambient_temp_c)?;
        require_finite(&format!("{p}.initial_temp_c"), self.initial_temp_c)
    }

    /// Temperature after `dt_s` with constant dissipated power `power_w`: the exact solution
    /// T_ss + (T − T_ss)·exp(−G·dt/C), T_ss = T_amb + P/G.
    #[inline]
    pub fn step(&self, temp_c: f64, power_w: f64, dt_s: f64) -> f64 {
        let t_ss = self.ambient_temp_c + power_w / self.conductance_w_k;
        t_ss + (temp_c - t_ss) * (-self.conductance_w_k * dt_s / self.heat_capacity_j_k).exp()
    }

    /// The time constant C/G, s.
    pub fn time_constant_s(&self) -> f64 {
        self.heat_capacity_j_k / self.conductance_w_k
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn constant_power_approaches_the_closed_form() {
        let m = ThermalModel::default();
        let (p, dt) = (7.0, 0.5);
        let mut t = m.initial_temp_c;
        for _ in 0..3600 {
            t = m.step(t, p, dt);
        }
        let exact = m.ambient_temp_c + p / m.conductance_w_k * (1.0 - (-1800.0 / m.time_constant_s()).exp());
        assert_relative_eq!(t, exact, max_relative = 1e-10);
    }

    #[test]
    fn energy_is_conserved() {
        // Heat in = heat stored + heat convected, the convected heat integrated independently by
        // the trapezoid rule over the temperature history with a varying power.
        let m = ThermalModel::default();
        let dt = 0.01;
        let (mut t, mut heat_in, mut heat_out) = (m.initial_temp_c, 0.0, 0.0);
        for i in 0..200_000 {
            let p = 5.0 + 4.0 * (i as f64 * dt * 0.01).sin();
            let t1 = m.step(t, p, dt);
            heat_in += p * dt;
            heat_out += 0.5 * m.conductance_w_k * ((t - m.ambient_temp_c) + (t1 - m.ambient_temp_c)) * dt;
            t = t1;
        }
        let stored = m.heat_capacity_j_k * (t - m.initial_temp_c);
        assert_relative_eq!(heat_in, stored + heat_out, max_relative = 1e-6);
    }
}
