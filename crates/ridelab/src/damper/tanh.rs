//! The hyperbolic-tangent MR damper (Kwok et al. type):
//! F = c·ẋ + k·x + α·tanh(β·ẋ + δ·sgn(x)) + f0, with c and α linear in the voltage in effect,
//! which follows the command through a first-order lag.
//!
//! No published parameter set is at hand: the parameters come from the scenario
//! (`[damper.mr_tanh]`).

use super::interface::{Damper, LinearCoefficients, Stroke};
use crate::error::{require_finite, require_non_negative, require_positive, Error, Result};
use crate::registry::{HasSection, ModelSection};
use crate::signals::{self, Signal};
use serde::{Deserialize, Serialize};

/// Scenario section `damper.mr_tanh` (SI); it has no defaults of its own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TanhConfig {
    /// c at 0 V, N·s/m.
    pub ca_ns_m: f64,
    /// c's rise per volt, N·s/(m·V).
    pub cb_ns_m_v: f64,
    /// k, N/m.
    pub k_n_m: f64,
    /// α at 0 V, N.
    pub alpha_a_n: f64,
    /// α's rise per volt, N/V.
    pub alpha_b_n_v: f64,
    /// β, the velocity scale of the tanh, s/m.
    pub beta_s_m: f64,
    /// δ, the displacement-sign offset of the tanh (hysteresis), dimensionless.
    pub delta_ratio: f64,
    /// f0, the force offset (preload), N.
    pub f0_n: f64,
    /// The time constant of the coil driver's first-order lag, s (0 = instantaneous).
    pub lag_s: f64,
    /// The driver's largest voltage, V (the range is [0, voltage_max_v]).
    pub voltage_max_v: f64,
}

impl ModelSection for TanhConfig {
    type Context = ();
    const DOC: &'static str =
        "MR damper, hyperbolic-tangent model (model \"mr-tanh\"; no published set, so no defaults): \
F = c·v + k·x + α·tanh(β·v + δ·sgn x) + f0, c and α linear in the voltage";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("ca_ns_m", "N·s/m; c at 0 V"),
        ("cb_ns_m_v", "N·s/(m·V); c's rise per volt"),
        ("k_n_m", "N/m; k"),
        ("alpha_a_n", "N; α at 0 V"),
        ("alpha_b_n_v", "N/V; α's rise per volt"),
        ("beta_s_m", "s/m; β, the velocity scale of the tanh"),
        ("delta_ratio", "1; δ, the displacement-sign offset (hysteresis)"),
        ("f0_n", "N; f0, the force offset (preload)"),
        ("lag_s", "s; the coil driver's first-order lag (0 = instantaneous)"),
        ("voltage_max_v", "V; the driver's largest voltage"),
    ];

    /// Checks every parameter; `p` is the scenario section (`damper.mr_tanh`).
    fn validate(&self, p: &str, _: &()) -> Result<()> {
        for (k, v) in [
            ("ca_ns_m", self.ca_ns_m),
            ("cb_ns_m_v", self.cb_ns_m_v),
            ("k_n_m", self.k_n_m),
            ("alpha_a_n", self.alpha_a_n),
            ("alpha_b_n_v", self.alpha_b_n_v),
            ("beta_s_m", self.beta_s_m),
            ("lag_s", self.lag_s),
        ] {
            require_non_negative(&format!("{p}.{k}"), v)?;
        }
        require_finite(&format!("{p}.delta_ratio"), self.delta_ratio)?;
        require_finite(&format!("{p}.f0_n"), self.f0_n)?;
        require_positive(&format!("{p}.voltage_max_v"), self.voltage_max_v)
    }
}

/// The hyperbolic-tangent MR damper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TanhDamper {
    /// The parameters.
    pub params: TanhConfig,
}

/// The tanh damper's state: the commanded voltage and the one in effect, V.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TanhState {
    /// The voltage commanded to the driver, V.
    pub command_v: f64,
    /// The voltage in effect (after the lag), V.
    pub u_v: f64,
}

impl TanhDamper {
    /// The built-in `mr-tanh` of `[damper.mr_tanh]`, which must be given.
    pub fn build(inputs: &impl HasSection<Option<TanhConfig>>) -> Result<Self> {
        let params = inputs.section().as_ref().ok_or_else(|| {
            Error::invalid(
                "damper.mr_tanh",
                "given for damper.model = \"mr-tanh\" (no published set: write a [damper.mr_tanh] section, keys in `ridelab config`)",
                "no section",
            )
        })?;
        Ok(Self::new(params))
    }

    /// The damper of `params` (checked by its [`ModelSection::validate`]).
    pub fn new(params: &TanhConfig) -> Self {
        Self { params: *params }
    }

    /// tanh(β·ẋ + δ·sgn(x)), the shape of the yield force.
    #[inline(always)]
    fn shape(&self, stroke: Stroke) -> f64 {
        let sgn = if stroke.x_m > 0.0 {
            1.0
        } else if stroke.x_m < 0.0 {
            -1.0
        } else {
            0.0
        };
        (self.params.beta_s_m * stroke.v_m_s + self.params.delta_ratio * sgn).tanh()
    }

    /// The force per volt at this stroke: c_b·ẋ + α_b·tanh(…), N/V.
    #[inline(always)]
    fn per_volt_n(&self, stroke: Stroke) -> f64 {
        self.params.cb_ns_m_v * stroke.v_m_s + self.params.alpha_b_n_v * self.shape(stroke)
    }

    /// The model's force with its offset f0, N (what a dyno measures).
    pub fn dyno_force_n(&self, s: &TanhState, stroke: Stroke) -> f64 {
        self.force_n(s, stroke) + self.preload_n()
    }
}

impl Damper for TanhDamper {
    type State = TanhState;

    fn command_signal(&self) -> &'static Signal {
        &signals::COIL_VOLTAGE_V
    }

    fn command_range(&self) -> (f64, f64) {
        (0.0, self.params.voltage_max_v)
    }

    fn initial_state(&self) -> TanhState {
        TanhState { command_v: 0.0, u_v: 0.0 }
    }

    /// (c_a + c_b·u)·ẋ + k·x + (α_a + α_b·u)·tanh(β·ẋ + δ·sgn(x)), without f0.
    #[inline(always)]
    fn force_n(&self, s: &TanhState, stroke: Stroke) -> f64 {
        let p = &self.params;
        p.ca_ns_m * stroke.v_m_s
            + p.k_n_m * stroke.x_m
            + p.alpha_a_n * self.shape(stroke)
            + s.u_v * self.per_volt_n(stroke)
    }

    fn preload_n(&self) -> f64 {
        self.params.f0_n
    }

    #[inline]
    fn controllable_force_n(&self, _: &TanhState, stroke: Stroke, command: f64) -> f64 {
        command * self.per_volt_n(stroke)
    }

    /// Closed form: the force is linear in the voltage, u = f/(c_b·ẋ + α_b·tanh(…)) within
    /// [0, v_max] (0 where the voltage cannot change the force).
    #[inline]
    fn command_for(&self, _: &TanhState, stroke: Stroke, force_n: f64) -> f64 {
        let g = self.per_volt_n(stroke);
        let u = force_n / g;
        if u.is_finite() {
            u.clamp(0.0, self.params.voltage_max_v)
        } else {
            0.0
        }
    }

    fn hold(&self, s: &mut TanhState, command: f64) {
        s.command_v = command;
        if self.params.lag_s <= 0.0 {
            s.u_v = command;
        }
    }

    fn applied_command(&self, s: &TanhState) -> f64 {
        s.u_v
    }

    /// The lag over the step, exact for the command held.
    #[inline]
    fn begin_step(&self, s: &mut TanhState, dt_s: f64) {
        if self.params.lag_s > 0.0 {
            s.u_v = s.command_v + (s.u_v - s.command_v) * (-dt_s / self.params.lag_s).exp();
        }
    }

    /// k and c_a: the tanh's yield force is not in it.
    fn linear(&self) -> LinearCoefficients {
        LinearCoefficients { stiffness_n_m: self.params.k_n_m, damping_ns_m: self.params.ca_ns_m }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The tests' made-up set (tests/data/mr_tanh_test.toml, shared with the integration tests).
    fn example() -> TanhConfig {
        toml::from_str(include_str!("../../tests/data/mr_tanh_test.toml")).unwrap()
    }

    #[test]
    fn the_force_is_the_formula_and_the_inverse_is_exact() {
        let d = TanhDamper::new(&TanhConfig { lag_s: 0.0, ..example() });
        let mut s = d.initial_state();
        d.hold(&mut s, 1.5);
        let stroke = Stroke { x_m: 0.01, v_m_s: 0.1 };
        let c = 800.0 + 1500.0 * 1.5;
        let a = 100.0 + 400.0 * 1.5;
        let expected = c * 0.1 + 500.0 * 0.01 + a * (40.0f64 * 0.1 + 0.3).tanh() - 15.0;
        assert_relative_eq!(d.dyno_force_n(&s, stroke), expected, max_relative = 1e-12);
        let f = d.controllable_force_n(&s, stroke, 0.8);
        assert_relative_eq!(d.command_for(&s, stroke, f), 0.8, max_relative = 1e-12);
        assert_eq!(d.command_for(&s, stroke, 1e6), 2.0);
        assert_eq!(d.command_for(&s, Stroke::default(), 10.0), 0.0);
    }

    #[test]
    fn every_constant_voltage_absorbs_net_work_over_a_cycle() {
        let d = TanhDamper::new(&example());
        for volts in [0.0, 1.0, 2.0] {
            let mut s = d.initial_state();
            d.hold(&mut s, volts);
            d.begin_step(&mut s, 1.0);
            let (amp, w, n) = (0.01, 2.0 * std::f64::consts::PI * 3.0, 20_000);
            let at = |k: usize| {
                let t = k as f64 / (n as f64 * 3.0);
                Stroke { x_m: amp * (w * t).sin(), v_m_s: amp * w * (w * t).cos() }
            };
            let work: f64 = (0..n)
                .map(|k| {
                    0.5 * (d.force_n(&s, at(k)) + d.force_n(&s, at(k + 1))) * (at(k + 1).x_m - at(k).x_m)
                })
                .sum();
            assert!(work > 0.0, "{volts} V: {work} J");
        }
    }
}
