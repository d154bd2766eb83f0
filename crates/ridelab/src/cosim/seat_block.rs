//! The seat as a block: the closed loop of the seat on a base, with its named outputs.

use super::block::Block;
use super::outputs::SeatOutputs;
use crate::control::Controller;
use crate::damper::Damper;
use crate::error::Result;
use crate::occupant::Occupant;
use crate::seat::Seat;
use crate::signals::{self, Signal};
use crate::sim::{Base, ClosedLoop, FloorStep, Held, Prescribed, SeatOn, StateVector, StepStart};

/// The seat (damper `D`, occupant `O`) under controller `C` on the base `B`, as one block.
#[derive(Debug, Clone)]
pub struct SeatBlock<B: Base, D: Damper, O: Occupant, C> {
    /// The closed loop it steps.
    pub lp: ClosedLoop<SeatOn<B, D, O>, C>,
    ports: Vec<Signal>,
    now: SeatOutputs,
}

/// The seat block driven by an external floor motion held over each step (inputs `floor_m`
/// and `floor_velocity_m_s`).
pub type HeldSeatBlock<D, O, C> = SeatBlock<Prescribed<Held>, D, O, C>;

/// The inputs of a held seat block.
const HELD_INPUTS: [Signal; 2] = [signals::FLOOR_M, signals::FLOOR_VELOCITY_M_S];

/// The bounds of the held inputs: a cabin floor moves centimetres at under a metre a second; a
/// metre or 10 m/s is a driver sending the wrong unit or a diverged model, not a road.
const HELD_BOUNDS: [f64; 2] = [1.0, 10.0];

impl<B: Base, D: Damper, O: Occupant, C: Controller> SeatBlock<B, D, O, C> {
    /// The block of `seat` on `base` under `controller`, integrated at `dt_s`, the controller
    /// sampling at `sample_rate_hz`.
    pub fn new(seat: Seat<D, O>, base: B, controller: C, dt_s: f64, sample_rate_hz: f64) -> Result<Self> {
        let mut ports = vec![
            signals::Q1_M,
            signals::Q2_M,
            signals::TRAVEL_M,
            signals::CUSHION_ACCEL_M_S2,
            signals::DAMPER_FORCE_N,
            signals::DEMAND_N,
            *seat.damper.command_signal(),
        ];
        if seat.occupant.head_accel(&O::State::zero()).is_some() {
            ports.push(signals::HEAD_ACCEL_M_S2);
        }
        let lp = ClosedLoop::new(SeatOn { base, seat }, controller, dt_s, sample_rate_hz)?;
        let mut block = Self { lp, ports, now: SeatOutputs::default() };
        block.now = block.current_outputs();
        Ok(block)
    }

    /// One internal step; returns what it started from.
    #[inline]
    pub fn advance(&mut self) -> StepStart<SeatOn<B, D, O>> {
        self.lp.step()
    }

    /// The outputs at the start of a step as the controller and the metrics see them (the
    /// damper in the state it holds over the step).
    #[inline]
    pub fn outputs_at(&self, start: &StepStart<SeatOn<B, D, O>>) -> SeatOutputs {
        let plant = &self.lp.plant;
        SeatOutputs::of(
            plant,
            start.t_s,
            &start.input,
            &start.state,
            &start.slope,
            &start.damper,
            self.lp.actuation(),
        )
    }

    /// The outputs now (at the end of the last step).
    pub fn current_outputs(&self) -> SeatOutputs {
        let t = self.lp.time_s();
        let u = self.lp.plant.base.input(t);
        let slope = self.lp.slope_now();
        SeatOutputs::of(
            &self.lp.plant,
            t,
            &u,
            self.lp.state(),
            &slope,
            self.lp.damper_state(),
            self.lp.actuation(),
        )
    }

    /// The signal of the damper's command.
    pub fn command_signal(&self) -> &'static Signal {
        self.lp.plant.seat.damper.command_signal()
    }
}

impl<D: Damper, O: Occupant, C: Controller> HeldSeatBlock<D, O, C> {
    /// The seat under `controller` driven by a floor motion held over each step.
    pub fn held(seat: Seat<D, O>, controller: C, dt_s: f64, sample_rate_hz: f64) -> Result<Self> {
        Self::new(seat, Prescribed { motion: Held::default() }, controller, dt_s, sample_rate_hz)
    }

    /// One internal step on a recorded floor: the floor at each RK4 stage of a base integrated
    /// on its own ([`FloorTrack`](crate::sim::FloorTrack)), which steps the seat exactly as on
    /// that base. Returns what the step started from.
    #[inline]
    pub fn advance_on(&mut self, floor: &FloorStep) -> StepStart<SeatOn<Prescribed<Held>, D, O>> {
        self.lp.step_with(&floor.stages, &floor.end)
    }
}

impl<D: Damper, O: Occupant, C: Controller> Block for HeldSeatBlock<D, O, C> {
    fn inputs(&self) -> &[Signal] {
        &HELD_INPUTS
    }

    fn outputs(&self) -> &[Signal] {
        &self.ports
    }

    fn input_bound(&self, index: usize) -> f64 {
        HELD_BOUNDS.get(index).copied().unwrap_or(0.0)
    }

    fn set_input(&mut self, index: usize, value: f64) -> Result<()> {
        self.check_input(index, value)?;
        let floor = &mut self.lp.plant.base.motion.0;
        if index == 0 {
            floor.q0_m = value;
        } else {
            floor.v0_m_s = value;
        }
        // The floor feeds the travel and the damper's force through at once.
        self.now = self.current_outputs();
        Ok(())
    }

    fn output(&self, index: usize) -> f64 {
        let cmd = self.command_signal();
        self.ports.get(index).and_then(|s| self.now.value(s, cmd)).unwrap_or(f64::NAN)
    }

    fn step(&mut self, dt_s: f64) -> Result<()> {
        let n = self.steps_in(dt_s)?;
        for _ in 0..n {
            self.lp.step();
        }
        self.now = self.current_outputs();
        Ok(())
    }

    fn reset(&mut self) {
        self.lp.reset();
        self.lp.plant.base.motion = Held::default();
        self.now = self.current_outputs();
    }

    fn time_s(&self) -> f64 {
        self.lp.time_s()
    }

    fn internal_step_s(&self) -> f64 {
        self.lp.dt_s()
    }
}

#[cfg(test)]
mod tests {
    use crate::control::ControllerKind;
    use crate::system::System;

    #[test]
    fn a_step_must_be_a_whole_number_of_internal_steps_and_names_must_exist() {
        let mut b = System::default().seat_block(ControllerKind::Smc).unwrap();
        let e = b.step(1.5e-3).unwrap_err().to_string();
        assert!(e.starts_with("communication step (s) must be a whole multiple"), "{e}");
        assert!(b.step(0.0).is_err() && b.step(f64::NAN).is_err());
        let e = b.set("floor_q0_m", 0.1).unwrap_err().to_string();
        assert_eq!(e, "input must be one of floor_m, floor_velocity_m_s, got \"floor_q0_m\"");
        assert!(b.get("head_accel_m_s2").is_err(), "a rigid driver has no head");
        b.step(5e-3).unwrap();
        assert!((b.time_s() - 5e-3).abs() < 1e-15);
    }

    #[test]
    fn inputs_beyond_their_bounds_and_steps_beyond_the_maximum_are_refused_and_change_nothing() {
        use crate::cosim::block::MAX_STEPS_PER_CALL;
        let mut b = System::default().seat_block(ControllerKind::Smc).unwrap();
        b.set("floor_m", 0.01).unwrap();
        b.step(0.1).unwrap();
        let before = (b.get("q2_m").unwrap(), b.get("travel_m").unwrap(), b.time_s());
        for (name, v) in [
            ("floor_m", 1e300),
            ("floor_m", -1.5),
            ("floor_velocity_m_s", f64::INFINITY),
            ("floor_velocity_m_s", f64::NAN),
        ] {
            let e = b.set(name, v).unwrap_err().to_string();
            assert!(e.contains(name) && e.contains(&crate::error::Num(v).to_string()), "{e}");
        }
        assert_eq!(b.set_input(2, 0.0).unwrap_err().to_string(), "input index must be < 2, got 2");
        let e = b.step(1e9).unwrap_err().to_string();
        assert!(
            e.contains(&format!("at most {MAX_STEPS_PER_CALL} internal steps"))
                && e.ends_with("got 1000000000"),
            "{e}"
        );
        assert_eq!((b.get("q2_m").unwrap(), b.get("travel_m").unwrap(), b.time_s()), before, "unchanged");
        b.set("floor_m", 1.0).unwrap();
        b.step(MAX_STEPS_PER_CALL as f64 * 1e-3).unwrap();
    }

    #[test]
    fn a_lifted_floor_lifts_the_seat_and_reset_returns_to_rest() {
        let mut b = System::default().seat_block(ControllerKind::Passive).unwrap();
        b.set("floor_m", 0.01).unwrap();
        b.step(5.0).unwrap();
        // A static lift is an equilibrium with the seat lifted by as much: no travel, no force.
        assert!((b.get("q2_m").unwrap() - 0.01).abs() < 1e-6);
        assert!(b.get("travel_m").unwrap().abs() < 1e-6);
        assert!(b.get("damper_force_n").unwrap().abs() < 1e-2);
        b.reset();
        assert_eq!((b.time_s(), b.get("q2_m").unwrap()), (0.0, 0.0));
    }
}
