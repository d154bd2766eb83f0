//! The sliding-mode controller of the paper's Section 3 (Eqs. 14–17) with the boundary layer
//! that the text describes.

use super::controller::{Controller, Demand, Observation};
use super::inputs::{CommandLimits, ControllerInputs};
use super::surface::{design_surface, parse_poles, sliding_poles, Pole};
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::registry::{HasSection, ModelSection};
use crate::seat::LinearSeat;
use nalgebra::{Matrix4, RowVector4, Vector4};
use serde::{Deserialize, Serialize};

/// Which C the controller uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum SurfaceChoice {
    /// The printed C = [−1137.63, 739.726, −20, −126.279] (default).
    #[default]
    Printed,
    /// C designed from `poles` by eigenstructure assignment on the nominal model.
    Designed,
}

/// Where Ā and φ come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum UncertaintyChoice {
    /// The printed Ā row 4 and φ = 0.53 (default).
    #[default]
    Printed,
    /// From `driver_mass_range_kg`: γ = m20/m − 1 over the range, φ = max|γ|, Ā = φ·|row 4 of A0|
    /// with the signs of the print.
    MassRange,
}

/// Scenario section `control.smc`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SmcConfig {
    /// `printed` (default) or `designed`.
    pub surface: SurfaceChoice,
    /// The printed surface gradient C (Section 3).
    pub c: [f64; 4],
    /// Desired sliding poles for `designed`, e.g. "-10+10i" (the paper's: −10 ± 10i, −60), 1/s.
    pub poles: Vec<String>,
    /// `printed` (default) or `mass-range`.
    pub uncertainty: UncertaintyChoice,
    /// Printed Ā row 4 (ā41, ā42, ā43, ā44), as in Section 3.
    pub a_bar_row4: [f64; 4],
    /// φ of Eqs. 12 and 16, printed 0.53.
    pub phi: f64,
    /// Driver mass range for `mass-range`, kg.
    pub driver_mass_range_kg: [f64; 2],
    /// K of Eq. 16 (printed 35.0; a tuned value, see `k_bound`).
    pub k: f64,
    /// ε, the boundary-layer thickness of sat(S/ε) (printed 0.18).
    pub epsilon: f64,
    /// ψ1 ≥ |q0|, m, for the K bound of Eq. 16 (report only).
    pub psi1_m: f64,
    /// ψ2 ≥ |q̇0|, m/s, for the K bound of Eq. 16 (report only).
    pub psi2_m_s: f64,
    /// For `smc-designed`: the boundary layer's time constant at the smallest gain, in loop
    /// delays (the field lag plus half a sample of the zero-order hold).
    pub layer_delays: f64,
}

impl Default for SmcConfig {
    fn default() -> Self {
        Self {
            surface: SurfaceChoice::Printed,
            c: [-1137.63, 739.726, -20.0, -126.279],
            poles: vec!["-10+10i".into(), "-10-10i".into(), "-60".into()],
            uncertainty: UncertaintyChoice::Printed,
            a_bar_row4: [82.29, -82.29, 1.53, -1.53],
            phi: 0.53,
            driver_mass_range_kg: [35.0, 65.0],
            k: 35.0,
            epsilon: 0.18,
            psi1_m: 0.02,
            psi2_m_s: 0.2,
            layer_delays: 2.0,
        }
    }
}

/// Everything about the surface and the uncertainty bound that `ridelab surface` reports.
#[derive(Debug, Clone, PartialEq)]
pub struct SmcDesign {
    /// C designed from the poles (normalised C·B = 1).
    pub c_designed: Vector4<f64>,
    /// The C in use.
    pub c_used: Vector4<f64>,
    /// Requested poles.
    pub poles_requested: Vec<Pole>,
    /// Sliding poles of the designed and used C on the nominal model.
    pub poles_designed: Vec<Pole>,
    /// Sliding poles of the C in use on the nominal model.
    pub poles_used: Vec<Pole>,
    /// Sliding poles of the used C on the model with the actual driver mass.
    pub poles_used_actual: Vec<Pole>,
    /// C·B of the used C.
    pub cb_used: f64,
    /// Ā and φ in use.
    pub a_bar: Matrix4<f64>,
    /// φ in use.
    pub phi: f64,
    /// K in use and the bound |C·D̄| of Eq. 16 for ψ1, ψ2.
    pub k: f64,
    /// The bound |C·D̄| of Eq. 16 for ψ1, ψ2.
    pub k_bound: f64,
}

impl ModelSection for SmcConfig {
    type Context = CommandLimits;
    const DOC: &'static str = "sliding-mode controller (Eqs. 14-17)";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("surface", "\"printed\" (C below, default) or \"designed\" (from poles, Eq. 15)"),
        ("c", "surface gradient C of Eq. 14 (Section 3: printed)"),
        ("poles", "1/s; desired sliding poles for \"designed\" (Section 3: -10±10i, -60)"),
        ("uncertainty", "\"printed\" (Ā, φ below) or \"mass-range\" (from driver_mass_range_kg)"),
        ("a_bar_row4", "Ā row 4: ā41, ā42, ā43, ā44 (Section 3: printed)"),
        ("phi", "1; φ of Eqs. 12, 16 (Section 3: 0.53)"),
        ("driver_mass_range_kg", "kg; [min, max] driver mass for \"mass-range\""),
        ("k", "K of Eq. 16 (Section 3: 35.0; a tuned value, not the bound)"),
        ("epsilon", "boundary layer ε of sat(S/ε) (Section 3: 0.18)"),
        ("psi1_m", "m; ψ1 ≥ |q0| for the K bound of Eq. 16 (smc: report only; smc-designed: its K)"),
        ("psi2_m_s", "m/s; ψ2 ≥ |q̇0| for the K bound of Eq. 16 (smc: report only; smc-designed: its K)"),
        (
            "layer_delays",
            "smc-designed: boundary layer time constant at gain K, in loop delays (lag + half a sample)",
        ),
    ];

    /// Checks the section; `p` is its scenario name (`control.smc`).
    fn validate(&self, p: &str, _: &CommandLimits) -> Result<()> {
        for (i, c) in self.c.iter().enumerate() {
            crate::error::require_finite(&format!("{p}.c[{i}]"), *c)?;
        }
        for (i, a) in self.a_bar_row4.iter().enumerate() {
            crate::error::require_finite(&format!("{p}.a_bar_row4[{i}]"), *a)?;
        }
        if !(0.0..1.0).contains(&self.phi) {
            return Err(Error::invalid(format!("{p}.phi"), "in [0, 1)", self.phi));
        }
        require_positive(&format!("{p}.driver_mass_range_kg[0]"), self.driver_mass_range_kg[0])?;
        if self.driver_mass_range_kg[1].is_nan()
            || self.driver_mass_range_kg[1] < self.driver_mass_range_kg[0]
        {
            return Err(Error::invalid(
                format!("{p}.driver_mass_range_kg[1]"),
                format!(">= driver_mass_range_kg[0] ({})", self.driver_mass_range_kg[0]),
                self.driver_mass_range_kg[1],
            ));
        }
        require_non_negative(&format!("{p}.k"), self.k)?;
        require_positive(&format!("{p}.epsilon"), self.epsilon)?;
        require_non_negative(&format!("{p}.psi1_m"), self.psi1_m)?;
        require_non_negative(&format!("{p}.psi2_m_s"), self.psi2_m_s)?;
        require_positive(&format!("{p}.layer_delays"), self.layer_delays)?;
        parse_poles(&self.poles.join(",")).map_err(|e| Error::Parse(format!("{p}.poles: {e}")))?;
        Ok(())
    }
}

impl SmcConfig {
    /// The requested poles.
    pub fn requested_poles(&self) -> Result<Vec<Pole>> {
        parse_poles(&self.poles.join(","))
    }

    /// Ā and φ: printed, or from the driver-mass range against the nominal model.
    pub fn uncertainty_bound(&self, nominal: &LinearSeat) -> Result<(Matrix4<f64>, f64)> {
        match self.uncertainty {
            UncertaintyChoice::Printed => {
                let mut a = Matrix4::zeros();
                a.set_row(3, &RowVector4::from_row_slice(&self.a_bar_row4));
                Ok((a, self.phi))
            }
            UncertaintyChoice::MassRange => {
                let [lo, hi] = self.driver_mass_range_kg;
                let phi = (nominal.m2 / lo - 1.0).abs().max((nominal.m2 / hi - 1.0).abs());
                if phi >= 1.0 {
                    return Err(Error::invalid(
                        "control.smc.driver_mass_range_kg",
                        format!("a range giving φ = max|m20/m − 1| < 1 (matching condition, Eq. 12); φ = {phi:.3}"),
                        format!("[{lo}, {hi}]"),
                    ));
                }
                let a0 = nominal.a_matrix();
                let mut a = Matrix4::zeros();
                for j in 0..4 {
                    a[(3, j)] = phi * a0[(3, j)];
                }
                Ok((a, phi))
            }
        }
    }

    /// Designs and analyses the surface on the `nominal` model, with `actual` for the poles at
    /// the actual driver mass; `c_override` replaces the C in use.
    pub fn design(
        &self,
        nominal: &LinearSeat,
        actual: &LinearSeat,
        c_override: Option<Vector4<f64>>,
    ) -> Result<SmcDesign> {
        let (a0, b) = (nominal.a_matrix(), nominal.b_vector());
        let mut requested = self.requested_poles()?;
        super::surface::sort_poles(&mut requested);
        let c_designed = design_surface(&a0, &b, &requested)?;
        let c_used = c_override.unwrap_or(match self.surface {
            SurfaceChoice::Printed => Vector4::from_column_slice(&self.c),
            SurfaceChoice::Designed => c_designed,
        });
        let (a_bar, phi) = self.uncertainty_bound(nominal)?;
        Ok(SmcDesign {
            poles_designed: sliding_poles(&a0, &b, &c_designed)?,
            poles_used: sliding_poles(&a0, &b, &c_used)?,
            poles_used_actual: sliding_poles(&actual.a_matrix(), &actual.b_vector(), &c_used)?,
            cb_used: c_used.dot(&b),
            k_bound: k_bound(&c_used, nominal, self.psi1_m, self.psi2_m_s),
            c_designed,
            c_used,
            poles_requested: requested,
            a_bar,
            phi,
            k: self.k,
        })
    }
}

impl SmcConfig {
    /// The designed controller `smc-designed` and its ε: the surface from `poles` by
    /// eigenstructure assignment (Eq. 15), K at the Eq. 16 bound |C·D̄| for ψ1, ψ2, and ε so that
    /// inside the layer, where Ṡ ≈ −(|C·A0·X| + |C·Ā·X| + K)/(1 − φ)·S/ε, the time constant at the
    /// smallest gain K is `layer_delays` loop delays: ε = layer_delays·(τ + T_s/2)·K/(1 − φ), τ the
    /// field lag and T_s = 1/`sample_rate_hz` (the hold's delay is half a sample).
    pub fn designed(
        &self,
        nominal: &LinearSeat,
        actual: &LinearSeat,
        field_lag_s: f64,
        sample_rate_hz: f64,
    ) -> Result<(SmcDesign, f64)> {
        let cfg = SmcConfig { surface: SurfaceChoice::Designed, ..self.clone() };
        let mut design = cfg.design(nominal, actual, None)?;
        design.k = design.k_bound;
        let delay_s = field_lag_s + 0.5 / sample_rate_hz;
        let epsilon = self.layer_delays * delay_s * design.k / (1.0 - design.phi);
        if !(epsilon.is_finite() && epsilon > 0.0) {
            return Err(Error::invalid(
                "control.smc.psi1_m",
                "ψ1, ψ2 giving a K bound > 0 for smc-designed (its boundary layer scales with K)",
                format!("ψ1 = {}, ψ2 = {} (K = {})", self.psi1_m, self.psi2_m_s, design.k),
            ));
        }
        Ok((design, epsilon))
    }
}

/// K = |C·D̄| of Eq. 16, D̄ = [0, 0, (k1/m1)·ψ1 + (c1/m1)·ψ2, 0].
pub fn k_bound(c: &Vector4<f64>, nominal: &LinearSeat, psi1_m: f64, psi2_m_s: f64) -> f64 {
    (c[2] * (nominal.k1 * psi1_m + nominal.c1 * psi2_m_s) / nominal.m1).abs()
}

/// sat(x): x for |x| ≤ 1, sgn(x) otherwise.
#[inline(always)]
pub fn sat(x: f64) -> f64 {
    x.clamp(-1.0, 1.0)
}

/// The law of Eq. 16 with the boundary layer:
/// u = −(1/(1 − φ))·(C·B)⁻¹·(|C·A0·X| + |C·Ā·X| + K)·sat(S/ε), S = C·X.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingModeController {
    c: RowVector4<f64>,
    c_a0: RowVector4<f64>,
    c_abar: RowVector4<f64>,
    gain: f64,
    k: f64,
    /// 1/ε, in the units of 1/S (the law multiplies).
    inv_epsilon: f64,
}

impl SlidingModeController {
    /// The built-in `smc`: the printed design of `control.smc` (or the designed surface when
    /// `control.smc.surface = "designed"`).
    pub fn build(inputs: &ControllerInputs<impl HasSection<SmcConfig>>) -> Result<Self> {
        let cfg: &SmcConfig = inputs.section();
        let design = cfg.design(inputs.nominal, inputs.actual, None)?;
        Ok(Self::new(&design, inputs.nominal, cfg.epsilon))
    }

    /// The built-in `smc-designed`: the surface from the poles, K at the Eq. 16 bound, the
    /// boundary layer from the loop's delay (the field lag and the sample rate).
    pub fn build_designed(inputs: &ControllerInputs<impl HasSection<SmcConfig>>) -> Result<Self> {
        let cfg: &SmcConfig = inputs.section();
        let (design, epsilon) =
            cfg.designed(inputs.nominal, inputs.actual, inputs.field_lag_s, inputs.sample_rate_hz)?;
        Ok(Self::new(&design, inputs.nominal, epsilon))
    }

    /// The controller of a design.
    pub fn new(design: &SmcDesign, nominal: &LinearSeat, epsilon: f64) -> Self {
        let c = design.c_used.transpose();
        Self {
            c,
            c_a0: c * nominal.a_matrix(),
            c_abar: c * design.a_bar,
            gain: 1.0 / ((1.0 - design.phi) * design.cb_used),
            k: design.k,
            inv_epsilon: 1.0 / epsilon,
        }
    }

    /// S = C·X.
    #[inline(always)]
    pub fn surface(&self, x: &Vector4<f64>) -> f64 {
        (self.c * x)[0]
    }

    /// The active control force of Eq. 16 before the semi-active condition, N.
    #[inline(always)]
    pub fn active_force(&self, x: &Vector4<f64>) -> f64 {
        let s = self.surface(x);
        let mag = (self.c_a0 * x)[0].abs() + (self.c_abar * x)[0].abs() + self.k;
        -self.gain * mag * sat(s * self.inv_epsilon)
    }
}

impl Controller for SlidingModeController {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        Demand::Force(self.active_force(&obs.x))
    }
    fn name(&self) -> &str {
        super::kind::ControllerKind::Smc.name()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::System;
    use approx::assert_relative_eq;

    #[test]
    fn printed_uncertainty_is_half_of_the_nominal_row() {
        let s = System::default();
        let cfg = SmcConfig {
            uncertainty: UncertaintyChoice::MassRange,
            driver_mass_range_kg: [100.0 / 3.0, 100.0],
            ..Default::default()
        };
        let (a, phi) = cfg.uncertainty_bound(&s.nominal_seat()).unwrap();
        assert_relative_eq!(phi, 0.5, max_relative = 1e-12);
        let printed = SmcConfig::default().uncertainty_bound(&s.nominal_seat()).unwrap().0;
        for j in 0..4 {
            assert_relative_eq!(a[(3, j)], printed[(3, j)], max_relative = 2e-3);
        }
    }

    #[test]
    fn eq11_full_range_violates_the_matching_condition() {
        let s = System::default();
        let cfg = SmcConfig {
            uncertainty: UncertaintyChoice::MassRange,
            driver_mass_range_kg: [25.0, 75.0],
            ..Default::default()
        };
        let e = cfg.uncertainty_bound(&s.nominal_seat()).unwrap_err().to_string();
        assert!(e.contains("φ = 1.000"), "{e}");
    }

    #[test]
    fn k_bound_by_hand() {
        let s = System::default().nominal_seat();
        let c = Vector4::new(-1137.63, 739.726, -20.0, -126.279);
        let expect = 20.0 * (7414.86 * 0.02 + 1429.84 * 0.2) / 20.0;
        assert_relative_eq!(k_bound(&c, &s, 0.02, 0.2), expect, max_relative = 1e-12);
    }

    /// smc-designed: the designed C, K at its bound, ε from the loop's delay by its formula.
    #[test]
    fn designed_controller_takes_the_bound_and_the_delay() {
        let s = System::default().nominal_seat();
        let cfg = SmcConfig::default();
        let (d, eps) = cfg.designed(&s, &s, 0.004, 500.0).unwrap();
        assert_eq!(d.c_used, d.c_designed);
        assert_relative_eq!(d.k, k_bound(&d.c_designed, &s, 0.02, 0.2), max_relative = 1e-15);
        assert_relative_eq!(eps, 2.0 * (0.004 + 0.001) * d.k / (1.0 - 0.53), max_relative = 1e-12);
        let e = SmcConfig { psi1_m: 0.0, psi2_m_s: 0.0, ..cfg }.designed(&s, &s, 0.0, 1000.0).unwrap_err();
        assert!(e.to_string().contains("control.smc.psi1_m"), "{e}");
    }

    /// Eq. 17: with the active force applied (no semi-active limit, no field limit) and K at its
    /// bound, S·Ṡ < 0 outside the boundary layer, for driver masses whose γ is within the
    /// printed bound (|γ| ≤ 0.5) and floor motion within ψ1, ψ2.
    #[test]
    fn reaching_condition_holds_outside_the_boundary_layer() {
        use rand::{RngExt, SeedableRng};
        let nominal = System::default().nominal_seat();
        let cfg = SmcConfig::default();
        let mut design = cfg.design(&nominal, &nominal, None).unwrap();
        design.k = design.k_bound;
        let ctl = SlidingModeController::new(&design, &nominal, cfg.epsilon);
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(7);
        let mut checked = 0;
        for _ in 0..20_000 {
            let m2 = rng.random_range(34.0..99.0);
            let plant = nominal.with_driver_mass(m2);
            let x = Vector4::new(
                rng.random_range(-0.05..0.05),
                rng.random_range(-0.05..0.05),
                rng.random_range(-0.5..0.5),
                rng.random_range(-0.5..0.5),
            );
            let q0 = rng.random_range(-cfg.psi1_m..cfg.psi1_m);
            let v0 = rng.random_range(-cfg.psi2_m_s..cfg.psi2_m_s);
            let sv = ctl.surface(&x);
            if sv.abs() <= cfg.epsilon {
                continue;
            }
            let u = ctl.active_force(&x);
            let x_dot = plant.derivative(&x, q0, v0, u);
            let s_dot = ctl.surface(&x_dot);
            assert!(sv * s_dot < 0.0, "S = {sv}, Ṡ = {s_dot}, m2 = {m2}");
            checked += 1;
        }
        assert!(checked > 15_000);
    }
}
