//! A ride's road, planned once: the road of the ride section at its speed for the system's
//! truck, generated as the ride runs where it can be (the paper's Gaussian roads), sampled whole
//! otherwise.

use super::config::RideConfig;
use crate::error::Result;
use crate::road::{
    GaussianStream, MeasuredProfile, RoadInput, RoadProfile, RoadSignal, RoadSpec, StreamingRoad,
};
use crate::system::System;

/// The road of `cfg`, its speed, the truck's wheelbase and the ride's whole time (run-in
/// included), within the step budget.
fn road_plan(system: &System, cfg: &RideConfig) -> Result<(RoadSpec, f64, f64, f64)> {
    let (spec, v) = cfg.road_and_speed(&system.roads)?;
    let wheelbase = system.truck.config.a_m + system.truck.config.b_m;
    let total = cfg.warmup_s + cfg.duration_s;
    crate::budget::steps("ride.warmup_s + ride.duration_s", total, "sim.dt_s", system.dt_s)?;
    Ok((spec, v, wheelbase, total))
}

/// The road of one ride: the paper's Gaussian roads generated as the ride runs (memory of the
/// wheelbase's delay, whatever the ride's length), any other sampled whole. Several rides on one
/// `RideRoad` see the same road.
#[derive(Debug, Clone)]
pub enum RideRoad {
    /// Generated as the ride runs.
    Streamed(GaussianStream),
    /// Sampled whole.
    Sampled(RoadSignal),
}

impl RideRoad {
    /// The road of `cfg` for the system's truck, streamed where it can be (`profile` for
    /// `file:` roads), and the road as asked.
    pub fn plan(
        system: &System,
        cfg: &RideConfig,
        profile: Option<&MeasuredProfile>,
    ) -> Result<(RoadSpec, Self)> {
        let (spec, v, wheelbase, total) = road_plan(system, cfg)?;
        let (roads, dt) = (&system.roads, system.dt_s);
        let road = match spec.stream(roads, v, wheelbase, total, dt, cfg.seed)? {
            Some(g) => RideRoad::Streamed(g),
            None => RideRoad::Sampled(spec.sample(roads, v, wheelbase, total, dt, cfg.seed, profile)?),
        };
        Ok((spec, road))
    }

    /// The road of `cfg` sampled whole (for a reader that indexes it: the HIL's truck, the
    /// rides that share one record), and the road as asked.
    pub fn sample(
        system: &System,
        cfg: &RideConfig,
        profile: Option<&MeasuredProfile>,
    ) -> Result<(RoadSpec, RoadSignal)> {
        let (spec, v, wheelbase, total) = road_plan(system, cfg)?;
        let sig = spec.sample(&system.roads, v, wheelbase, total, system.dt_s, cfg.seed, profile)?;
        Ok((spec, sig))
    }

    /// The road as one ride reads it, from its start (a streamed road generates afresh).
    pub fn start(&self) -> StartedRoad<'_> {
        match self {
            RideRoad::Streamed(g) => StartedRoad::Streamed(Box::new(g.start())),
            RideRoad::Sampled(r) => StartedRoad::Sampled(r),
        }
    }
}

/// A [`RideRoad`] being read by one ride.
#[derive(Debug)]
pub enum StartedRoad<'a> {
    /// Generated as it is read.
    Streamed(Box<StreamingRoad>),
    /// Sampled whole.
    Sampled(&'a RoadSignal),
}

impl RoadProfile for StartedRoad<'_> {
    #[inline(always)]
    fn at(&self, t: f64) -> RoadInput {
        match self {
            StartedRoad::Streamed(r) => r.at(t),
            StartedRoad::Sampled(r) => r.at(t),
        }
    }
}
