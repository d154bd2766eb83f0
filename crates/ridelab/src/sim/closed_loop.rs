//! A plant under a sampled controller: the controller runs at its own rate (zero-order hold of
//! the field), the plant is integrated by RK4 at the integration step.

use super::rk4_step_with_inputs;
use crate::control::{Actuation, AnyController, Controller, Observation, SemiActiveActuator};
use crate::damper::ErDamper;
use crate::error::{Error, Result};
use nalgebra::SVector;

/// A plant with the ER damper in it: its dynamics for a held field, and what the controller sees.
/// Time enters through an exogenous input (road, platform motion) evaluated once per RK4 stage
/// time.
pub trait Plant<const N: usize> {
    /// The exogenous input at an instant.
    type Input: Copy;
    /// The input at time `t`, s.
    fn input(&self, t: f64) -> Self::Input;
    /// F_ER(E) of the plant's damper (at its present state, e.g. temperature), N (Eq. 8).
    fn controllable_force_n(&self, field_kv_mm: f64) -> f64;
    /// ṡ under input `u` with the controllable force of magnitude `f_er_n` (N) in the damper;
    /// it acts against the relative velocity.
    fn derivative(&self, u: &Self::Input, s: &SVector<f64, N>, f_er_n: f64) -> SVector<f64, N>;
    /// The controller's view of the state under input `u`.
    fn observe(&self, u: &Self::Input, s: &SVector<f64, N>) -> Observation;
}

/// The controllable damper force for a field and relative velocity: F_ER(E)·sgn(q̇1 − q̇0) (Eq. 8).
/// It always opposes the relative velocity: the ER damper never adds energy.
#[inline(always)]
pub fn er_force(damper: &ErDamper, field_kv_mm: f64, v_rel_m_s: f64) -> f64 {
    damper.controllable_force_n(field_kv_mm) * v_rel_m_s.signum()
}

/// The signed controllable force for a magnitude `f_er_n` and relative velocity: F·sgn(v_rel).
#[inline(always)]
pub fn opposing(f_er_n: f64, v_rel_m_s: f64) -> f64 {
    if v_rel_m_s > 0.0 {
        f_er_n
    } else if v_rel_m_s < 0.0 {
        -f_er_n
    } else {
        0.0
    }
}

/// A plant, a controller and the semi-active actuator, stepped together.
#[derive(Debug, Clone)]
pub struct ClosedLoop<P> {
    pub plant: P,
    pub controller: AnyController,
    pub actuator: SemiActiveActuator,
    dt_s: f64,
    hold_steps: usize,
    /// Steps until the controller samples again (0 = this step).
    steps_to_sample: usize,
    last: Actuation,
    /// F_ER of the held field, N.
    held_force_n: f64,
}

impl<P> ClosedLoop<P> {
    /// Integration step `dt_s`; the controller samples every `1/sample_rate_hz`, which must be a
    /// whole number of steps.
    pub fn new(
        plant: P,
        controller: AnyController,
        actuator: SemiActiveActuator,
        dt_s: f64,
        sample_rate_hz: f64,
    ) -> Result<Self> {
        let ratio = 1.0 / (sample_rate_hz * dt_s);
        let hold = ratio.round();
        if hold < 1.0 || (ratio - hold).abs() > 1e-6 * ratio {
            return Err(Error::invalid(
                "control.sample_rate_hz",
                format!("such that 1/(rate·sim.dt_s) is a whole number ≥ 1 (sim.dt_s = {dt_s})"),
                sample_rate_hz,
            ));
        }
        Ok(Self {
            plant,
            controller,
            actuator,
            dt_s,
            hold_steps: hold as usize,
            steps_to_sample: 0,
            last: Actuation::default(),
            held_force_n: 0.0,
        })
    }

    /// The integration step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// F_ER of the field currently held, N.
    pub fn held_force_n(&self) -> f64 {
        self.held_force_n
    }

    /// The actuation currently held.
    pub fn actuation(&self) -> &Actuation {
        &self.last
    }

    /// One integration step from `s` at `t`: samples the controller when due, then integrates.
    /// Returns the new state; [`actuation`](Self::actuation) tells what was held over the step.
    #[inline]
    pub fn step<const N: usize>(&mut self, t: f64, s: &SVector<f64, N>) -> SVector<f64, N>
    where
        P: Plant<N>,
    {
        self.step_with_slope(t, s).0
    }

    /// As [`step`](Self::step), also returning ṡ at the start of the step with the field held
    /// over it (accelerations at `t` at no extra cost).
    #[inline]
    pub fn step_with_slope<const N: usize>(
        &mut self,
        t: f64,
        s: &SVector<f64, N>,
    ) -> (SVector<f64, N>, SVector<f64, N>)
    where
        P: Plant<N>,
    {
        let plant = &self.plant;
        let inputs = [plant.input(t), plant.input(t + 0.5 * self.dt_s), plant.input(t + self.dt_s)];
        if self.steps_to_sample == 0 {
            self.steps_to_sample = self.hold_steps;
            let obs = plant.observe(&inputs[0], s);
            let demand = self.controller.demand(&obs);
            self.last =
                self.actuator.actuate(demand, obs.relative_velocity(), self.dt_s * self.hold_steps as f64);
            self.held_force_n = plant.controllable_force_n(self.last.field_kv_mm);
        }
        self.steps_to_sample -= 1;
        let force = self.held_force_n;
        rk4_step_with_inputs(s, self.dt_s, inputs, |u, s| plant.derivative(u, s, force))
    }
}
