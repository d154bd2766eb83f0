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
use crate::road::{RoadProfile, RoadSpec};
use crate::seat::Seat;
use crate::sim::{run_ahead, run_beside, FloorStep, FloorTrack, TruckOnRoad};
use crate::system::System;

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

/// The ride of any seat under any controller on the system's truck: with one-way coupling the
/// truck on a thread of its own ahead of the seat ([`FloorTrack`]: the same numbers as the
/// coupled step, bit for bit), with two-way coupling the seat block on the truck; every step's
/// outputs into the comfort sink.
fn run_seat<D: Damper, O: Occupant, C: Controller, R: RoadProfile + Send>(
    seat: Seat<D, O>,
    system: &System,
    cfg: &RideConfig,
    controller: C,
    spec: &RoadSpec,
    road: R,
) -> Result<RideResult> {
    let dt = system.dt_s;
    let (_, speed) = cfg.road_and_speed(&system.roads)?;
    let (mass, command) = (seat.occupant.mass_kg(), seat.damper.command_signal());
    let rate = system.control.sample_rate_hz;
    let (warm, n) = cfg.steps(dt);
    let mut metrics = RideMetrics::new(metrics_config(cfg, dt, system.elements.end_stops.gap_m()), n)?;
    let mut hist = (cfg.history_decimation > 0)
        .then(|| RideHistory::with_capacity(command.name, n.div_ceil(cfg.history_decimation)));
    let name = controller.name().to_owned();
    let base = TruckOnRoad { truck: system.truck, road };
    let finite = match FloorTrack::new(base, dt) {
        Ok(mut track) => {
            let mut block = HeldSeatBlock::held(seat, controller, dt, rate)?;
            let mut ride = |floor: &mut dyn FnMut() -> FloorStep| {
                let mut on_floor = OnFloor { block: &mut block, floor };
                ride_steps(&mut on_floor, cfg, warm, n, &mut hist, |s| metrics.push(&s));
            };
            if pipelined(warm + n) {
                run_ahead(
                    warm + n,
                    |out| track.fill(out),
                    |ahead| {
                        // The source gives exactly the ride's steps.
                        ride(&mut || ahead.pull().unwrap_or_default())
                    },
                );
            } else {
                ride(&mut || track.step());
            }
            track.is_finite() && block.lp.is_finite()
        }
        Err(base) => {
            let mut block = SeatBlock::new(seat, base, controller, dt, rate)?;
            if pipelined(warm + n) {
                run_beside(
                    |s| metrics.push(s),
                    |feed| ride_steps(&mut block, cfg, warm, n, &mut hist, |s| feed.push(s)),
                );
            } else {
                ride_steps(&mut block, cfg, warm, n, &mut hist, |s| metrics.push(&s));
            }
            block.lp.is_finite()
        }
    };
    if !finite {
        return Err(diverged());
    }
    let report = metrics.finish()?;
    let summary = summarize(&name, mass, cfg, &system.roads, spec, speed, command, &report);
    Ok(RideResult { summary, cushion_psd: report.cushion_psd, history: hist })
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
trait Stepping {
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

/// The seat on a recorded floor, one [`FloorStep`] a step.
struct OnFloor<'a, D: Damper, O: Occupant, C> {
    block: &'a mut HeldSeatBlock<D, O, C>,
    floor: &'a mut dyn FnMut() -> FloorStep,
}

impl<D: Damper, O: Occupant, C: Controller> Stepping for OnFloor<'_, D, O, C> {
    #[inline(always)]
    fn step(&mut self, outputs: bool) -> Option<(SeatOutputs, f64)> {
        let floor = (self.floor)();
        let start = self.block.advance_on(&floor);
        outputs.then(|| (self.block.outputs_at(&start), floor.road_front_m))
    }
}

/// Steps the seat through the run-in and `n` steps more, each later step's sample into `sink`
/// and every `history_decimation`-th into `hist`.
#[inline(always)]
fn ride_steps(
    seat: &mut impl Stepping,
    cfg: &RideConfig,
    warm: usize,
    n: usize,
    hist: &mut Option<RideHistory>,
    mut sink: impl FnMut(RideSample),
) {
    for i in 0..warm + n {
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
