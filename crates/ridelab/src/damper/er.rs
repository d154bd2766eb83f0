//! The cylindrical ER damper of the paper's Section 2.2 (Eqs. 2–8) and its inverse (Eq. 19),
//! with the field's first-order lag and, for the durability test, the fluid's temperature.

use super::config::{DamperConfig, DamperGeometry, DamperInputs, GasState, ParameterMode};
use super::interface::{opposing, Damper, LinearCoefficients, LinearDamper, Stroke};
use super::thermal::ThermalModel;
use crate::fluid::BinghamFluid;
use crate::signals::{self, Signal};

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
    /// The damper's geometry (Section 2.2).
    pub geometry: DamperGeometry,
    /// The ER fluid (Eq. 1).
    pub fluid: BinghamFluid,
    /// The accumulator gas (Eq. 3).
    pub gas: GasState,
    /// k_e of Eq. 7, N/m.
    pub ke_n_m: f64,
    /// c_e of Eq. 7 at the fluid's reference temperature, N·s/m.
    pub ce_ns_m: f64,
    /// Maximum field, kV/mm.
    pub field_max_kv_mm: f64,
    /// Time constant of the field's first-order lag, s (0 = instantaneous, as the paper).
    pub field_lag_s: f64,
    /// The lumped thermal model that warms the fluid with the dissipated power (`None`: the fluid
    /// stays at its reference temperature, as everywhere but the durability test).
    pub thermal: Option<ThermalModel>,
    /// F_ER = force_coeff·E^χ: 2·(A_p − A_r)·(L/h)·α·scale, N/(kV/mm)^χ (Eq. 8).
    force_coeff_n: f64,
}

/// The ER damper's state: the commanded and applied field and the fluid's temperature, with the
/// coefficients that follow from them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErState {
    /// The field commanded to the amplifier, kV/mm.
    pub command_kv_mm: f64,
    /// The field in the fluid (after the lag), kV/mm.
    pub field_kv_mm: f64,
    /// The fluid's temperature, °C.
    pub temp_c: f64,
    /// c_e at that temperature, N·s/m.
    pub ce_ns_m: f64,
    /// F_ER's coefficient at that temperature, N/(kV/mm)^χ.
    force_coeff_n: f64,
    /// F_ER of the largest field at that temperature, N.
    max_force_n: f64,
    /// F_ER of the applied field at that temperature, N.
    er_force_n: f64,
}

impl ErState {
    /// F_ER of the applied field at the fluid's temperature, N (the magnitude of Eq. 8's
    /// controllable force).
    #[inline(always)]
    pub fn er_force_n(&self) -> f64 {
        self.er_force_n
    }
}

impl ErDamper {
    /// Builds the damper; k_e and c_e follow `config.parameter_mode`. No field lag, no heating.
    pub fn new(config: &DamperConfig, fluid: &BinghamFluid) -> Self {
        let mut d = Self {
            geometry: config.geometry,
            fluid: *fluid,
            gas: config.gas,
            ke_n_m: config.ke_n_m,
            ce_ns_m: config.ce_ns_m,
            field_max_kv_mm: config.field_max_kv_mm,
            field_lag_s: 0.0,
            thermal: None,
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

    /// The built-in `er` damper of the damper section, with the controllers' field lag.
    pub fn build(inputs: &DamperInputs) -> crate::error::Result<Self> {
        Ok(Self::new(inputs.config, inputs.fluid).with_field_lag(inputs.field_lag_s))
    }

    /// The built-in `linear` damper: the ER damper of the damper section with the field off,
    /// its passive linear part k_e·x + c_e·ẋ.
    pub fn build_passive(inputs: &DamperInputs) -> crate::error::Result<LinearDamper> {
        Self::build(inputs).map(|d| LinearDamper::of(&d))
    }

    /// The same damper with a first-order field lag of `lag_s` seconds.
    pub fn with_field_lag(self, lag_s: f64) -> Self {
        Self { field_lag_s: lag_s, ..self }
    }

    /// The same damper warmed by its dissipated power through `thermal`.
    pub fn with_thermal(self, thermal: ThermalModel) -> Self {
        Self { thermal: Some(thermal), ..self }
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

    /// (c_e E^χ)·E^χ without the general power for the paper's χ = 1.5: E·√E.
    #[inline]
    fn field_power(&self, field_kv_mm: f64) -> f64 {
        let e = field_kv_mm.max(0.0);
        if self.fluid.chi == 1.5 {
            e * e.sqrt()
        } else {
            e.powf(self.fluid.chi)
        }
    }

    /// Magnitude of the controllable force F_ER = 2·(A_p − A_r)·(L/h)·α·E^χ, N (Eq. 8), at the
    /// reference temperature.
    #[inline]
    pub fn controllable_force_magnitude_n(&self, field_kv_mm: f64) -> f64 {
        self.force_coeff_n * self.field_power(field_kv_mm)
    }

    /// The largest controllable force, at the amplifier's maximum field, N.
    pub fn max_controllable_force_n(&self) -> f64 {
        self.controllable_force_magnitude_n(self.field_max_kv_mm)
    }

    /// Reduced damper force F_d = k_e·X_p + c_e·V_p + F_ER·sgn(V_p), N (Eqs. 7–8), at the
    /// reference temperature.
    pub fn force_at_field_n(&self, displacement_m: f64, velocity_m_s: f64, field_kv_mm: f64) -> f64 {
        self.ke_n_m * displacement_m
            + self.ce_ns_m * velocity_m_s
            + self.controllable_force_magnitude_n(field_kv_mm) * velocity_m_s.signum()
    }

    /// Field for a demanded controllable force magnitude (Eq. 19, exponent 1/χ), limited to
    /// [0, field_max] with F_ER's coefficient `coeff`; `saturated` tells when the demand was
    /// beyond the maximum. A negative or NaN demand gives zero field. Inlined into its callers
    /// with the cube root, so that the batched kernel's FMA chunks compile it with FMA.
    #[inline(always)]
    fn field_for(&self, coeff: f64, max: f64, force_n: f64) -> FieldCommand {
        if force_n.is_nan() || force_n <= 0.0 || coeff <= 0.0 {
            return FieldCommand { field_kv_mm: 0.0, saturated: false };
        }
        if force_n >= max {
            return FieldCommand { field_kv_mm: self.field_max_kv_mm, saturated: force_n > max };
        }
        let r = force_n / coeff;
        let e =
            if self.fluid.chi == 1.5 { super::cube_root::cbrt(r * r) } else { r.powf(1.0 / self.fluid.chi) };
        if e > self.field_max_kv_mm {
            FieldCommand { field_kv_mm: self.field_max_kv_mm, saturated: true }
        } else {
            FieldCommand { field_kv_mm: e, saturated: false }
        }
    }

    /// Field for a demanded controllable force magnitude at the reference temperature (Eq. 19).
    pub fn field_for_force(&self, force_n: f64) -> FieldCommand {
        self.field_for(self.force_coeff_n, self.max_controllable_force_n(), force_n)
    }

    /// Sets the coefficients of `s` for its temperature and applied field.
    #[inline]
    fn refresh(&self, s: &mut ErState) {
        s.er_force_n = s.force_coeff_n * self.field_power(s.field_kv_mm);
    }

    /// The state at fluid temperature `temp_c` with no field.
    pub fn state_at(&self, temp_c: f64) -> ErState {
        let mut s = ErState {
            command_kv_mm: 0.0,
            field_kv_mm: 0.0,
            temp_c,
            ce_ns_m: 0.0,
            force_coeff_n: 0.0,
            max_force_n: 0.0,
            er_force_n: 0.0,
        };
        self.warm_to(&mut s, temp_c);
        s
    }

    /// The coefficients of `s` at fluid temperature `temp_c`.
    fn warm_to(&self, s: &mut ErState, temp_c: f64) {
        s.temp_c = temp_c;
        s.ce_ns_m = self.damping_at(temp_c);
        s.force_coeff_n = self.force_coeff_n * self.fluid.yield_ratio(temp_c);
        s.max_force_n = s.force_coeff_n * self.field_power(self.field_max_kv_mm);
        self.refresh(s);
    }

    /// Power the damper dissipates in state `s` at relative velocity `v_rel_m_s`, W: the viscous
    /// and controllable forces times the velocity (the gas spring stores, it does not dissipate).
    #[inline(always)]
    pub fn dissipated_power_w(&self, s: &ErState, v_rel_m_s: f64) -> f64 {
        (s.ce_ns_m * v_rel_m_s + s.er_force_n * v_rel_m_s.signum()) * v_rel_m_s
    }
}

impl Damper for ErDamper {
    type State = ErState;

    fn command_signal(&self) -> &'static Signal {
        &signals::FIELD_KV_MM
    }

    fn command_range(&self) -> (f64, f64) {
        (0.0, self.field_max_kv_mm)
    }

    fn initial_state(&self) -> ErState {
        let temp = self.thermal.map_or(self.fluid.reference_temp_c, |t| t.initial_temp_c);
        self.state_at(temp)
    }

    /// F_d = k_e·x + c_e(T)·v + F_ER(E, T)·sgn(v) (Eqs. 7–8).
    #[inline(always)]
    fn force_n(&self, s: &ErState, stroke: Stroke) -> f64 {
        self.ke_n_m * stroke.x_m + s.ce_ns_m * stroke.v_m_s + opposing(s.er_force_n, stroke.v_m_s)
    }

    /// F_ER(E)·sgn(v): the field only adds a force against the motion (Eq. 8).
    #[inline]
    fn controllable_force_n(&self, s: &ErState, stroke: Stroke, field_kv_mm: f64) -> f64 {
        let f = if field_kv_mm == s.field_kv_mm {
            s.er_force_n
        } else {
            s.force_coeff_n * self.field_power(field_kv_mm)
        };
        opposing(f, stroke.v_m_s)
    }

    /// [0, F_ER,max] in the direction that opposes the motion (Eq. 18).
    #[inline]
    fn controllable_range_n(&self, s: &ErState, stroke: Stroke) -> (f64, f64) {
        let f = opposing(s.max_force_n, stroke.v_m_s);
        (f.min(0.0), f.max(0.0))
    }

    /// Eq. 19 with the exponent 1/χ, within [0, field_max].
    #[inline(always)]
    fn command_for(&self, s: &ErState, _stroke: Stroke, force_n: f64) -> f64 {
        self.field_for(s.force_coeff_n, s.max_force_n, force_n.abs()).field_kv_mm
    }

    fn hold(&self, s: &mut ErState, field_kv_mm: f64) {
        s.command_kv_mm = field_kv_mm;
        if self.field_lag_s <= 0.0 {
            s.field_kv_mm = field_kv_mm;
            self.refresh(s);
        }
    }

    fn applied_command(&self, s: &ErState) -> f64 {
        s.field_kv_mm
    }

    /// The field's first-order lag over the step, exact for the command held: the field held over
    /// the step is the one it reaches at the step's start plus dt.
    #[inline]
    fn begin_step(&self, s: &mut ErState, dt_s: f64) {
        if self.field_lag_s > 0.0 {
            let k = 1.0 - (-dt_s / self.field_lag_s).exp();
            s.field_kv_mm += (s.command_kv_mm - s.field_kv_mm) * k;
            self.refresh(s);
        }
    }

    /// With a thermal model: the power dissipated at the step's end warms the fluid over the
    /// step; c_e and F_ER follow the new temperature.
    #[inline]
    fn end_step(&self, s: &mut ErState, _from: Stroke, to: Stroke, dt_s: f64) {
        if let Some(thermal) = &self.thermal {
            let power = self.dissipated_power_w(s, to.v_m_s);
            self.warm_to(s, thermal.step(s.temp_c, power, dt_s));
        }
    }

    fn linear(&self) -> LinearCoefficients {
        LinearCoefficients { stiffness_n_m: self.ke_n_m, damping_ns_m: self.ce_ns_m }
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
            let cmd = d.field_for_force(d.controllable_force_magnitude_n(e));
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
        assert_relative_eq!(f6, d.force_at_field_n(x, v, e), max_relative = 1e-12);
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
    fn the_trait_force_is_eq7_with_the_held_field() {
        let d = paper();
        let mut s = d.initial_state();
        d.hold(&mut s, 3.0);
        for (x, v) in [(0.01, 0.2), (-0.02, -0.05), (0.0, 1e-3)] {
            let f = d.force_n(&s, Stroke { x_m: x, v_m_s: v });
            assert_relative_eq!(f, d.force_at_field_n(x, v, 3.0), max_relative = 1e-12);
        }
        let stroke = Stroke { x_m: 0.0, v_m_s: -0.1 };
        assert_eq!(d.controllable_range_n(&s, stroke), (-d.max_controllable_force_n(), 0.0));
        let f = d.controllable_force_n(&s, stroke, 2.0);
        assert_relative_eq!(d.command_for(&s, stroke, f), 2.0, max_relative = 1e-12);
    }

    #[test]
    fn the_field_lag_is_first_order() {
        let tau = 0.01;
        let d = paper().with_field_lag(tau);
        let mut s = d.initial_state();
        d.hold(&mut s, 5.0);
        for _ in 0..10 {
            d.begin_step(&mut s, 1e-3);
        }
        // After one time constant the field has covered 1 − e⁻¹ of the step.
        assert_relative_eq!(d.applied_command(&s), 5.0 * (1.0 - (-1.0f64).exp()), max_relative = 1e-9);
    }

    #[test]
    fn the_fluid_warms_with_the_dissipated_power_and_c_e_falls() {
        let d = paper().with_thermal(ThermalModel::default());
        let mut s = d.initial_state();
        let stroke = Stroke { x_m: 0.0, v_m_s: 0.2 };
        let p = d.dissipated_power_w(&s, 0.2);
        assert_relative_eq!(p, 1429.84 * 0.04, max_relative = 1e-12);
        d.end_step(&mut s, stroke, stroke, 1.0);
        assert_relative_eq!(s.temp_c, ThermalModel::default().step(25.0, p, 1.0), max_relative = 1e-12);
        assert!(s.ce_ns_m < d.ce_ns_m && s.temp_c > 25.0);
    }
}
