//! A plant under a sampled controller: the controller runs at its own rate (zero-order hold of
//! the damper's command), the semi-active stage turns its demand into a command for any damper,
//! the plant is integrated by RK4 at the integration step with the damper's state held over it.

use super::plant::Plant;
use super::rk4::{rk4_step_of, StageInputs};
use crate::control::{actuate, Actuation, Controller, Sampler};
use crate::damper::Damper;
use crate::error::Result;
use crate::state::StateVector;

/// The damper state of a plant.
pub type DamperStateOf<P> = <<P as Plant>::Damper as Damper>::State;

/// What one step started from: the time, the input, the state and its slope with the damper's
/// command held over the step (the accelerations at the step's start at no extra cost).
pub struct StepStart<P: Plant> {
    /// Time at the step's start, s.
    pub t_s: f64,
    /// The input at that time.
    pub input: P::Input,
    /// The state at that time.
    pub state: P::State,
    /// ṡ at that time.
    pub slope: P::State,
    /// The damper's state held over the step.
    pub damper: DamperStateOf<P>,
}

/// A plant, a controller and the semi-active stage, stepped together. Generic over both: no
/// dynamic dispatch in the step.
#[derive(Debug, Clone)]
pub struct ClosedLoop<P: Plant, C> {
    /// The plant.
    pub plant: P,
    /// The controller.
    pub controller: C,
    state: P::State,
    damper: DamperStateOf<P>,
    sampler: Sampler,
    dt_s: f64,
    steps: u64,
    last: Actuation,
}

impl<P: Plant, C: Controller> ClosedLoop<P, C> {
    /// The loop at rest: integration step `dt_s`; the controller samples every
    /// `1/sample_rate_hz`, which must be a whole number of steps.
    pub fn new(plant: P, controller: C, dt_s: f64, sample_rate_hz: f64) -> Result<Self> {
        let sampler = Sampler::new(dt_s, sample_rate_hz)?;
        let (state, damper) = (plant.rest(), plant.damper().initial_state());
        Ok(Self { plant, controller, state, damper, sampler, dt_s, steps: 0, last: Actuation::default() })
    }

    /// Back to rest at t = 0 (controller reset too).
    pub fn reset(&mut self) {
        self.state = self.plant.rest();
        self.damper = self.plant.damper().initial_state();
        self.sampler.reset();
        self.controller.reset();
        self.steps = 0;
        self.last = Actuation::default();
    }

    /// The integration step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Steps taken since rest.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The time, s (steps × dt, so that no rounding accumulates).
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.dt_s
    }

    /// The plant's state now.
    pub fn state(&self) -> &P::State {
        &self.state
    }

    /// The damper's state now.
    pub fn damper_state(&self) -> &DamperStateOf<P> {
        &self.damper
    }

    /// The damper's state, to change (e.g. its temperature in a test).
    pub fn damper_state_mut(&mut self) -> &mut DamperStateOf<P> {
        &mut self.damper
    }

    /// What the stage did at the last sample, with the command applied over the last step.
    pub fn actuation(&self) -> &Actuation {
        &self.last
    }

    /// ṡ now, with the damper's state as it is.
    pub fn slope_now(&self) -> P::State {
        let u = self.plant.input(self.time_s());
        self.plant.derivative(&u, &self.state, &self.damper)
    }

    /// One integration step: samples the controller when due, then integrates. Returns what the
    /// step started from.
    #[inline]
    pub fn step(&mut self) -> StepStart<P> {
        let dt = self.dt_s;
        let t = self.steps as f64 * dt;
        let plant = &self.plant;
        let inputs = [plant.input(t), plant.input(t + 0.5 * dt), plant.input(t + dt)];
        let end = inputs[2];
        self.step_with(&inputs, &end)
    }

    /// [`step`](Self::step) with the input of each RK4 stage given (`inputs`, the first at the
    /// step's start) and the input at its end with the state there (`end`, for the damper's
    /// stroke over the step): a seat on a floor recorded from a truck integrated on its own
    /// ([`FloorTrack`](super::FloorTrack)) steps exactly as on the truck.
    #[inline]
    pub fn step_with(&mut self, inputs: &impl StageInputs<P::Input>, end: &P::Input) -> StepStart<P> {
        let dt = self.dt_s;
        let t = self.steps as f64 * dt;
        let plant = &self.plant;
        let first = *inputs.stage(0);
        if self.sampler.due() {
            let obs = plant.observe(t, &first, &self.state);
            let demand = self.controller.demand(&obs);
            self.last = actuate(plant.damper(), &mut self.damper, obs.stroke(), demand);
        }
        let damper = plant.damper();
        damper.begin_step(&mut self.damper, dt);
        self.last.applied = damper.applied_command(&self.damper);
        let held = self.damper;
        let from = plant.stroke(&first, &self.state);
        let start = self.state;
        let (next, slope) =
            rk4_step_of(&self.state, dt, inputs, |u: &P::Input, s: &P::State| plant.derivative(u, s, &held));
        damper.end_step(&mut self.damper, from, plant.stroke(end, &next), dt);
        self.state = next;
        self.steps += 1;
        StepStart { t_s: t, input: first, state: start, slope, damper: held }
    }

    /// True while every state is finite.
    pub fn is_finite(&self) -> bool {
        self.state.all_finite()
    }
}
