//! The paper's seat (the ER damper of Eqs. 2–8, the rigid driver of Eq. 9) on the truck of
//! Eqs. 21–22, `N` rides stepped at once in structure-of-arrays form: the batched kernel of
//! `compare` and `sweep`.
//!
//! Two plants run on [`Lanes`], each operation one vector instruction over the rides:
//! - with one-way coupling (the paper's as printed) the truck does not feel the seat, so it is
//!   integrated once for a batch's roads ([`FloorLanesTrack`], the lanes' form of
//!   [`FloorTrack`](crate::sim::FloorTrack)) and every controller's seats ride the recorded
//!   floor ([`SeatLaneRides`]: the seat's four states, the floor at each RK4 stage);
//! - with two-way coupling the coupled 16-state RK4 ([`BatchedRides`]).
//!
//! The controller and the semi-active stage run once per sample per ride through the scalar
//! code itself ([`Controller::demand`], [`actuate`] with Eq. 18 and the field inversion of
//! Eq. 19), so a ride's numbers are those of [`ClosedLoop`](crate::sim::ClosedLoop) bit for bit:
//! the same operations in the same order.

use crate::control::{actuate, AnyController, Controller, Observation, Sampler};
use crate::damper::{opposing, Damper, ErDamper, ErState};
use crate::error::{Error, Result};
use crate::lanes::{Lanes, Real};
use crate::occupant::{Occupant, RigidOccupant};
use crate::seat::{PaperState, Seat};
use crate::sim::{rk4_step_of, Slope, Stages};
use crate::truck::Truck;

/// States of `N` rides in lanes, straight-line over the states (a loop over them would be
/// vectorised across the states, with gathers, instead of across the rides).
macro_rules! lane_states {
    ($(#[$doc:meta])* $name:ident, $len:literal, $($j:literal)*) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct $name<const N: usize>(pub [Lanes<N>; $len]);

        impl<const N: usize> $name<N> {
            /// Whether every state of ride `lane` is finite.
            pub fn finite_at(&self, lane: usize) -> bool {
                self.0.iter().all(|s| s.0[lane].is_finite())
            }
        }

        impl<const N: usize> Stages for $name<N> {
            #[inline(always)]
            fn zero() -> Self {
                Self([Lanes::ZERO; $len])
            }
            #[inline(always)]
            fn add_scaled(&self, k: &Self, h: f64) -> Self {
                let (x, k, h) = (&self.0, &k.0, Lanes::splat(h));
                Self([$(x[$j] + k[$j] * h),*])
            }
        }
    };
}

lane_states!(
    /// The states of `N` rides, in the order of the scalar plant's: the truck's twelve, then q1,
    /// q̇1 of the seat frame and q2, q̇2 of the driver (m, m/s).
    LaneState, 16, 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15
);
lane_states!(
    /// The truck's twelve states of `N` rides (Eq. 22's order; m, rad, m/s, rad/s).
    TruckLanes, 12, 0 1 2 3 4 5 6 7 8 9 10 11
);
lane_states!(
    /// The seat's states of `N` rides: q1, q̇1 of the frame, q2, q̇2 of the driver (m, m/s).
    SeatLaneState, 4, 0 1 2 3
);

/// The road under the front and rear axles of `N` rides at one instant, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadLanes<const N: usize> {
    /// Front wheel, m.
    pub front_m: Lanes<N>,
    /// Rear wheel, m.
    pub rear_m: Lanes<N>,
}

impl<const N: usize> Default for RoadLanes<N> {
    fn default() -> Self {
        Self { front_m: Lanes::ZERO, rear_m: Lanes::ZERO }
    }
}

/// The cabin floor point under the seat of `N` rides at one RK4 stage (m, m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloorPointLanes<const N: usize> {
    /// q0, m.
    pub q0_m: Lanes<N>,
    /// q̇0, m/s.
    pub v0_m_s: Lanes<N>,
}

/// One step of `N` recorded floors: the floor at the step's four RK4 stages and its
/// acceleration at the start (from the first slope), what the seats and the metrics take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloorLanes<const N: usize> {
    /// The floor at the stages (start, two middles, end).
    pub stages: [FloorPointLanes<N>; 4],
    /// q̈0 at the step's start, m/s².
    pub a0_m_s2: Lanes<N>,
}

impl<const N: usize> Default for FloorLanes<N> {
    fn default() -> Self {
        let zero = FloorPointLanes { q0_m: Lanes::ZERO, v0_m_s: Lanes::ZERO };
        Self { stages: [zero; 4], a0_m_s2: Lanes::ZERO }
    }
}

/// What a step started from, per ride: the outputs the grid's metrics take.
#[derive(Debug, Clone, Copy)]
pub struct LaneOutputs<const N: usize> {
    /// The driver's (cushion) acceleration q̈2, m/s².
    pub cushion_accel_m_s2: Lanes<N>,
    /// The cabin floor's acceleration q̈0 under the seat, m/s².
    pub floor_accel_m_s2: Lanes<N>,
    /// Suspension travel q1 − q0, m.
    pub travel_m: Lanes<N>,
    /// The damper's command in effect (the field, kV/mm).
    pub command: Lanes<N>,
}

/// The seat's coefficients per ride.
#[derive(Debug, Clone, Copy)]
struct SeatCoefficients<const N: usize> {
    inverse_frame_mass: Lanes<N>,
    spring_n_m: Lanes<N>,
    ke_n_m: Lanes<N>,
    ce_ns_m: Lanes<N>,
    cushion_n_m: Lanes<N>,
    cushion_ns_m: Lanes<N>,
    inverse_driver_mass: Lanes<N>,
}

impl<const N: usize> SeatCoefficients<N> {
    /// ṡ of every ride's seat on the floor (`q0`, `v0`) with the dampers' F_ER held (the scalar
    /// `Seat::derivative` term by term: k_s·x + k_e·x + c_e·ẋ + F_ER·sgn ẋ of Eq. 8, the
    /// cushion), and the suspension's force on the floor, N.
    #[inline(always)]
    fn slope(
        &self,
        er_force_n: Lanes<N>,
        q0: Lanes<N>,
        v0: Lanes<N>,
        s: &[Lanes<N>; 4],
    ) -> ([Lanes<N>; 4], Lanes<N>) {
        let (x, v) = (s[0] - q0, s[1] - v0);
        let er = Lanes::from_fn(|i| opposing(er_force_n.0[i], v.0[i]));
        let suspension = self.spring_n_m * x + (self.ke_n_m * x + self.ce_ns_m * v + er);
        let cushion = self.cushion_n_m * (s[2] - s[0]) + self.cushion_ns_m * (s[3] - s[1]);
        let seat = [
            s[1],
            (cushion - suspension) * self.inverse_frame_mass,
            s[3],
            -cushion * self.inverse_driver_mass,
        ];
        (seat, suspension)
    }
}

/// `N` rides' seats, dampers and controllers under one integration step and one controller
/// rate: what both plants share.
#[derive(Debug, Clone)]
struct LaneSeats<const N: usize> {
    seats: [Seat<ErDamper, RigidOccupant>; N],
    controllers: [AnyController; N],
    dampers: [ErState; N],
    coefficients: SeatCoefficients<N>,
    er_force_n: Lanes<N>,
    applied: Lanes<N>,
    sampler: Sampler,
    lagged: bool,
    dt_s: f64,
    steps: u64,
}

impl<const N: usize> LaneSeats<N> {
    fn new(
        seats: [Seat<ErDamper, RigidOccupant>; N],
        controllers: [AnyController; N],
        dt_s: f64,
        sample_rate_hz: f64,
    ) -> Result<Self> {
        let sampler = Sampler::new(dt_s, sample_rate_hz)?;
        if seats.iter().any(|s| s.damper.thermal.is_some()) {
            return Err(Error::invalid(
                "batched rides' dampers",
                "without a thermal model (run it on the scalar ClosedLoop)",
                "a damper with one",
            ));
        }
        let dampers = seats.map(|s| s.damper.initial_state());
        let lane = |f: &dyn Fn(usize) -> f64| Lanes::from_fn(f);
        let coefficients = SeatCoefficients {
            inverse_frame_mass: lane(&|i| 1.0 / seats[i].frame_mass_kg),
            spring_n_m: lane(&|i| seats[i].elements.spring.stiffness_n_m()),
            ke_n_m: lane(&|i| seats[i].damper.ke_n_m),
            ce_ns_m: lane(&|i| dampers[i].ce_ns_m),
            cushion_n_m: lane(&|i| seats[i].cushion.stiffness_n_m),
            cushion_ns_m: lane(&|i| seats[i].cushion.damping_ns_m),
            inverse_driver_mass: lane(&|i| 1.0 / seats[i].occupant.mass_kg()),
        };
        Ok(Self {
            lagged: seats.iter().any(|s| s.damper.field_lag_s > 0.0),
            er_force_n: Lanes::from_fn(|i| dampers[i].er_force_n()),
            applied: Lanes::from_fn(|i| seats[i].damper.applied_command(&dampers[i])),
            seats,
            controllers,
            dampers,
            coefficients,
            sampler,
            dt_s,
            steps: 0,
        })
    }

    /// Ride `i`'s F_ER and command in effect into the lanes, after its damper changed.
    #[inline(always)]
    fn held(&mut self, i: usize) {
        self.er_force_n.0[i] = self.dampers[i].er_force_n();
        self.applied.0[i] = self.seats[i].damper.applied_command(&self.dampers[i]);
    }

    /// The start of a step with the seats in `s` on the floor (`q0`, `v0`): the controllers
    /// sample when due and the dampers take their command for the step (as
    /// [`ClosedLoop::step`](crate::sim::ClosedLoop::step) does).
    #[inline(always)]
    fn begin_step(&mut self, s: &[Lanes<N>; 4], q0: Lanes<N>, v0: Lanes<N>) {
        let t = self.steps as f64 * self.dt_s;
        if self.sampler.due() {
            for i in 0..N {
                let x = PaperState::new(s[0].0[i], s[2].0[i], s[1].0[i], s[3].0[i]);
                let obs = Observation { t_s: t, x, q0: q0.0[i], v0: v0.0[i] };
                let demand = self.controllers[i].demand(&obs);
                actuate(&self.seats[i].damper, &mut self.dampers[i], obs.stroke(), demand);
                self.held(i);
            }
        }
        if self.lagged {
            for i in 0..N {
                self.seats[i].damper.begin_step(&mut self.dampers[i], self.dt_s);
                self.held(i);
            }
        }
        self.steps += 1;
    }
}

/// `N` rides of the paper's seat on one two-way coupled truck, each with its own seat, damper,
/// driver and controller, under one integration step and one controller rate.
#[derive(Debug, Clone)]
pub struct BatchedRides<const N: usize> {
    truck: Truck,
    seats: LaneSeats<N>,
    state: LaneState<N>,
}

impl<const N: usize> BatchedRides<N> {
    /// The rides at rest: integration step `dt_s`, the controllers sampled at `sample_rate_hz`
    /// (a whole number of steps). An error for a damper with a thermal model (whose c_e and F_ER
    /// change as it warms: the kernel holds c_e per ride; a ride has no thermal model).
    pub fn new(
        truck: Truck,
        seats: [Seat<ErDamper, RigidOccupant>; N],
        controllers: [AnyController; N],
        dt_s: f64,
        sample_rate_hz: f64,
    ) -> Result<Self> {
        let seats = LaneSeats::new(seats, controllers, dt_s, sample_rate_hz)?;
        Ok(Self { truck, seats, state: LaneState::zero() })
    }

    /// Whether every state of ride `lane` is finite.
    pub fn is_finite(&self, lane: usize) -> bool {
        self.state.finite_at(lane)
    }

    /// One integration step of every ride with the road at the step's start, middle and end (as
    /// [`ClosedLoop::step`](crate::sim::ClosedLoop::step) evaluates it): the controllers sample when
    /// due, the dampers hold their command over the step. Returns the outputs at its start.
    #[inline(always)]
    pub fn step(&mut self, road: &[RoadLanes<N>; 3]) -> LaneOutputs<N> {
        let s = &self.state.0;
        let (q0, v0) = self.truck.config.floor_point(&s[..12]);
        self.seats.begin_step(&[s[12], s[13], s[14], s[15]], q0, v0);
        let (truck, seats) = (&self.truck, &self.seats);
        let plant = PlantLanes { truck, seat: &seats.coefficients, er_force_n: seats.er_force_n };
        let start = self.state;
        let (next, slope) = rk4_step_of(&start, seats.dt_s, *road, plant);
        self.state = next;
        LaneOutputs {
            cushion_accel_m_s2: slope.0[15],
            floor_accel_m_s2: truck.config.floor_point(&slope.0[..12]).1,
            travel_m: start.0[12] - q0,
            command: seats.applied,
        }
    }
}

/// The coupled plant of every ride with the dampers' F_ER held over the step.
struct PlantLanes<'a, const N: usize> {
    truck: &'a Truck,
    seat: &'a SeatCoefficients<N>,
    er_force_n: Lanes<N>,
}

impl<const N: usize> Slope<RoadLanes<N>, LaneState<N>> for PlantLanes<'_, N> {
    /// ṡ of every ride (the scalar plant's `SeatOn::derivative` term by term): the floor point,
    /// the seat, the truck (Eq. 22) loaded by the suspension's force.
    #[inline(always)]
    fn slope(&mut self, road: &RoadLanes<N>, s: &LaneState<N>) -> LaneState<N> {
        let (truck, s) = (self.truck, &s.0);
        let (q0, v0) = truck.config.floor_point(&s[..12]);
        let (seat, suspension) = self.seat.slope(self.er_force_n, q0, v0, &[s[12], s[13], s[14], s[15]]);
        let z = truck.slope(&s[..12], road.front_m, road.rear_m, suspension);
        let mut d = [Lanes::ZERO; 16];
        d[..12].copy_from_slice(&z);
        d[12..].copy_from_slice(&seat);
        LaneState(d)
    }
}

/// The one-way coupled truck of `N` rides integrated on its own: each step's floor as the
/// coupled RK4 hands it to the seat (see [`FloorTrack`](crate::sim::FloorTrack)), for any
/// number of seats.
#[derive(Debug, Clone)]
pub struct FloorLanesTrack<const N: usize> {
    truck: Truck,
    state: TruckLanes<N>,
    dt_s: f64,
}

impl<const N: usize> FloorLanesTrack<N> {
    /// The trucks at rest; `None` for a two-way coupled truck (it feels its seat).
    pub fn new(truck: Truck, dt_s: f64) -> Option<Self> {
        (!truck.feels_seat()).then(|| Self { truck, state: TruckLanes::zero(), dt_s })
    }

    /// Whether every state of ride `lane`'s truck is finite.
    pub fn is_finite(&self, lane: usize) -> bool {
        self.state.finite_at(lane)
    }

    /// One step on the road at the step's start, middle and end: the floor over it.
    #[inline(always)]
    pub fn step(&mut self, road: &[RoadLanes<N>; 3]) -> FloorLanes<N> {
        let mut recording = RecordingTruck { truck: &self.truck, floor: FloorLanes::default(), stage: 0 };
        let (next, slope) = rk4_step_of(&self.state, self.dt_s, *road, &mut recording);
        let mut floor = recording.floor;
        floor.a0_m_s2 = self.truck.config.floor_point(&slope.0).1;
        self.state = next;
        floor
    }
}

/// The trucks' slope that records the floor at each stage it is evaluated at. A model type, not
/// a closure: its `slope` is always inlined, so it is compiled with the instructions of the
/// kernel path that steps it (a closure would be called, compiled for the baseline).
struct RecordingTruck<'a, const N: usize> {
    truck: &'a Truck,
    floor: FloorLanes<N>,
    stage: usize,
}

impl<const N: usize> Slope<RoadLanes<N>, TruckLanes<N>> for &mut RecordingTruck<'_, N> {
    #[inline(always)]
    fn slope(&mut self, road: &RoadLanes<N>, s: &TruckLanes<N>) -> TruckLanes<N> {
        let (q0_m, v0_m_s) = self.truck.config.floor_point(&s.0);
        self.floor.stages[self.stage] = FloorPointLanes { q0_m, v0_m_s };
        self.stage += 1;
        // One-way: the seat's force is not felt.
        TruckLanes(self.truck.slope(&s.0, road.front_m, road.rear_m, Lanes::ZERO))
    }
}

/// The seats' slope on a recorded floor with the dampers' F_ER held over the step (a model
/// type, as [`RecordingTruck`]).
struct SeatsOnFloor<'a, const N: usize> {
    seat: &'a SeatCoefficients<N>,
    er_force_n: Lanes<N>,
}

impl<const N: usize> Slope<FloorPointLanes<N>, SeatLaneState<N>> for SeatsOnFloor<'_, N> {
    #[inline(always)]
    fn slope(&mut self, f: &FloorPointLanes<N>, s: &SeatLaneState<N>) -> SeatLaneState<N> {
        SeatLaneState(self.seat.slope(self.er_force_n, f.q0_m, f.v0_m_s, &s.0).0)
    }
}

/// `N` rides of the paper's seat, each with its own seat, damper, driver and controller, on
/// recorded floors ([`FloorLanesTrack`]).
#[derive(Debug, Clone)]
pub struct SeatLaneRides<const N: usize> {
    seats: LaneSeats<N>,
    state: SeatLaneState<N>,
}

impl<const N: usize> SeatLaneRides<N> {
    /// The rides at rest (as [`BatchedRides::new`]).
    pub fn new(
        seats: [Seat<ErDamper, RigidOccupant>; N],
        controllers: [AnyController; N],
        dt_s: f64,
        sample_rate_hz: f64,
    ) -> Result<Self> {
        let seats = LaneSeats::new(seats, controllers, dt_s, sample_rate_hz)?;
        Ok(Self { seats, state: SeatLaneState::zero() })
    }

    /// Whether every state of ride `lane`'s seat is finite.
    pub fn is_finite(&self, lane: usize) -> bool {
        self.state.finite_at(lane)
    }

    /// One integration step of every ride on the floor of the step. Returns the outputs at its
    /// start.
    #[inline(always)]
    pub fn step(&mut self, floor: &FloorLanes<N>) -> LaneOutputs<N> {
        let start = floor.stages[0];
        self.seats.begin_step(&self.state.0, start.q0_m, start.v0_m_s);
        let seats = &self.seats;
        let on_floor = SeatsOnFloor { seat: &seats.coefficients, er_force_n: seats.er_force_n };
        let from = self.state;
        let (next, slope) = rk4_step_of(&from, seats.dt_s, floor.stages, on_floor);
        self.state = next;
        LaneOutputs {
            cushion_accel_m_s2: slope.0[3],
            floor_accel_m_s2: floor.a0_m_s2,
            travel_m: from.0[0] - start.q0_m,
            command: seats.applied,
        }
    }
}
