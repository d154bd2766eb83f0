//! The cylindrical ER damper of the paper's Section 2.2 (Eqs. 2–8) and its inverse (Eq. 19).

pub mod thermal;

use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::fluid::BinghamFluid;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Geometry of the damper (paper, Section 2.2: gap 1 mm, electrode length 120 mm, rod 11 mm,
/// piston 30 mm, inner cylinder 36 mm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DamperGeometry {
    /// h, the electrode gap, m.
    pub gap_m: f64,
    /// L, the electrode length, m.
    pub electrode_length_m: f64,
    /// b, the electrode width, m. The paper does not print it; the default is the circumference
    /// at the middle of the annular gap, π·(D_inner + h) = π·0.037 m.
    pub electrode_width_m: f64,
    /// Piston diameter, m (A_p = π·D²/4).
    pub piston_diameter_m: f64,
    /// Piston rod diameter, m (A_r = π·D²/4).
    pub rod_diameter_m: f64,
    /// Inner cylinder (inner electrode) diameter, m.
    pub inner_cylinder_diameter_m: f64,
}

impl Default for DamperGeometry {
    fn default() -> Self {
        Self {
            gap_m: 1.0e-3,
            electrode_length_m: 0.120,
            electrode_width_m: PI * (0.036 + 1.0e-3),
            piston_diameter_m: 0.030,
            rod_diameter_m: 0.011,
            inner_cylinder_diameter_m: 0.036,
        }
    }
}

impl DamperGeometry {
    /// A_p, piston area, m².
    pub fn piston_area_m2(&self) -> f64 {
        PI * self.piston_diameter_m.powi(2) / 4.0
    }
    /// A_r, rod area, m².
    pub fn rod_area_m2(&self) -> f64 {
        PI * self.rod_diameter_m.powi(2) / 4.0
    }
    /// A_p − A_r, the annular area that pushes fluid through the electrode duct, m².
    pub fn annulus_area_m2(&self) -> f64 {
        self.piston_area_m2() - self.rod_area_m2()
    }
    fn validate(&self, p: &str) -> Result<()> {
        require_positive(&format!("{p}.gap_m"), self.gap_m)?;
        require_positive(&format!("{p}.electrode_length_m"), self.electrode_length_m)?;
        require_positive(&format!("{p}.electrode_width_m"), self.electrode_width_m)?;
        require_positive(&format!("{p}.piston_diameter_m"), self.piston_diameter_m)?;
        require_positive(&format!("{p}.rod_diameter_m"), self.rod_diameter_m)?;
        require_positive(&format!("{p}.inner_cylinder_diameter_m"), self.inner_cylinder_diameter_m)?;
        if self.rod_diameter_m >= self.piston_diameter_m {
            return Err(Error::invalid(
                format!("{p}.rod_diameter_m"),
                format!("< {p}.piston_diameter_m ({})", self.piston_diameter_m),
                self.rod_diameter_m,
            ));
        }
        Ok(())
    }
}

/// Initial state of the accumulator gas (Eq. 3). The paper gives none of these; the defaults
/// (20 cm³ of nitrogen at 1 MPa, adiabatic n = 1.4) are an assumption for the design mode only.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GasState {
    /// V_0, initial gas volume, m³.
    pub volume_m3: f64,
    /// P_0, initial gas pressure, Pa.
    pub pressure_pa: f64,
    /// n, the ratio of specific heats (polytropic index), dimensionless.
    pub polytropic_index: f64,
}

impl Default for GasState {
    fn default() -> Self {
        Self { volume_m3: 20.0e-6, pressure_pa: 1.0e6, polytropic_index: 1.4 }
    }
}

/// Where k_e and c_e of Eq. 7 come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ParameterMode {
    /// The identified values of Section 4.1 (k_e = 1114.86 N/m, c_e = 1429.84 N·s/m).
    #[default]
    Identified,
    /// From geometry, fluid viscosity and gas state: k_e = A_r²/C_g (Eqs. 3, 5, 6),
    /// c_e = (A_p − A_r)²·R_e (Eqs. 2, 6).
    Design,
}

/// Scenario section of the damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DamperConfig {
    /// `identified` (the paper's Section 4.1 values, default) or `design` (from geometry).
    pub parameter_mode: ParameterMode,
    /// k_e, identified gas-spring stiffness, N/m (used in `identified` mode).
    pub ke_n_m: f64,
    /// c_e, identified viscous damping at the fluid's reference temperature, N·s/m
    /// (used in `identified` mode).
    pub ce_ns_m: f64,
    /// Upper end of the high-voltage amplifier's range, kV/mm (paper: 5).
    pub field_max_kv_mm: f64,
    /// Multiplies the controllable force of Eq. 8 (1 = as printed). For a damper whose measured
    /// force differs from Eq. 8; never changed by ridelab itself.
    pub er_force_scale: f64,
    pub geometry: DamperGeometry,
    pub gas: GasState,
}

impl Default for DamperConfig {
    fn default() -> Self {
        Self {
            parameter_mode: ParameterMode::Identified,
            ke_n_m: 1114.86,
            ce_ns_m: 1429.84,
            field_max_kv_mm: 5.0,
            er_force_scale: 1.0,
            geometry: DamperGeometry::default(),
            gas: GasState::default(),
        }
    }
}

impl DamperConfig {
    /// Checks every parameter; `p` is the scenario section (`damper`).
    pub fn validate(&self, p: &str) -> Result<()> {
        require_non_negative(&format!("{p}.ke_n_m"), self.ke_n_m)?;
        require_non_negative(&format!("{p}.ce_ns_m"), self.ce_ns_m)?;
        require_positive(&format!("{p}.field_max_kv_mm"), self.field_max_kv_mm)?;
        require_non_negative(&format!("{p}.er_force_scale"), self.er_force_scale)?;
        self.geometry.validate(&format!("{p}.geometry"))?;
        require_positive(&format!("{p}.gas.volume_m3"), self.gas.volume_m3)?;
        require_positive(&format!("{p}.gas.pressure_pa"), self.gas.pressure_pa)?;
        require_positive(&format!("{p}.gas.polytropic_index"), self.gas.polytropic_index)
    }
}

/// The field that realises a demanded controllable force (Eq. 19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldCommand {
    /// The field to apply, within [0, field_max], kV/mm.
    pub field_kv_mm: f64,
    /// True when the demand needed more than the amplifier's maximum field.
    pub saturated: bool,
}

/// The ER damper model, resolved from its configuration and fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErDamper {
    pub geometry: DamperGeometry,
    pub fluid: BinghamFluid,
    pub gas: GasState,
    /// k_e of Eq. 7, N/m.
    pub ke_n_m: f64,
    /// c_e of Eq. 7 at the fluid's reference temperature, N·s/m.
    pub ce_ns_m: f64,
    /// Maximum field, kV/mm.
    pub field_max_kv_mm: f64,
    /// F_ER = force_coeff·E^χ: 2·(A_p − A_r)·(L/h)·α·scale, N/(kV/mm)^χ (Eq. 8).
    force_coeff_n: f64,
}

impl ErDamper {
    /// Builds the damper; k_e and c_e follow `config.parameter_mode`.
    pub fn new(config: &DamperConfig, fluid: &BinghamFluid) -> Self {
        let mut d = Self {
            geometry: config.geometry,
            fluid: *fluid,
            gas: config.gas,
            ke_n_m: config.ke_n_m,
            ce_ns_m: config.ce_ns_m,
            field_max_kv_mm: config.field_max_kv_mm,
            force_coeff_n: 0.0,
        };
        d.force_coeff_n = 2.0 * d.geometry.annulus_area_m2() * d.geometry.electrode_length_m
            / d.geometry.gap_m
            * fluid.alpha_pa
            * config.er_force_scale;
        if config.parameter_mode == ParameterMode::Design {
            d.ke_n_m = d.design_stiffness_n_m();
            d.ce_ns_m = d.design_damping_ns_m(fluid.viscosity_pa_s);
        }
        d
    }

    /// R_e = 12·η·L/(b·h³), flow resistance of the duct with no field, Pa·s/m³ (Eq. 2).
    pub fn flow_resistance(&self, viscosity_pa_s: f64) -> f64 {
        let g = &self.geometry;
        12.0 * viscosity_pa_s * g.electrode_length_m / (g.electrode_width_m * g.gap_m.powi(3))
    }

    /// C_g = V_0/(P_0·n), compliance of the gas, m³/Pa (Eq. 3).
    pub fn gas_compliance(&self) -> f64 {
        self.gas.volume_m3 / (self.gas.pressure_pa * self.gas.polytropic_index)
    }

    /// ΔP_ER = 2·(L/h)·α·E^χ, pressure drop due to the field, Pa (Eq. 4).
    pub fn er_pressure_drop_pa(&self, field_kv_mm: f64) -> f64 {
        2.0 * self.geometry.electrode_length_m / self.geometry.gap_m * self.fluid.yield_stress_pa(field_kv_mm)
    }

    /// Rate of the lower chamber's fluid volume q̇_d = −A_r·V_p, m³/s (Eq. 5).
    pub fn chamber_volume_rate(&self, piston_velocity_m_s: f64) -> f64 {
        -self.geometry.rod_area_m2() * piston_velocity_m_s
    }

    /// Damper force of the bond-graph model, N (Eq. 6), for the chamber volume q_d (m³),
    /// piston velocity V_p (m/s), field E (kV/mm) and fluid viscosity (Pa·s).
    pub fn bond_graph_force(
        &self,
        chamber_volume_m3: f64,
        piston_velocity_m_s: f64,
        field_kv_mm: f64,
        viscosity_pa_s: f64,
    ) -> f64 {
        let g = &self.geometry;
        let an = g.annulus_area_m2();
        -g.rod_area_m2() / self.gas_compliance() * chamber_volume_m3
            + an * an * self.flow_resistance(viscosity_pa_s) * piston_velocity_m_s
            + an * piston_velocity_m_s.signum() * self.er_pressure_drop_pa(field_kv_mm)
    }

    /// k_e = A_r²/C_g from Eqs. 5–6 (q_d = −A_r·X_p), N/m.
    pub fn design_stiffness_n_m(&self) -> f64 {
        self.geometry.rod_area_m2().powi(2) / self.gas_compliance()
    }

    /// c_e = (A_p − A_r)²·R_e from Eq. 6, N·s/m.
    pub fn design_damping_ns_m(&self, viscosity_pa_s: f64) -> f64 {
        self.geometry.annulus_area_m2().powi(2) * self.flow_resistance(viscosity_pa_s)
    }

    /// c_e at fluid temperature `temp_c`: the reference c_e scaled by η(T)/η_ref, N·s/m.
    pub fn damping_at(&self, temp_c: f64) -> f64 {
        self.ce_ns_m * self.fluid.viscosity_ratio(temp_c)
    }

    /// The damper's parameters with the fluid at `temp_c`: c_e scaled by η(T)/η_ref and the
    /// controllable force by τ_y(T)/τ_y(T_ref).
    pub fn at_temperature(&self, temp_c: f64) -> Self {
        Self {
            ce_ns_m: self.damping_at(temp_c),
            force_coeff_n: self.force_coeff_n * self.fluid.yield_ratio(temp_c),
            ..*self
        }
    }

    /// Power the damper dissipates at relative velocity `v_rel` with field E, W: the viscous
    /// and controllable forces times the velocity (the gas spring stores, it does not dissipate).
    #[inline(always)]
    pub fn dissipated_power_w(&self, v_rel_m_s: f64, field_kv_mm: f64) -> f64 {
        (self.ce_ns_m * v_rel_m_s + self.controllable_force_n(field_kv_mm) * v_rel_m_s.signum()) * v_rel_m_s
    }

    /// Magnitude of the controllable force F_ER = 2·(A_p − A_r)·(L/h)·α·E^χ, N (Eq. 8).
    #[inline]
    pub fn controllable_force_n(&self, field_kv_mm: f64) -> f64 {
        let e = field_kv_mm.max(0.0);
        // χ = 1.5 (the paper's) without the general power: E·√E.
        let p = if self.fluid.chi == 1.5 { e * e.sqrt() } else { e.powf(self.fluid.chi) };
        self.force_coeff_n * p
    }

    /// The largest controllable force, at the amplifier's maximum field, N.
    pub fn max_controllable_force_n(&self) -> f64 {
        self.controllable_force_n(self.field_max_kv_mm)
    }

    /// Reduced damper force F_d = k_e·X_p + c_e·V_p + F_ER·sgn(V_p), N (Eqs. 7–8), at the
    /// reference temperature.
    pub fn force_n(&self, displacement_m: f64, velocity_m_s: f64, field_kv_mm: f64) -> f64 {
        self.ke_n_m * displacement_m
            + self.ce_ns_m * velocity_m_s
            + self.controllable_force_n(field_kv_mm) * velocity_m_s.signum()
    }

    /// Field for a demanded controllable force magnitude (Eq. 19, exponent 1/χ), limited to
    /// [0, field_max]; `saturated` tells when the demand was beyond the maximum.
    /// A negative or NaN demand gives zero field (nothing a damper can do).
    pub fn field_for_force(&self, force_n: f64) -> FieldCommand {
        if force_n.is_nan() || force_n <= 0.0 || self.force_coeff_n <= 0.0 {
            return FieldCommand { field_kv_mm: 0.0, saturated: false };
        }
        if force_n >= self.max_controllable_force_n() {
            return FieldCommand {
                field_kv_mm: self.field_max_kv_mm,
                saturated: force_n > self.max_controllable_force_n(),
            };
        }
        let r = force_n / self.force_coeff_n;
        let e = if self.fluid.chi == 1.5 { (r * r).cbrt() } else { r.powf(1.0 / self.fluid.chi) };
        if e > self.field_max_kv_mm {
            FieldCommand { field_kv_mm: self.field_max_kv_mm, saturated: true }
        } else {
            FieldCommand { field_kv_mm: e, saturated: false }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn paper() -> ErDamper {
        ErDamper::new(&DamperConfig::default(), &BinghamFluid::default())
    }

    #[test]
    fn controllable_force_at_5_kv_mm_is_under_60_n() {
        // Hand computation: (π/4)(0.030² − 0.011²) = 6.1183e-4 m²; 2·120·35.19·5^1.5 = 94 424 Pa.
        let d = paper();
        let an = std::f64::consts::PI / 4.0 * (0.030f64.powi(2) - 0.011f64.powi(2));
        let dp = 2.0 * 120.0 * 35.19 * 5f64.powf(1.5);
        assert_relative_eq!(d.max_controllable_force_n(), an * dp, max_relative = 1e-12);
        assert!(d.max_controllable_force_n() < 60.0 && d.max_controllable_force_n() > 55.0);
    }

    #[test]
    fn field_inversion_round_trips_and_flags_saturation() {
        let d = paper();
        for e in [0.1, 0.5, 1.0, 2.5, 4.99] {
            let cmd = d.field_for_force(d.controllable_force_n(e));
            assert_relative_eq!(cmd.field_kv_mm, e, max_relative = 1e-12);
            assert!(!cmd.saturated);
        }
        let cmd = d.field_for_force(1000.0);
        assert_eq!(cmd.field_kv_mm, 5.0);
        assert!(cmd.saturated);
        assert_eq!(d.field_for_force(-3.0).field_kv_mm, 0.0);
        assert_eq!(d.field_for_force(f64::NAN).field_kv_mm, 0.0);
    }

    #[test]
    fn bond_graph_reduces_to_eq7_in_design_mode() {
        // Integrating Eq. 5 from q_d = 0 at X_p = 0 gives q_d = −A_r·X_p; Eq. 6 must then equal
        // Eq. 7 with the design-mode k_e and c_e.
        let cfg = DamperConfig { parameter_mode: ParameterMode::Design, ..Default::default() };
        let fluid = BinghamFluid::default();
        let d = ErDamper::new(&cfg, &fluid);
        let (x, v, e) = (0.012, -0.15, 3.0);
        let qd = d.chamber_volume_rate(1.0) * x;
        let f6 = d.bond_graph_force(qd, v, e, fluid.viscosity_pa_s);
        assert_relative_eq!(f6, d.force_n(x, v, e), max_relative = 1e-12);
    }

    #[test]
    fn design_damping_from_base_oil_is_far_below_identified() {
        // R_e by hand: 12·0.0027·0.12/(π·0.037·1e-9) Pa·s/m³.
        let d = paper();
        let re = 12.0 * 0.0027 * 0.12 / (std::f64::consts::PI * 0.037 * 1e-9);
        assert_relative_eq!(d.flow_resistance(0.0027), re, max_relative = 1e-12);
        let ce = d.design_damping_ns_m(0.0027);
        assert!(ce < 20.0, "design c_e {ce}");
        assert_eq!(d.ce_ns_m, 1429.84);
    }

    #[test]
    fn rod_wider_than_piston_is_an_error() {
        let mut cfg = DamperConfig::default();
        cfg.geometry.rod_diameter_m = 0.04;
        let e = cfg.validate("damper").unwrap_err().to_string();
        assert!(
            e.starts_with("damper.geometry.rod_diameter_m must be < damper.geometry.piston_diameter_m"),
            "{e}"
        );
    }
}
