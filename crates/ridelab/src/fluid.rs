//! The electrorheological fluid: the Bingham model of the paper's Section 2.1.

use crate::error::{require_finite, require_non_negative, require_positive, Result};
use serde::{Deserialize, Serialize};

/// A Bingham ER fluid, Eq. 1: τ = η·γ̇ + τ_y(E), τ_y(E) = α·E^χ, with E in kV/mm.
///
/// Temperature enters through two exponential laws around a reference temperature T_ref:
/// η(T) = η_ref·exp(−β·(T − T_ref)) and τ_y(E, T) = α·E^χ·exp(κ·(T − T_ref)).
///
/// The paper gives no law. The fluid stays at T_ref, so its properties are constant, in every
/// experiment except the durability test, whose thermal model warms it. There β defaults to
/// 0.015 1/K: silicone oils (the ER fluid's carrier) have a viscosity–temperature coefficient
/// VTC = 1 − η(99 °C)/η(38 °C) ≈ 0.6, i.e. β = ln(1/0.4)/61 K ≈ 0.015 1/K. κ defaults to 0 (no
/// change of yield stress): reported trends for ER fluids go either way.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BinghamFluid {
    /// α of Eq. 1, Pa at 1 kV/mm (paper: 35.19 Pa).
    pub alpha_pa: f64,
    /// χ of Eq. 1, dimensionless (paper: 1.5).
    pub chi: f64,
    /// η_ref, the viscosity at the reference temperature, Pa·s (paper: 0.0027 Pa·s, the base oil).
    pub viscosity_pa_s: f64,
    /// T_ref, the temperature at which α, χ and η_ref hold, °C (paper: 25 °C).
    pub reference_temp_c: f64,
    /// β, the relative fall of viscosity per kelvin, 1/K (0 = constant viscosity).
    pub viscosity_temp_coeff_per_k: f64,
    /// κ, the relative change of yield stress per kelvin, 1/K (0 = constant yield stress).
    pub yield_temp_coeff_per_k: f64,
}

impl Default for BinghamFluid {
    fn default() -> Self {
        Self {
            alpha_pa: 35.19,
            chi: 1.5,
            viscosity_pa_s: 0.0027,
            reference_temp_c: 25.0,
            viscosity_temp_coeff_per_k: 0.015,
            yield_temp_coeff_per_k: 0.0,
        }
    }
}

impl BinghamFluid {
    /// Checks every parameter; `prefix` is the scenario section (`fluid`).
    pub fn validate(&self, prefix: &str) -> Result<()> {
        require_positive(&format!("{prefix}.alpha_pa"), self.alpha_pa)?;
        require_positive(&format!("{prefix}.chi"), self.chi)?;
        require_positive(&format!("{prefix}.viscosity_pa_s"), self.viscosity_pa_s)?;
        require_finite(&format!("{prefix}.reference_temp_c"), self.reference_temp_c)?;
        require_non_negative(
            &format!("{prefix}.viscosity_temp_coeff_per_k"),
            self.viscosity_temp_coeff_per_k,
        )?;
        require_finite(&format!("{prefix}.yield_temp_coeff_per_k"), self.yield_temp_coeff_per_k)
    }

    /// Yield stress τ_y(E) = α·E^χ at the reference temperature, Pa (Eq. 1). `field_kv_mm` ≥ 0.
    pub fn yield_stress_pa(&self, field_kv_mm: f64) -> f64 {
        self.alpha_pa * field_kv_mm.max(0.0).powf(self.chi)
    }

    /// Viscosity η(T), Pa·s.
    pub fn viscosity_at(&self, temp_c: f64) -> f64 {
        self.viscosity_pa_s * self.viscosity_ratio(temp_c)
    }

    /// η(T)/η_ref: how much the viscous damping has changed from the reference temperature.
    pub fn viscosity_ratio(&self, temp_c: f64) -> f64 {
        (-self.viscosity_temp_coeff_per_k * (temp_c - self.reference_temp_c)).exp()
    }

    /// τ_y(E, T)/τ_y(E, T_ref): how much the yield stress has changed from the reference.
    pub fn yield_ratio(&self, temp_c: f64) -> f64 {
        (self.yield_temp_coeff_per_k * (temp_c - self.reference_temp_c)).exp()
    }

    /// Shear stress of Eq. 1 in the flowing (post-yield) regime, Pa; the yield stress opposes the
    /// sign of the shear rate, so the stress is odd in the shear rate.
    pub fn shear_stress_pa(&self, shear_rate_1_s: f64, field_kv_mm: f64, temp_c: f64) -> f64 {
        self.viscosity_at(temp_c) * shear_rate_1_s
            + self.yield_stress_pa(field_kv_mm) * self.yield_ratio(temp_c) * shear_rate_1_s.signum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn yield_stress_is_the_printed_power_law() {
        let f = BinghamFluid::default();
        // 35.19 · 4^1.5 = 35.19 · 8
        assert_relative_eq!(f.yield_stress_pa(4.0), 281.52, max_relative = 1e-12);
        assert_eq!(f.yield_stress_pa(0.0), 0.0);
    }

    #[test]
    fn viscosity_is_constant_at_the_reference_and_falls_when_warm() {
        let mut f = BinghamFluid::default();
        assert_eq!(f.viscosity_at(f.reference_temp_c), f.viscosity_pa_s);
        assert!(f.viscosity_at(60.0) < f.viscosity_pa_s);
        f.viscosity_temp_coeff_per_k = 0.0;
        assert_eq!(f.viscosity_at(80.0), f.viscosity_pa_s);
        f.viscosity_temp_coeff_per_k = 0.02;
        assert_relative_eq!(f.viscosity_ratio(25.0 + 50.0), (-1.0f64).exp(), max_relative = 1e-12);
    }

    #[test]
    fn shear_stress_is_odd_in_shear_rate() {
        let f = BinghamFluid::default();
        let s = f.shear_stress_pa(100.0, 3.0, 25.0);
        assert_relative_eq!(s, 0.27 + 35.19 * 3f64.powf(1.5), max_relative = 1e-12);
        assert_relative_eq!(f.shear_stress_pa(-100.0, 3.0, 25.0), -s, max_relative = 1e-12);
    }

    #[test]
    fn negative_viscosity_is_rejected_by_name() {
        let f = BinghamFluid { viscosity_pa_s: -1.0, ..Default::default() };
        let e = f.validate("fluid").unwrap_err().to_string();
        assert_eq!(e, "fluid.viscosity_pa_s must be > 0, got -1");
    }
}
