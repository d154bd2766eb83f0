//! Running a ride: the seat block on the truck, every step's outputs into the comfort sink (on a
//! second thread for a long ride on its own), the decimated histories kept when asked.

use super::config::RideConfig;
use super::road::RideRoad;
use super::summary::{metrics_config, summarize, RideHistory, RideResult};
use crate::comfort::{RideMetrics, RideSample};
use crate::control::Controller;
use crate::cosim::SeatBlock;
use crate::damper::Damper;
use crate::error::{Error, Result};
use crate::occupant::Occupant;
use crate::road::{RoadProfile, RoadSpec};
use crate::seat::Seat;
use crate::sim::{run_beside, TruckOnRoad};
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

/// The ride of any seat under any controller on the system's truck: the seat block on the truck,
/// every step's outputs into the comfort sink.
fn run_seat<D: Damper, O: Occupant, C: Controller, R: RoadProfile>(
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
    let base = TruckOnRoad { truck: system.truck, road };
    let mut block = SeatBlock::new(seat, base, controller, dt, system.control.sample_rate_hz)?;
    let (warm, n) = cfg.steps(dt);
    let mut metrics = RideMetrics::new(metrics_config(cfg, dt, system.elements.end_stops.gap_m()), n)?;
    let mut hist = (cfg.history_decimation > 0)
        .then(|| RideHistory::with_capacity(command.name, n.div_ceil(cfg.history_decimation)));
    if metrics_beside(warm + n) {
        run_beside(
            |s| metrics.push(s),
            |feed| ride_steps(&mut block, cfg, warm, n, &mut hist, |s| feed.push(s)),
        );
    } else {
        ride_steps(&mut block, cfg, warm, n, &mut hist, |s| metrics.push(&s));
    }
    if !block.lp.is_finite() {
        return Err(diverged());
    }
    let report = metrics.finish()?;
    let summary =
        summarize(block.lp.controller.name(), mass, cfg, &system.roads, spec, speed, command, &report);
    Ok(RideResult { summary, cushion_psd: report.cushion_psd, history: hist })
}

/// Steps of a ride from which a ride run on its own (not as one task of a pool, whose other
/// rides keep the cores busy) accumulates its metrics on a second core.
const METRICS_BESIDE_MIN_STEPS: usize = 1 << 16;

/// Whether a ride of `steps` steps accumulates its metrics beside the stepping: long and on its
/// own. The numbers are the same either way (on one core the two threads take turns).
pub(super) fn metrics_beside(steps: usize) -> bool {
    steps >= METRICS_BESIDE_MIN_STEPS && rayon::current_thread_index().is_none()
}

/// Steps the block through the run-in and `n` steps more, each later step's sample into `sink`
/// and every `history_decimation`-th into `hist`.
#[inline(always)]
fn ride_steps<R: RoadProfile, D: Damper, O: Occupant, C: Controller>(
    block: &mut SeatBlock<TruckOnRoad<R>, D, O, C>,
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
        let start = block.advance();
        if i < warm {
            continue;
        }
        let o = block.outputs_at(&start);
        let road_m = start.input.front_m;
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
