//! The MR damper of Spencer, Dyke, Sain and Carlson (1997), the modified Bouc–Wen model:
//!
//! F = c1·ẏ + k1·(x − x0),
//! ẏ = [α·z + c0·ẋ + k0·(x − y)] / (c0 + c1),
//! ż = −γ·|ẋ − ẏ|·z·|z|^(n−1) − β·(ẋ − ẏ)·|z|^n + A·(ẋ − ẏ),
//! α, c0, c1 linear in the filtered voltage u, u̇ = −η·(u − v), v the driver's command.
//!
//! The default set is a dyno calibration over 0–2 V published in the open-source repository
//! waqasmbaig/Semi-Active-MR-Damper-Control, not Spencer's 1997 table.
//!
//! The hysteresis variable z is stiff (its rate near saturation is n·(γ + β)·|ẋ − ẏ|·z_max^(n−1),
//! ≈ 5 400 1/s at 0.24 m/s for the default set): within a step of the seat the force uses y and z
//! held from the step's start, and [`end_step`](Damper::end_step) advances them with as many RK4
//! sub-steps as keep that rate times the sub-step under one half, the stroke interpolated
//! linearly across the step.

use super::interface::{Damper, LinearCoefficients, Stroke};
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::registry::{HasSection, ModelSection};
use crate::signals::{self, Signal};
use serde::{Deserialize, Serialize};

/// Scenario section `damper.mr_spencer`: the parameters of the modified Bouc–Wen model (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpencerConfig {
    /// c0 at 0 V, N·s/m.
    pub c0a_ns_m: f64,
    /// c0's rise per volt of u, N·s/(m·V).
    pub c0b_ns_m_v: f64,
    /// k0, the stiffness in series with c0's branch, N/m.
    pub k0_n_m: f64,
    /// c1 at 0 V (the dashpot that gives the roll-off at low velocity), N·s/m.
    pub c1a_ns_m: f64,
    /// c1's rise per volt of u, N·s/(m·V).
    pub c1b_ns_m_v: f64,
    /// k1, the accumulator's stiffness, N/m.
    pub k1_n_m: f64,
    /// x0, the accumulator's initial displacement, m (the preload −k1·x0 at rest).
    pub x0_m: f64,
    /// α at 0 V, N/m.
    pub alpha_a_n_m: f64,
    /// α's rise per volt of u, N/(m·V).
    pub alpha_b_n_m_v: f64,
    /// γ of the Bouc–Wen equation, m^−n.
    pub gamma_per_m_n: f64,
    /// β of the Bouc–Wen equation, m^−n.
    pub beta_per_m_n: f64,
    /// A of the Bouc–Wen equation, dimensionless.
    pub a_ratio: f64,
    /// n of the Bouc–Wen equation, dimensionless (≥ 1).
    pub n_exponent: f64,
    /// η, the rate of the coil driver's first-order filter u̇ = −η·(u − v), 1/s.
    pub eta_per_s: f64,
    /// The driver's largest voltage, V (the range is [0, voltage_max_v]).
    pub voltage_max_v: f64,
}

impl Default for SpencerConfig {
    /// The 0–2 V dyno calibration of waqasmbaig/Semi-Active-MR-Damper-Control.
    fn default() -> Self {
        Self {
            c0a_ns_m: 784.0,
            c0b_ns_m_v: 1803.0,
            k0_n_m: 3610.0,
            c1a_ns_m: 14649.0,
            c1b_ns_m_v: 34622.0,
            k1_n_m: 840.0,
            x0_m: 0.0245,
            alpha_a_n_m: 12441.0,
            alpha_b_n_m_v: 38430.0,
            gamma_per_m_n: 136320.0,
            beta_per_m_n: 2059020.0,
            a_ratio: 58.0,
            n_exponent: 2.0,
            eta_per_s: 190.0,
            voltage_max_v: 2.0,
        }
    }
}

impl ModelSection for SpencerConfig {
    type Context = ();
    const DOC: &'static str =
        "MR damper, Spencer et al. 1997 modified Bouc-Wen (model \"mr-spencer\"); defaults: the 0-2 V dyno \
calibration of github.com/waqasmbaig/Semi-Active-MR-Damper-Control, not Spencer's 1997 table";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("c0a_ns_m", "N·s/m; c0 at 0 V (dyno set: 784)"),
        ("c0b_ns_m_v", "N·s/(m·V); c0 per volt of u (1803)"),
        ("k0_n_m", "N/m; k0 (3610)"),
        ("c1a_ns_m", "N·s/m; c1 at 0 V (14649)"),
        ("c1b_ns_m_v", "N·s/(m·V); c1 per volt of u (34622)"),
        ("k1_n_m", "N/m; accumulator stiffness k1 (840)"),
        ("x0_m", "m; accumulator offset x0, preload −k1·x0 balanced at rest (0.0245)"),
        ("alpha_a_n_m", "N/m; α at 0 V (12441)"),
        ("alpha_b_n_m_v", "N/(m·V); α per volt of u (38430)"),
        ("gamma_per_m_n", "m^-n; γ of the Bouc–Wen equation (136320)"),
        ("beta_per_m_n", "m^-n; β of the Bouc–Wen equation (2059020)"),
        ("a_ratio", "1; A of the Bouc–Wen equation (58)"),
        ("n_exponent", "1; n of the Bouc–Wen equation (2)"),
        ("eta_per_s", "1/s; coil driver filter u̇ = −η(u − v) (190)"),
        ("voltage_max_v", "V; the driver's largest voltage (2)"),
    ];

    /// Checks every parameter; `p` is the scenario section (`damper.mr_spencer`).
    fn validate(&self, p: &str, _: &()) -> Result<()> {
        for (k, v) in [
            ("c0a_ns_m", self.c0a_ns_m),
            ("c0b_ns_m_v", self.c0b_ns_m_v),
            ("k0_n_m", self.k0_n_m),
            ("c1b_ns_m_v", self.c1b_ns_m_v),
            ("k1_n_m", self.k1_n_m),
            ("alpha_a_n_m", self.alpha_a_n_m),
            ("alpha_b_n_m_v", self.alpha_b_n_m_v),
            ("a_ratio", self.a_ratio),
        ] {
            require_non_negative(&format!("{p}.{k}"), v)?;
        }
        require_positive(&format!("{p}.c1a_ns_m"), self.c1a_ns_m)?;
        crate::error::require_finite(&format!("{p}.x0_m"), self.x0_m)?;
        crate::error::require_finite(&format!("{p}.gamma_per_m_n"), self.gamma_per_m_n)?;
        require_non_negative(&format!("{p}.beta_per_m_n"), self.beta_per_m_n)?;
        // z stays bounded, and z_max is real, only with β + γ > 0.
        if self.beta_per_m_n + self.gamma_per_m_n <= 0.0 {
            return Err(Error::invalid(
                format!("{p}.gamma_per_m_n"),
                format!("> −{p}.beta_per_m_n ({}) so that z is bounded", self.beta_per_m_n),
                self.gamma_per_m_n,
            ));
        }
        if !(self.n_exponent.is_finite() && self.n_exponent >= 1.0 && self.n_exponent <= 10.0) {
            return Err(Error::invalid(format!("{p}.n_exponent"), "in [1, 10]", self.n_exponent));
        }
        require_positive(&format!("{p}.eta_per_s"), self.eta_per_s)?;
        require_positive(&format!("{p}.voltage_max_v"), self.voltage_max_v)
    }
}

/// The modified Bouc–Wen MR damper (Spencer et al. 1997).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpencerDamper {
    /// The parameters.
    pub params: SpencerConfig,
    /// z_max = (A/(γ + β))^(1/n), the saturated hysteresis variable, m.
    z_max_m: f64,
    /// n·(|γ| + β)·z_max^(n−1), 1/m: times the relative velocity, the stiffness of z at saturation.
    z_stiffness_per_m: f64,
}

/// The Spencer damper's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpencerState {
    /// v, the voltage commanded to the coil driver, V.
    pub command_v: f64,
    /// u, the filtered voltage in effect, V.
    pub u_v: f64,
    /// y, the internal displacement of the model, m.
    pub y_m: f64,
    /// z, the hysteresis variable, m.
    pub z_m: f64,
}

/// α, c0 and c1 at one filtered voltage.
#[derive(Debug, Clone, Copy)]
struct Coefficients {
    alpha: f64,
    c0: f64,
    c1: f64,
}

impl SpencerDamper {
    /// The built-in `mr-spencer` of `[damper.mr_spencer]`.
    pub fn build(inputs: &impl HasSection<SpencerConfig>) -> Result<Self> {
        Ok(Self::new(inputs.section()))
    }

    /// The damper of `params` (checked by its [`ModelSection::validate`]).
    pub fn new(params: &SpencerConfig) -> Self {
        let p = params;
        let z_max_m = (p.a_ratio / (p.gamma_per_m_n + p.beta_per_m_n)).powf(1.0 / p.n_exponent);
        let z_stiffness_per_m =
            p.n_exponent * (p.gamma_per_m_n.abs() + p.beta_per_m_n) * z_max_m.powf(p.n_exponent - 1.0);
        Self { params: *p, z_max_m, z_stiffness_per_m }
    }

    /// The saturated hysteresis variable z_max, m.
    pub fn z_max_m(&self) -> f64 {
        self.z_max_m
    }

    #[inline(always)]
    fn at(&self, u_v: f64) -> Coefficients {
        let p = &self.params;
        Coefficients {
            alpha: p.alpha_a_n_m + p.alpha_b_n_m_v * u_v,
            c0: p.c0a_ns_m + p.c0b_ns_m_v * u_v,
            c1: p.c1a_ns_m + p.c1b_ns_m_v * u_v,
        }
    }

    /// ẏ at stroke (x, ẋ) with internal (y, z) and coefficients `c`, m/s.
    #[inline(always)]
    fn y_rate(&self, c: &Coefficients, x: f64, v: f64, y: f64, z: f64) -> f64 {
        (c.alpha * z + c.c0 * v + self.params.k0_n_m * (x - y)) / (c.c0 + c.c1)
    }

    /// ż for the relative rate w = ẋ − ẏ, m/s.
    #[inline(always)]
    fn z_rate(&self, z: f64, w: f64) -> f64 {
        let p = &self.params;
        let zn = if p.n_exponent == 2.0 { z * z } else { z.abs().powf(p.n_exponent) };
        let zn1_z = if p.n_exponent == 2.0 { z * z.abs() } else { z * z.abs().powf(p.n_exponent - 1.0) };
        -p.gamma_per_m_n * w.abs() * zn1_z - p.beta_per_m_n * w * zn + p.a_ratio * w
    }

    /// The force of the model as published, preload included: c1·ẏ + k1·(x − x0), N.
    pub fn dyno_force_n(&self, s: &SpencerState, stroke: Stroke) -> f64 {
        self.force_n(s, stroke) + self.preload_n()
    }

    /// The force at voltage `u_v` with the internal variables of `s`, preload excluded, N.
    #[inline(always)]
    fn force_at(&self, s: &SpencerState, stroke: Stroke, u_v: f64) -> f64 {
        let c = self.at(u_v);
        c.c1 * self.y_rate(&c, stroke.x_m, stroke.v_m_s, s.y_m, s.z_m) + self.params.k1_n_m * stroke.x_m
    }

    /// (ẏ, ż) at stroke (x, ẋ).
    #[inline(always)]
    fn rates(&self, c: &Coefficients, x: f64, v: f64, y: f64, z: f64) -> (f64, f64) {
        let dy = self.y_rate(c, x, v, y, z);
        (dy, self.z_rate(z, v - dy))
    }
}

/// The sub-step's stiffness times the sub-step that RK4 keeps accurate.
const SUB_STEP_STIFFNESS: f64 = 0.5;
/// The most sub-steps of one step (reached above ≈ 23 m/s of stroke at a 1 ms step).
const MAX_SUB_STEPS: f64 = 1024.0;

impl Damper for SpencerDamper {
    type State = SpencerState;

    fn command_signal(&self) -> &'static Signal {
        &signals::COIL_VOLTAGE_V
    }

    fn command_range(&self) -> (f64, f64) {
        (0.0, self.params.voltage_max_v)
    }

    fn initial_state(&self) -> SpencerState {
        SpencerState { command_v: 0.0, u_v: 0.0, y_m: 0.0, z_m: 0.0 }
    }

    /// c1·ẏ + k1·x: the published force less its preload −k1·x0, which the seat's height
    /// adjustment balances at rest as it balances gravity.
    #[inline(always)]
    fn force_n(&self, s: &SpencerState, stroke: Stroke) -> f64 {
        self.force_at(s, stroke, s.u_v)
    }

    fn preload_n(&self) -> f64 {
        -self.params.k1_n_m * self.params.x0_m
    }

    /// The force at voltage `command` less the force at 0 V, y and z as they are.
    #[inline]
    fn controllable_force_n(&self, s: &SpencerState, stroke: Stroke, command: f64) -> f64 {
        self.force_at(s, stroke, command) - self.force_at(s, stroke, 0.0)
    }

    /// Closed form: F(u) − F(0) = f is the quadratic c1(u)·P(u) = T·S(u) in u, with P = α·z +
    /// c0·ẋ + k0·(x − y), S = c0 + c1 and T = f + c1(0)·P(0)/S(0); the root in [0, v_max], or the
    /// end nearer the demand where there is none.
    #[inline]
    fn command_for(&self, s: &SpencerState, stroke: Stroke, force_n: f64) -> f64 {
        let p = &self.params;
        let (x, v) = (stroke.x_m, stroke.v_m_s);
        let (pa, pb) = (
            p.alpha_a_n_m * s.z_m + p.c0a_ns_m * v + p.k0_n_m * (x - s.y_m),
            p.alpha_b_n_m_v * s.z_m + p.c0b_ns_m_v * v,
        );
        let (sa, sb) = (p.c0a_ns_m + p.c1a_ns_m, p.c0b_ns_m_v + p.c1b_ns_m_v);
        let t = force_n + p.c1a_ns_m * pa / sa;
        let (a, b, c) =
            (p.c1b_ns_m_v * pb, p.c1a_ns_m * pb + p.c1b_ns_m_v * pa - t * sb, p.c1a_ns_m * pa - t * sa);
        let hi = p.voltage_max_v;
        let inside = |u: f64| u.is_finite() && (0.0..=hi).contains(&u);
        let root = if a.abs() <= 1e-12 * (b.abs() + c.abs()) {
            Some(-c / b).filter(|u| inside(*u))
        } else {
            let disc = b * b - 4.0 * a * c;
            if disc < 0.0 {
                None
            } else {
                // The numerically stable pair of roots.
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                let (r1, r2) = (q / a, c / q);
                match (inside(r1), inside(r2)) {
                    (true, true) => Some(r1.min(r2)),
                    (true, false) => Some(r1),
                    (false, true) => Some(r2),
                    (false, false) => None,
                }
            }
        };
        root.unwrap_or_else(|| {
            let err = |u: f64| (self.controllable_force_n(s, stroke, u) - force_n).abs();
            if err(hi) < err(0.0) {
                hi
            } else {
                0.0
            }
        })
    }

    fn hold(&self, s: &mut SpencerState, command: f64) {
        s.command_v = command;
    }

    fn applied_command(&self, s: &SpencerState) -> f64 {
        s.u_v
    }

    /// The filter u̇ = −η·(u − v), exact for the command held: u over the step is the one it
    /// reaches at the step's start plus dt.
    #[inline]
    fn begin_step(&self, s: &mut SpencerState, dt_s: f64) {
        s.u_v = s.command_v + (s.u_v - s.command_v) * (-self.params.eta_per_s * dt_s).exp();
    }

    /// y and z over the step by RK4 sub-steps, the stroke linear from `from` to `to`.
    #[inline]
    fn end_step(&self, s: &mut SpencerState, from: Stroke, to: Stroke, dt_s: f64) {
        let p = &self.params;
        let c = self.at(s.u_v);
        // An upper bound of |∂ż/∂z| over the step (|ẏ| is small beside |ẋ| but bounded here too).
        let w = from.v_m_s.abs().max(to.v_m_s.abs())
            + (c.alpha * self.z_max_m + p.k0_n_m * (from.x_m.abs().max(to.x_m.abs()) + s.y_m.abs()))
                / (c.c0 + c.c1);
        let rate = self.z_stiffness_per_m * w + p.a_ratio * c.alpha / (c.c0 + c.c1);
        let n = (rate * dt_s / SUB_STEP_STIFFNESS).ceil().clamp(1.0, MAX_SUB_STEPS);
        let h = dt_s / n;
        let (dx, dv) = ((to.x_m - from.x_m) / n, (to.v_m_s - from.v_m_s) / n);
        let (mut y, mut z) = (s.y_m, s.z_m);
        for i in 0..n as usize {
            let k = i as f64;
            let (x0, v0) = (from.x_m + dx * k, from.v_m_s + dv * k);
            let (xm, vm) = (x0 + 0.5 * dx, v0 + 0.5 * dv);
            let (x1, v1) = (x0 + dx, v0 + dv);
            let (y1, z1) = self.rates(&c, x0, v0, y, z);
            let (y2, z2) = self.rates(&c, xm, vm, y + 0.5 * h * y1, z + 0.5 * h * z1);
            let (y3, z3) = self.rates(&c, xm, vm, y + 0.5 * h * y2, z + 0.5 * h * z2);
            let (y4, z4) = self.rates(&c, x1, v1, y + h * y3, z + h * z3);
            y += h / 6.0 * (y1 + 2.0 * y2 + 2.0 * y3 + y4);
            z += h / 6.0 * (z1 + 2.0 * z2 + 2.0 * z3 + z4);
        }
        s.y_m = y;
        s.z_m = z;
    }

    /// The post-yield slope at 0 V: c0·c1/(c0 + c1) of damping, k1 + k0·c1/(c0 + c1) of
    /// stiffness (the y-branch above its corner k0/(c0 + c1) ≈ 0.04 Hz); the hysteretic force
    /// α·z is not in it.
    fn linear(&self) -> LinearCoefficients {
        let p = &self.params;
        let s = p.c0a_ns_m + p.c1a_ns_m;
        LinearCoefficients {
            stiffness_n_m: p.k1_n_m + p.k0_n_m * p.c1a_ns_m / s,
            damping_ns_m: p.c0a_ns_m * p.c1a_ns_m / s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    fn damper() -> SpencerDamper {
        SpencerDamper::new(&SpencerConfig::default())
    }

    /// Drives `d` at voltage `volts` with x = X·sin(ωt) for `cycles` cycles at step `dt`; the
    /// forces of the last cycle and the work of each cycle.
    fn drive(
        d: &SpencerDamper,
        volts: f64,
        amp: f64,
        f: f64,
        dt: f64,
        cycles: usize,
    ) -> (Vec<f64>, Vec<f64>) {
        let w = 2.0 * PI * f;
        let per = (1.0 / (f * dt)).round() as usize;
        let at = |t: f64| Stroke { x_m: amp * (w * t).sin(), v_m_s: amp * w * (w * t).cos() };
        let mut s = d.initial_state();
        d.hold(&mut s, volts);
        let (mut last, mut work) = (vec![], vec![0.0; cycles]);
        for k in 0..per * cycles {
            let (a, b) = (at(k as f64 * dt), at((k + 1) as f64 * dt));
            d.begin_step(&mut s, dt);
            let fa = d.force_n(&s, a);
            let fb = d.force_n(&s, b);
            d.end_step(&mut s, a, b, dt);
            work[k / per] += 0.5 * (fa + fb) * (b.x_m - a.x_m);
            if k >= per * (cycles - 1) {
                last.push(fa);
            }
        }
        (last, work)
    }

    #[test]
    fn the_saturated_hysteresis_variable_is_the_closed_form() {
        // z_max = √(58/(136320 + 2059020)) = 5.141 mm; a long push at constant velocity reaches it.
        let d = damper();
        assert_relative_eq!(d.z_max_m(), (58.0f64 / 2195340.0).sqrt(), max_relative = 1e-12);
        let mut s = d.initial_state();
        let v = 0.1;
        for k in 0..200 {
            let (a, b) = (
                Stroke { x_m: v * k as f64 * 1e-3, v_m_s: v },
                Stroke { x_m: v * (k + 1) as f64 * 1e-3, v_m_s: v },
            );
            d.end_step(&mut s, a, b, 1e-3);
        }
        assert_relative_eq!(s.z_m, d.z_max_m(), max_relative = 1e-3);
    }

    #[test]
    fn the_1_ms_step_converges_to_a_fine_reference() {
        // A 2.5 Hz, 15 mm cycle at 0, 1 and 2 V: the force over the last cycle with 2, 1 and
        // 0.5 ms steps against a 10 µs step (the sub-steps adapt, so the error need not fall
        // monotonically; the seat's own step convergence is tested with the seat).
        let d = damper();
        for volts in [0.0, 1.0, 2.0] {
            let (fine, _) = drive(&d, volts, 0.015, 2.5, 1e-5, 3);
            let peak = fine.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for dt in [2e-3, 1e-3, 5e-4] {
                let (f, _) = drive(&d, volts, 0.015, 2.5, dt, 3);
                let stride = (dt / 1e-5).round() as usize;
                let err = f.iter().enumerate().map(|(i, v)| (v - fine[i * stride]).abs()).fold(0.0, f64::max);
                assert!(err < 1e-3 * peak, "{volts} V at {dt} s: largest error {err} N, peak {peak} N");
            }
        }
    }

    #[test]
    fn every_constant_voltage_absorbs_net_work_over_each_cycle() {
        let d = damper();
        for volts in [0.0, 0.5, 1.0, 2.0] {
            for (amp, f) in [(0.015, 2.5), (0.002, 8.0), (0.03, 0.5)] {
                let (_, work) = drive(&d, volts, amp, f, 1e-3, 3);
                for (i, w) in work.iter().enumerate().skip(1) {
                    assert!(*w > 0.0, "{volts} V, {amp} m at {f} Hz: cycle {i} absorbed {w} J");
                }
            }
        }
    }

    #[test]
    fn the_voltage_raises_the_force_and_the_inverse_finds_it() {
        let d = damper();
        let (f0, _) = drive(&d, 0.0, 0.015, 2.5, 1e-3, 3);
        let (f2, _) = drive(&d, 2.0, 0.015, 2.5, 1e-3, 3);
        let peak = |f: &[f64]| f.iter().fold(0.0f64, |m, v| m.max(*v));
        assert!(peak(&f2) > 3.0 * peak(&f0), "{} vs {}", peak(&f2), peak(&f0));
        // A post-yield state: the inverse of the controllable force round-trips.
        let mut s = d.initial_state();
        s.z_m = d.z_max_m();
        let stroke = Stroke { x_m: 0.005, v_m_s: 0.2 };
        for v in [0.1, 0.7, 1.3, 1.99] {
            let f = d.controllable_force_n(&s, stroke, v);
            assert_relative_eq!(d.command_for(&s, stroke, f), v, max_relative = 1e-9);
        }
        let (lo, hi) = d.controllable_range_n(&s, stroke);
        assert_eq!((lo, d.command_for(&s, stroke, 10.0 * hi)), (0.0, 2.0));
        assert_eq!(d.command_for(&s, stroke, -10.0), 0.0);
    }

    #[test]
    fn the_driver_filter_is_first_order_with_rate_eta() {
        let d = damper();
        let mut s = d.initial_state();
        d.hold(&mut s, 2.0);
        let tau_steps = (1.0f64 / 190.0 / 1e-5).round() as usize;
        for _ in 0..tau_steps {
            d.begin_step(&mut s, 1e-5);
        }
        assert_relative_eq!(
            s.u_v,
            2.0 * (1.0 - (-(tau_steps as f64) * 1e-5 * 190.0).exp()),
            max_relative = 1e-12
        );
        assert!((s.u_v / 2.0 - (1.0 - (-1.0f64).exp())).abs() < 1e-2);
    }

    #[test]
    fn bad_parameters_name_their_key() {
        let e = SpencerConfig { n_exponent: 0.5, ..Default::default() }
            .validate("damper.mr_spencer", &())
            .unwrap_err();
        assert_eq!(e.to_string(), "damper.mr_spencer.n_exponent must be in [1, 10], got 0.5");
        let e = SpencerConfig { eta_per_s: 0.0, ..Default::default() }
            .validate("damper.mr_spencer", &())
            .unwrap_err();
        assert!(e.to_string().starts_with("damper.mr_spencer.eta_per_s must be > 0"), "{e}");
    }
}
