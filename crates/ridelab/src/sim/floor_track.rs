//! A base integrated on its own: the cabin floor's motion of a truck that the seat does not load
//! (one-way coupling, the paper's as printed), recorded step by step as the coupled RK4 would
//! hand it to the seat, so that any number of seats ride one integration of the truck.
//!
//! The coupled step is RK4 over the truck's states and the seat's together, and each stage of
//! it adds `k·h` entry by entry; with a base that does not feel the seat the base's entries never
//! read the seat's. The base's own RK4, with the same operations in the same order, therefore
//! passes through the same stage states bit for bit, and the floor point at each of them is the
//! one the coupled seat saw. [`FloorStep`] keeps those four, the floor at the step's end (the
//! damper's stroke over the step) and the floor's acceleration from the first slope (what the
//! comfort metrics and SEAT take); a seat stepped on them by
//! [`ClosedLoop::step_with`](super::ClosedLoop::step_with) is the coupled ride's seat, to the
//! last bit (tested in `ride::tests`).

use super::plant::Base;
use super::platform::PlatformMotion;
use super::rk4::rk4_step_of;
use crate::road::RoadInput;
use crate::state::StateVector;

/// One step of a recorded floor.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FloorStep {
    /// The floor at the RK4 stages of the step (start, two middles, end), the first with the
    /// floor's acceleration at the step's start (m, m/s, m/s²); the others' acceleration is 0
    /// (a seat's slope does not read it).
    pub stages: [PlatformMotion; 4],
    /// The floor at the step's end, from the base's state there (m, m/s; acceleration 0).
    pub end: PlatformMotion,
    /// The road under the front wheel at the step's start, m (the ride's record of its road).
    pub road_front_m: f64,
}

// The size the chunks of `ride_floor` and `run_ahead` are chosen by (their docs quote it).
const _: () = assert!(std::mem::size_of::<FloorStep>() == 128);

/// A base on a road that the seat does not load (the one-way coupled truck), integrated on its
/// own from rest at the step `dt_s`.
#[derive(Debug, Clone)]
pub struct FloorTrack<B: Base> {
    base: B,
    state: B::State,
    dt_s: f64,
    steps: u64,
}

impl<B: Base<Input = RoadInput>> FloorTrack<B> {
    /// The base at rest; the base given back for one that feels the seat (it cannot be
    /// integrated alone).
    pub fn new(base: B, dt_s: f64) -> Result<Self, B> {
        if base.feels_seat() {
            return Err(base);
        }
        Ok(Self { base, state: B::State::zero(), dt_s, steps: 0 })
    }

    /// The base (its states stay with the track).
    pub fn into_base(self) -> B {
        self.base
    }

    /// Whether every state of the base is finite.
    pub fn is_finite(&self) -> bool {
        self.state.all_finite()
    }

    /// One step of the base: the floor as the seat sees it over the step.
    #[inline(always)]
    pub fn step(&mut self) -> FloorStep {
        let (base, dt) = (&self.base, self.dt_s);
        let t = self.steps as f64 * dt;
        let inputs = [base.input(t), base.input(t + 0.5 * dt), base.input(t + dt)];
        let mut stages = [PlatformMotion::default(); 4];
        let mut k = 0;
        let (next, slope) = rk4_step_of(&self.state, dt, inputs, |u: &B::Input, s: &B::State| {
            let (q0_m, v0_m_s) = base.floor(u, s);
            stages[k] = PlatformMotion { q0_m, v0_m_s, a0_m_s2: 0.0 };
            k += 1;
            // The seat's force is not felt: any value gives the same slope.
            base.derivative(u, s, 0.0)
        });
        stages[0].a0_m_s2 = base.floor_accel(&inputs[0], &self.state, &slope);
        let (q0_m, v0_m_s) = base.floor(&inputs[2], &next);
        self.state = next;
        self.steps += 1;
        FloorStep {
            stages,
            end: PlatformMotion { q0_m, v0_m_s, a0_m_s2: 0.0 },
            road_front_m: inputs[0].front_m,
        }
    }

    /// The next `out.len()` steps into `out`.
    pub fn fill(&mut self, out: &mut [FloorStep]) {
        for slot in out {
            *slot = self.step();
        }
    }
}
