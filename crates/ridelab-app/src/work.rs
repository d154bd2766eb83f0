//! The total work of a grid or a search, counted before its first ride (and before any scenario
//! of its points is built): beyond a limit ([`MAX_RIDE_STEPS`], `--max-ride-steps`) it is
//! refused, naming the count and the limit; within it, it is printed on stderr with its time
//! estimated from a short calibration ride, so that a run of weeks does not start silently.

use crate::error::{Error, Result};
use crate::params::{Caller, MAX_RIDE_STEPS};
use ridelab::control::ControllerKind;
use ridelab::error::Num;
use ridelab::ride::{self, RideConfig};
use ridelab::System;
use std::time::Instant;

/// The ride-steps a grid or search may take unless raised: 10¹¹, about an hour on two cores of
/// a laptop at tens of millions of steps a second.
pub const DEFAULT_MAX_RIDE_STEPS: f64 = 1e11;

/// The work `what` will do: `rides` rides of `ride_steps` steps in all.
#[derive(Debug, Clone, Copy)]
pub struct Work {
    /// What it is (`sweep`, `optimize`).
    pub what: &'static str,
    /// Its rides.
    pub rides: u128,
    /// Their steps in all.
    pub ride_steps: u128,
}

impl Work {
    /// Refuses the work beyond `max` ride-steps (named as `caller` names the limit); else prints
    /// it with an estimate of its time on `threads` threads (0: all cores), from a ride of
    /// `system` on `ride`'s road of 2000 steps.
    pub fn check(
        &self,
        max: f64,
        caller: Caller,
        system: &System,
        ride: &RideConfig,
        threads: usize,
    ) -> Result<()> {
        let flag = MAX_RIDE_STEPS.name(caller);
        if !(max.is_finite() && max >= 1.0) {
            return Err(Error::Input(format!("{flag} must be a number >= 1, got {}", Num(max))));
        }
        let steps = self.ride_steps as f64;
        if steps > max {
            return Err(Error::Input(format!(
                "{}: {} rides are {} ride-steps, beyond {flag} {} (at tens of millions of steps a second, {}); \
                 make the grid smaller or raise {flag}",
                self.what,
                self.rides,
                Num(steps),
                Num(max),
                duration(steps / 3e7)
            )));
        }
        let cores =
            if threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { threads };
        let time = match calibrate(system, ride) {
            Some(rate) => format!(
                ", about {} on {cores} threads (a ride steps at {:.1} M steps/s here)",
                duration(steps / (rate * cores as f64)),
                rate / 1e6
            ),
            None => String::new(),
        };
        eprintln!("{}: {} rides, {} ride-steps{time}", self.what, self.rides, Num(steps));
        Ok(())
    }
}

/// Steps a second of one ride of `system` on `ride`'s road: the difference of a ride of 50 000
/// steps and one of 10 000, each the faster of two (a ride's fixed cost cancels), some
/// milliseconds; None when such a ride cannot run (the estimate is then left out). One ride at a
/// time: the batched kernel is faster, so the estimate is an upper bound.
fn calibrate(system: &System, ride: &RideConfig) -> Option<f64> {
    let time = |steps: f64| -> Option<f64> {
        let cfg = RideConfig {
            warmup_s: 0.0,
            duration_s: steps * system.dt_s,
            history_decimation: 0,
            ..ride.clone()
        };
        let (spec, road) = ride::RideRoad::plan(system, &cfg, None).ok()?;
        let controller = system.controller(ControllerKind::Passive).ok()?;
        let mut best = f64::INFINITY;
        for _ in 0..2 {
            let t0 = Instant::now();
            ride::run(system, &cfg, controller, &spec, &road).ok()?;
            best = best.min(t0.elapsed().as_secs_f64());
        }
        Some(best)
    };
    let (short, long) = (time(10_000.0)?, time(50_000.0)?);
    (long > short).then(|| 40_000.0 / (long - short))
}

/// `secs` as a person reads it: seconds, hours or days.
fn duration(secs: f64) -> String {
    match secs {
        s if s < 120.0 => format!("{s:.1} s"),
        s if s < 2.0 * 3600.0 => format!("{:.0} min", s / 60.0),
        s if s < 2.0 * 86400.0 => format!("{:.1} h", s / 3600.0),
        s => format!("{:.0} days", s / 86400.0),
    }
}
