//! The paper's seat (the ER damper of Eqs. 2–8, the rigid driver of Eq. 9) on the truck of
//! Eqs. 21–22, `N` rides stepped at once in structure-of-arrays form: the batched kernel of
//! `compare` and `sweep`.
//!
//! The plant (the coupled 16-state RK4, four derivatives a step) runs on [`Lanes`]: each
//! operation is one vector instruction over the rides. The controller and the semi-active stage
//! run once per sample per ride through the scalar code itself ([`Controller::demand`],
//! [`actuate`] with Eq. 18 and the field inversion of Eq. 19), so a ride's numbers are those of
//! [`ClosedLoop`](crate::sim::ClosedLoop) bit for bit: the same operations in the same order.

use crate::control::{actuate, AnyController, Controller, Observation, Sampler};
use crate::damper::{opposing, Damper, ErDamper, ErState};
use crate::error::{Error, Result};
use crate::lanes::{Lanes, Real};
use crate::occupant::{Occupant, RigidOccupant};
use crate::seat::{PaperState, Seat};
use crate::sim::{rk4_step_of, Slope, Stages};
use crate::truck::Truck;

/// The states of `N` rides, in the order of the scalar plant's: the truck's twelve, then q1, q̇1
/// of the seat frame and q2, q̇2 of the driver (m, m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneState<const N: usize>(pub [Lanes<N>; 16]);

impl<const N: usize> Stages for LaneState<N> {
    #[inline(always)]
    fn zero() -> Self {
        Self([Lanes::ZERO; 16])
    }
    #[inline(always)]
    fn add_scaled(&self, k: &Self, h: f64) -> Self {
        // Straight-line over the states (a loop over them would be vectorised across the
        // states, with gathers, instead of across the rides).
        let (x, k, h) = (&self.0, &k.0, Lanes::splat(h));
        macro_rules! each {
            ($($j:literal)*) => { [$(x[$j] + k[$j] * h),*] };
        }
        Self(each!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15))
    }
}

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
struct SeatLanes<const N: usize> {
    inverse_frame_mass: Lanes<N>,
    spring_n_m: Lanes<N>,
    ke_n_m: Lanes<N>,
    ce_ns_m: Lanes<N>,
    cushion_n_m: Lanes<N>,
    cushion_ns_m: Lanes<N>,
    inverse_driver_mass: Lanes<N>,
}

/// `N` rides of the paper's seat on one truck, each with its own seat, damper, driver and
/// controller, under one integration step and one controller rate.
#[derive(Debug, Clone)]
pub struct BatchedRides<const N: usize> {
    truck: Truck,
    seats: [Seat<ErDamper, RigidOccupant>; N],
    controllers: [AnyController; N],
    dampers: [ErState; N],
    coefficients: SeatLanes<N>,
    er_force_n: Lanes<N>,
    applied: Lanes<N>,
    state: LaneState<N>,
    sampler: Sampler,
    lagged: bool,
    dt_s: f64,
    steps: u64,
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
        let coefficients = SeatLanes {
            inverse_frame_mass: lane(&|i| 1.0 / seats[i].frame_mass_kg),
            spring_n_m: lane(&|i| seats[i].elements.spring.stiffness_n_m()),
            ke_n_m: lane(&|i| seats[i].damper.ke_n_m),
            ce_ns_m: lane(&|i| dampers[i].ce_ns_m),
            cushion_n_m: lane(&|i| seats[i].cushion.stiffness_n_m),
            cushion_ns_m: lane(&|i| seats[i].cushion.damping_ns_m),
            inverse_driver_mass: lane(&|i| 1.0 / seats[i].occupant.mass_kg()),
        };
        Ok(Self {
            truck,
            lagged: seats.iter().any(|s| s.damper.field_lag_s > 0.0),
            er_force_n: Lanes::from_fn(|i| dampers[i].er_force_n()),
            applied: Lanes::from_fn(|i| seats[i].damper.applied_command(&dampers[i])),
            seats,
            controllers,
            dampers,
            coefficients,
            state: LaneState::zero(),
            sampler,
            dt_s,
            steps: 0,
        })
    }

    /// Whether every state of ride `lane` is finite.
    pub fn is_finite(&self, lane: usize) -> bool {
        self.state.0.iter().all(|s| s.0[lane].is_finite())
    }

    /// Ride `i`'s F_ER and command in effect into the lanes, after its damper changed.
    #[inline(always)]
    fn held(&mut self, i: usize) {
        self.er_force_n.0[i] = self.dampers[i].er_force_n();
        self.applied.0[i] = self.seats[i].damper.applied_command(&self.dampers[i]);
    }

    /// One integration step of every ride with the road at the step's start, middle and end (as
    /// [`ClosedLoop::step`](crate::sim::ClosedLoop::step) evaluates it): the controllers sample when
    /// due, the dampers hold their command over the step. Returns the outputs at its start.
    #[inline(always)]
    pub fn step(&mut self, road: &[RoadLanes<N>; 3]) -> LaneOutputs<N> {
        let dt = self.dt_s;
        let t = self.steps as f64 * dt;
        let (q0, v0) = self.truck.config.floor_point(&self.state.0[..12]);
        if self.sampler.due() {
            for i in 0..N {
                let s = &self.state.0;
                let x = PaperState::new(s[12].0[i], s[14].0[i], s[13].0[i], s[15].0[i]);
                let obs = Observation { t_s: t, x, q0: q0.0[i], v0: v0.0[i] };
                let demand = self.controllers[i].demand(&obs);
                actuate(&self.seats[i].damper, &mut self.dampers[i], obs.stroke(), demand);
                self.held(i);
            }
        }
        if self.lagged {
            for i in 0..N {
                self.seats[i].damper.begin_step(&mut self.dampers[i], dt);
                self.held(i);
            }
        }
        let truck = &self.truck;
        let plant = PlantLanes { truck, seat: &self.coefficients, er_force_n: self.er_force_n };
        let start = self.state;
        let (next, slope) = rk4_step_of(&start, dt, *road, plant);
        self.state = next;
        self.steps += 1;
        LaneOutputs {
            cushion_accel_m_s2: slope.0[15],
            floor_accel_m_s2: truck.config.floor_point(&slope.0[..12]).1,
            travel_m: start.0[12] - q0,
            command: self.applied,
        }
    }
}

/// The plant of every ride with the dampers' F_ER held over the step.
struct PlantLanes<'a, const N: usize> {
    truck: &'a Truck,
    seat: &'a SeatLanes<N>,
    er_force_n: Lanes<N>,
}

impl<const N: usize> Slope<RoadLanes<N>, LaneState<N>> for PlantLanes<'_, N> {
    /// ṡ of every ride (the scalar plant's `SeatOn::derivative` term by term): the floor point,
    /// the suspension (k_s·x + k_e·x + c_e·ẋ + F_ER·sgn ẋ, Eq. 8), the cushion, the truck
    /// (Eq. 22) loaded by the suspension's force.
    #[inline(always)]
    fn slope(&mut self, road: &RoadLanes<N>, s: &LaneState<N>) -> LaneState<N> {
        let (truck, p, s) = (self.truck, self.seat, &s.0);
        let (q0, v0) = truck.config.floor_point(&s[..12]);
        let (x, v) = (s[12] - q0, s[13] - v0);
        let er = Lanes::from_fn(|i| opposing(self.er_force_n.0[i], v.0[i]));
        let suspension = p.spring_n_m * x + (p.ke_n_m * x + p.ce_ns_m * v + er);
        let cushion = p.cushion_n_m * (s[14] - s[12]) + p.cushion_ns_m * (s[15] - s[13]);
        let z = truck.slope(&s[..12], road.front_m, road.rear_m, suspension);
        let seat =
            [s[13], (cushion - suspension) * p.inverse_frame_mass, s[15], -cushion * p.inverse_driver_mass];
        let mut d = [Lanes::ZERO; 16];
        d[..12].copy_from_slice(&z);
        d[12..].copy_from_slice(&seat);
        LaneState(d)
    }
}
