//! The damper's scenario section: geometry, accumulator gas, where k_e and c_e come from.

use super::kind::DamperModel;
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::fluid::BinghamFluid;
use crate::registry::HasSection;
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

impl ParameterMode {
    /// Its name as the scenario file spells it (`damper.parameter_mode`).
    pub fn name(self) -> &'static str {
        match self {
            ParameterMode::Identified => "identified",
            ParameterMode::Design => "design",
        }
    }
}

damper_models!(__sectioned!(__section (
    /// Scenario section of the damper: the seat's damper, the ER damper's keys (which describe
    /// it whichever damper runs), and each built-in damper's own section.
    pub struct DamperConfig ("damper", context ()): Debug, Clone, PartialEq {
        /// The seat's damper: `er` (the paper's, default), `mr-spencer`, `mr-tanh`, `table` (a
        /// dyno table) or `linear` (the ER damper with the field off). The ER keys below describe the ER damper whichever
        /// runs.
        pub model: DamperModel = DamperModel::Er,
        /// `identified` (the paper's Section 4.1 values, default) or `design` (from geometry).
        pub parameter_mode: ParameterMode = ParameterMode::Identified,
        /// k_e, identified gas-spring stiffness, N/m (used in `identified` mode).
        pub ke_n_m: f64 = 1114.86,
        /// c_e, identified viscous damping at the fluid's reference temperature, N·s/m
        /// (used in `identified` mode).
        pub ce_ns_m: f64 = 1429.84,
        /// Upper end of the high-voltage amplifier's range, kV/mm (paper: 5).
        pub field_max_kv_mm: f64 = 5.0,
        /// Multiplies the controllable force of Eq. 8 (1 = as printed). For a damper whose
        /// measured force differs from Eq. 8; never changed by ridelab itself.
        pub er_force_scale: f64 = 1.0,
        /// The geometry.
        pub geometry: DamperGeometry = DamperGeometry::default(),
        /// The accumulator gas (design mode).
        pub gas: GasState = GasState::default(),
    }
)));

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
        require_positive(&format!("{p}.gas.polytropic_index"), self.gas.polytropic_index)?;
        self.validate_sections(&())
    }
}

/// What a built-in damper is built from: the damper section, the fluid, and the field's lag of
/// the controllers' section. A damper with a section of its own reads it through
/// [`HasSection`].
#[derive(Debug, Clone, Copy)]
pub struct DamperInputs<'a> {
    /// The damper section.
    pub config: &'a DamperConfig,
    /// The ER fluid.
    pub fluid: &'a BinghamFluid,
    /// The field's first-order lag, s (`control.field_lag_s`).
    pub field_lag_s: f64,
}

impl<S> HasSection<S> for DamperInputs<'_>
where
    DamperConfig: HasSection<S>,
{
    fn section(&self) -> &S {
        self.config.section()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parameter_modes_name_is_its_scenario_spelling() {
        for mode in [ParameterMode::Identified, ParameterMode::Design] {
            let toml = format!("parameter_mode = \"{}\"\n", mode.name());
            let cfg: DamperConfig = toml::from_str(&toml).unwrap();
            assert_eq!(cfg.parameter_mode, mode);
        }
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
