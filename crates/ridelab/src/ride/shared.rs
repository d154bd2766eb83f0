//! Rides on one floor. In the paper's one-way coupling the cabin floor's motion depends only on
//! the truck, its road, speed and seed, and the step; the rides of a grid's cell (its
//! controllers) and of cells that differ only in the seat (driver masses, designs, sweep points)
//! can therefore ride one integration of the truck. [`ride_floor`] records that floor
//! ([`FloorTrack`]: the floor at each RK4 stage, as the coupled step hands it to the seat)
//! chunk by chunk and lets every ride step its seat, controller and metrics over each chunk,
//! the rides in parallel. Each ride gives the bytes [`run`](super::run) gives it alone (tested in
//! `ride::tests`). A ride is called once a chunk through [`FloorRide`]; within the chunk its
//! models are compiled concretely, so the steps have no dynamic dispatch.
//!
//! This is how the grid runs the rides its batched kernel does not cover (another damper or
//! occupant, the seat's elements, the frequency-domain weighting, a shock road).

use super::config::RideConfig;
use super::road::RideRoad;
use super::run::{run, OnFloor, RideSinks};
use super::summary::RideResult;
use crate::control::{Controller, ControllerKind};
use crate::cosim::HeldSeatBlock;
use crate::damper::Damper;
use crate::error::Result;
use crate::occupant::Occupant;
use crate::road::{RoadProfile, RoadSpec};
use crate::sim::{run_ahead_in_pool, FloorStep, FloorTrack, TruckOnRoad};
use crate::system::System;
use crate::truck::Truck;
use rayon::prelude::*;

/// Floor steps recorded at a time and read by every ride: 128 B a step, 128 KiB a chunk, which
/// a core's second-level cache holds while the rides read it.
const CHUNK_STEPS: usize = 1024;

/// A ride stepped chunk by chunk on a floor that other rides ride too: its seat, controller and
/// sinks.
pub trait FloorRide: Send {
    /// Steps of the ride, run-in included.
    fn steps(&self) -> usize;
    /// Steps the ride over `floor`, the floor of its steps `first..` (those beyond its end are
    /// left).
    fn ride(&mut self, floor: &[FloorStep], first: usize);
    /// Its result once every step is in; `floor_finite`: whether the truck stayed finite.
    fn finish(self: Box<Self>, floor_finite: bool) -> Result<RideResult>;
}

/// A seat of concrete models on the floor, with its sinks.
struct SeatRide<'a, D: Damper, O: Occupant, C> {
    block: HeldSeatBlock<D, O, C>,
    sinks: RideSinks<'a>,
}

impl<D, O, C> FloorRide for SeatRide<'_, D, O, C>
where
    D: Damper,
    O: Occupant,
    C: Controller,
    HeldSeatBlock<D, O, C>: Send,
{
    fn steps(&self) -> usize {
        self.sinks.steps()
    }

    fn ride(&mut self, floor: &[FloorStep], first: usize) {
        let end = self.steps().clamp(first, first + floor.len());
        let mut next = floor[..end - first].iter();
        let mut seat = OnFloor { block: &mut self.block, next: || next.next().copied().unwrap_or_default() };
        self.sinks.ride(&mut seat, first..end);
    }

    fn finish(self: Box<Self>, floor_finite: bool) -> Result<RideResult> {
        let finite = floor_finite && self.block.lp.is_finite();
        self.sinks.finish(finite)
    }
}

/// The ride of `controller` on the system's seat over `spec` (its road and speed those of
/// `cfg`), ready to ride the floor that [`ride_floor`] records for the system's truck.
pub fn floor_ride<'a, C: Controller + Send + 'a>(
    system: &'a System,
    cfg: &'a RideConfig,
    controller: C,
    spec: &'a RoadSpec,
) -> Result<Box<dyn FloorRide + 'a>> {
    crate::with_seat!(system, |seat| {
        let sinks = RideSinks::new(system, cfg, spec, controller.name(), &seat)?;
        let block = HeldSeatBlock::held(seat, controller, system.dt_s, system.control.sample_rate_hz)?;
        Ok(Box::new(SeatRide { block, sinks }) as Box<dyn FloorRide + 'a>)
    })
}

/// Steps `rides` on one floor, that of `truck` on `road` at the step `dt_s` (every ride's
/// system has this truck and step, and its ride this road, speed and seed; a road read whole
/// covers the longest ride), as far as the longest ride, the truck a chunk ahead of the rides
/// (beside them in the pool); `progress` once per ride, as the steps go. Whether the truck stayed
/// finite; `None` for a truck that feels the seat (two-way coupling), which has no floor of its
/// own: its rides are [`run`](super::run) one by one.
pub fn ride_floor<R: RoadProfile + Send>(
    truck: Truck,
    road: R,
    dt_s: f64,
    rides: &mut [Box<dyn FloorRide + '_>],
    progress: &(dyn Fn() + Sync),
) -> Option<bool> {
    let mut track = FloorTrack::new(TruckOnRoad { truck, road }, dt_s).ok()?;
    let steps = rides.iter().map(|r| r.steps()).max().unwrap_or(0);
    let mut told = RidesDone::new(rides.len(), steps);
    run_ahead_in_pool(
        steps,
        CHUNK_STEPS,
        |into: &mut [FloorStep], _| track.fill(into),
        |chunk, first| rides.par_iter_mut().for_each(|r| r.ride(chunk, first)),
        |done| told.advance(done, progress),
    );
    Some(track.is_finite())
}

/// Rides stepped together (a batch's lanes, the rides of one floor) reported done in proportion
/// to their steps, so that a progress bar moves within about one ride's work instead of once at
/// the end of all of them.
pub(crate) struct RidesDone {
    rides: usize,
    steps: usize,
    told: usize,
}

impl RidesDone {
    /// `rides` rides of `steps` steps to report.
    pub fn new(rides: usize, steps: usize) -> Self {
        Self { rides, steps, told: 0 }
    }

    /// After `done` of the steps: one `progress` call per ride now counted done (all of them
    /// once `done == steps`).
    pub fn advance(&mut self, done: usize, progress: &(dyn Fn() + Sync)) {
        let due = self.rides * done / self.steps;
        for _ in self.told..due {
            progress();
        }
        self.told = self.told.max(due);
    }
}

/// Runs `rides` (each its system, settings and controller, or the error of making them) on the
/// road `spec`, `road` planned for the longest of them; their systems share a truck and a step.
/// With one-way coupling they ride one floor ([`ride_floor`]), with two-way each its own truck
/// ([`run`], in parallel). Each ride's result in order; `progress` after each.
pub fn run_on_one_floor<'a, C: Controller + Send + 'a>(
    rides: Vec<Result<(&'a System, &'a RideConfig, C)>>,
    spec: &'a RoadSpec,
    road: &'a RideRoad,
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<RideResult>> {
    let first = rides.iter().find_map(|r| r.as_ref().ok().map(|(s, _, _)| *s));
    let Some(first) = first.filter(|s| !s.truck.feels_seat()) else {
        return rides
            .into_par_iter()
            .map(|r| {
                let result = r.and_then(|(s, c, controller)| run(s, c, controller, spec, road));
                progress();
                result
            })
            .collect();
    };
    let mut made = Vec::with_capacity(rides.len());
    let slots: Vec<Result<()>> = rides
        .into_iter()
        .map(|r| {
            let ride = r.and_then(|(s, c, controller)| floor_ride(s, c, controller, spec));
            ride.map(|r| made.push(r)).inspect_err(|_| progress())
        })
        .collect();
    let (truck, dt) = (first.truck, first.dt_s);
    let finite = match road {
        RideRoad::Streamed(g) => ride_floor(truck, g.start(), dt, &mut made, progress),
        RideRoad::Sampled(r) => ride_floor(truck, r, dt, &mut made, progress),
    };
    // One-way: the truck has a floor of its own.
    let finite = finite.unwrap_or(false);
    let mut done = made.into_iter().map(|r| r.finish(finite));
    slots
        .into_iter()
        .map(|slot| slot.and_then(|()| done.next().expect("a result for each ride made")))
        .collect()
}

/// [`run_on_one_floor`] of the built-in controllers `kinds` on each of `seats` (a system and its
/// ride settings): the results seat by seat, in `kinds` order within each.
pub fn run_kinds_on_one_floor<'a>(
    seats: impl IntoIterator<Item = (&'a System, &'a RideConfig)>,
    kinds: &[ControllerKind],
    spec: &'a RoadSpec,
    road: &'a RideRoad,
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<RideResult>> {
    let rides = seats
        .into_iter()
        .flat_map(|(s, c)| kinds.iter().map(move |&kind| s.controller(kind).map(|ctl| (s, c, ctl))))
        .collect();
    run_on_one_floor(rides, spec, road, progress)
}
