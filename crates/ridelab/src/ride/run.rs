//! Running a ride: the seat on the truck's floor (the truck integrated ahead of it on a second
//! thread for a long ride on its own, one-way coupling) or the seat block on the truck (two-way,
//! the metrics beside), every step's outputs into the comfort sink, the decimated histories
//! kept when asked.

use super::config::RideConfig;
use super::road::RideRoad;
use super::summary::{metrics_config, summarize, RideHistory, RideResult};
use crate::comfort::{RideMetrics, RideSample};
use crate::control::Controller;
use crate::cosim::{HeldSeatBlock, SeatBlock, SeatOutputs};
use crate::damper::Damper;
use crate::error::{Error, Result};
use crate::occupant::Occupant;
use crate::road::{RoadConfig, RoadProfile, RoadSpec};
use crate::seat::Seat;
use crate::signals::Signal;
use crate::sim::{run_ahead, run_beside, FloorStep, FloorTrack, TruckOnRoad};
use crate::system::System;
use std::ops::Range;

/// Runs a ride of `controller` (a built-in one is `system.controller(kind)?`) on `road`, planned
/// by [`RideRoad::plan`] or [`RideRoad::sample`] for the road `spec`: the seat of the system
/// (its damper and occupant) on its truck.
pub fn run<C: Controller>(
    system: &System,
    cfg: &RideConfig,
    controller: C,
    spec: &RoadSpec,
    road: &RideRoad,
) -> Result<RideResult> {
    match road {
        RideRoad::Streamed(g) => {
            crate::with_seat!(system, |seat| run_seat(seat, system, cfg, controller, spec, g.start()))
        }
        RideRoad::Sampled(r) => {
            crate::with_seat!(system, |seat| run_seat(seat, system, cfg, controller, spec, r))
        }
    }
}

/// The ride of any seat under any controller on the system's truck: a long one-way coupled ride
/// on its own with the truck on a thread of its own ahead of the seat ([`FloorTrack`]: the same
/// numbers as the coupled step, bit for bit), any other the seat block on the truck (a long one
/// with its metrics beside); every step's outputs into the comfort sink.
fn run_seat<D: Damper, O: Occupant, C: Controller, R: RoadProfile + Send>(
    seat: Seat<D, O>,
    system: &System,
    cfg: &RideConfig,
    controller: C,
    spec: &RoadSpec,
    road: R,
) -> Result<RideResult> {
    let dt = system.dt_s;
    let rate = system.control.sample_rate_hz;
    let mut sinks = RideSinks::new(system, cfg, spec, controller.name(), &seat)?;
    let long = pipelined(sinks.steps());
    let finite = match FloorTrack::new(TruckOnRoad { truck: system.truck, road }, dt) {
        Ok(track) if long => sinks.on_floor(track, HeldSeatBlock::held(seat, controller, dt, rate)?),
        // Serially the coupled step is the faster (it evaluates the floor point in its slope).
        Ok(track) => sinks.coupled(SeatBlock::new(seat, track.into_base(), controller, dt, rate)?, false),
        Err(base) => sinks.coupled(SeatBlock::new(seat, base, controller, dt, rate)?, long),
    };
    sinks.finish(finite)
}

/// A ride's sinks (its metrics and history) and what its summary names: every path of a ride
/// steps into one of these and ends with [`finish`](Self::finish).
pub(super) struct RideSinks<'a> {
    roads: &'a RoadConfig,
    cfg: &'a RideConfig,
    spec: &'a RoadSpec,
    name: String,
    driver_mass_kg: f64,
    speed_m_s: f64,
    command: &'static Signal,
    /// Steps of the run-in.
    warm: usize,
    /// Steps evaluated.
    n: usize,
    hist: Option<RideHistory>,
    metrics: RideMetrics,
}

impl<'a> RideSinks<'a> {
    /// The sinks of a ride of `seat` under the controller `name` on the system's truck.
    pub fn new<D: Damper, O: Occupant>(
        system: &'a System,
        cfg: &'a RideConfig,
        spec: &'a RoadSpec,
        name: &str,
        seat: &Seat<D, O>,
    ) -> Result<Self> {
        let dt = system.dt_s;
        let (_, speed_m_s) = cfg.road_and_speed(&system.roads)?;
        let command = seat.damper.command_signal();
        let (warm, n) = cfg.steps(dt);
        let metrics = RideMetrics::new(metrics_config(cfg, dt, system.elements.end_stops.gap_m()), n)?;
        let hist = (cfg.history_decimation > 0)
            .then(|| RideHistory::with_capacity(command.name, n.div_ceil(cfg.history_decimation)));
        Ok(Self {
            roads: &system.roads,
            cfg,
            spec,
            name: name.to_owned(),
            driver_mass_kg: seat.occupant.mass_kg(),
            speed_m_s,
            command,
            warm,
            n,
            hist,
            metrics,
        })
    }

    /// Steps of the ride, run-in included.
    pub fn steps(&self) -> usize {
        self.warm + self.n
    }

    /// Steps `steps` (indices from the ride's start, run-in included) of `seat` into the sinks.
    #[inline(always)]
    pub fn ride(&mut self, seat: &mut impl Stepping, steps: Range<usize>) {
        let (cfg, warm, metrics) = (self.cfg, self.warm, &mut self.metrics);
        ride_steps(seat, cfg, warm, steps, &mut self.hist, |s| metrics.push(&s));
    }

    /// The ride's result once every step is in; an error if it did not stay `finite`.
    pub fn finish(self, finite: bool) -> Result<RideResult> {
        if !finite {
            return Err(diverged());
        }
        let report = self.metrics.finish()?;
        let summary = summarize(
            &self.name,
            self.driver_mass_kg,
            self.cfg,
            self.roads,
            self.spec,
            self.speed_m_s,
            self.command,
            &report,
        );
        Ok(RideResult { summary, cushion_psd: report.cushion_psd, history: self.hist })
    }

    /// The seat on the floor of `track`, integrated on a second thread ahead of it; whether
    /// both stayed finite.
    fn on_floor<R: RoadProfile + Send, D: Damper, O: Occupant, C: Controller>(
        &mut self,
        mut track: FloorTrack<TruckOnRoad<R>>,
        mut block: HeldSeatBlock<D, O, C>,
    ) -> bool {
        let steps = self.steps();
        run_ahead(
            steps,
            |out| track.fill(out),
            |ahead| {
                // The source gives exactly the ride's steps.
                let mut seat = OnFloor { block: &mut block, next: || ahead.pull().unwrap_or_default() };
                self.ride(&mut seat, 0..steps);
            },
        );
        track.is_finite() && block.lp.is_finite()
    }

    /// The seat block on the truck, its metrics beside it on a second thread when `beside`;
    /// whether it stayed finite.
    fn coupled<R: RoadProfile, D: Damper, O: Occupant, C: Controller>(
        &mut self,
        mut block: SeatBlock<TruckOnRoad<R>, D, O, C>,
        beside: bool,
    ) -> bool {
        let steps = 0..self.steps();
        if beside {
            let (cfg, warm, metrics) = (self.cfg, self.warm, &mut self.metrics);
            let hist = &mut self.hist;
            run_beside(
                |s| metrics.push(s),
                |feed| ride_steps(&mut block, cfg, warm, steps, hist, |s| feed.push(s)),
            );
        } else {
            self.ride(&mut block, steps);
        }
        block.lp.is_finite()
    }
}

/// Steps of a ride from which a ride run on its own (not as one task of a pool, whose other
/// rides keep the cores busy) uses a second core: the truck ahead of the seat (one-way
/// coupling), or the metrics beside the coupled stepping (two-way).
const PIPELINED_MIN_STEPS: usize = 1 << 16;

/// Whether a ride of `steps` steps runs on two threads: long and on its own. The numbers are
/// the same either way (on one core the two threads take turns).
pub(super) fn pipelined(steps: usize) -> bool {
    steps >= PIPELINED_MIN_STEPS && rayon::current_thread_index().is_none()
}

/// A ride's seat, stepped one step at a time.
pub(super) trait Stepping {
    /// One step; with `outputs`, its outputs at its start and the road under the front wheel, m.
    fn step(&mut self, outputs: bool) -> Option<(SeatOutputs, f64)>;
}

impl<R: RoadProfile, D: Damper, O: Occupant, C: Controller> Stepping for SeatBlock<TruckOnRoad<R>, D, O, C> {
    #[inline(always)]
    fn step(&mut self, outputs: bool) -> Option<(SeatOutputs, f64)> {
        let start = self.advance();
        outputs.then(|| (self.outputs_at(&start), start.input.front_m))
    }
}

/// The seat on a recorded floor, one [`FloorStep`] a step from `next`.
pub(super) struct OnFloor<'a, D: Damper, O: Occupant, C, F> {
    pub block: &'a mut HeldSeatBlock<D, O, C>,
    pub next: F,
}

impl<D: Damper, O: Occupant, C: Controller, F: FnMut() -> FloorStep> Stepping for OnFloor<'_, D, O, C, F> {
    #[inline(always)]
    fn step(&mut self, outputs: bool) -> Option<(SeatOutputs, f64)> {
        let floor = (self.next)();
        let start = self.block.advance_on(&floor);
        outputs.then(|| (self.block.outputs_at(&start), floor.road_front_m))
    }
}

/// Steps the seat over `steps` (indices from the ride's start: the first `warm` are the run-in),
/// each evaluated step's sample into `sink` and every `history_decimation`-th into `hist`.
#[inline(always)]
fn ride_steps(
    seat: &mut impl Stepping,
    cfg: &RideConfig,
    warm: usize,
    steps: Range<usize>,
    hist: &mut Option<RideHistory>,
    mut sink: impl FnMut(RideSample),
) {
    for i in steps {
        if i % crate::cancel::RIDE_CHECK_STEPS == 0 {
            crate::cancel::check();
        }
        let Some((o, road_m)) = seat.step(i >= warm) else { continue };
        sink(RideSample {
            cushion_m_s2: o.cushion_accel_m_s2,
            floor_m_s2: o.floor_accel_m_s2,
            travel_m: o.travel_m,
            command: o.command,
            saturated: o.saturated,
            road_m,
            head_m_s2: o.head_accel_m_s2,
            end_stop_force_n: o.end_stop_force_n,
        });
        if let Some(h) = hist.as_mut() {
            if (i - warm).is_multiple_of(cfg.history_decimation) {
                h.time_s.push(o.time_s - cfg.warmup_s);
                h.road_front_m.push(road_m);
                h.floor_m.push(o.floor_m);
                h.q2_m.push(o.q2_m);
                h.travel_m.push(o.travel_m);
                h.cushion_accel_m_s2.push(o.cushion_accel_m_s2);
                h.floor_accel_m_s2.push(o.floor_accel_m_s2);
                h.command.push(o.command);
            }
        }
    }
}

/// The error of a ride whose state went non-finite.
pub(crate) fn diverged() -> Error {
    Error::Numerical("the ride diverged (non-finite state)".into())
}
