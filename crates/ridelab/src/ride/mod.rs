//! The ride (the paper's Section 5 and Fig. 11): the seat block on the truck over a road, judged
//! by the cushion acceleration against ISO 2631.
//!
//! The controller samples at `control.sample_rate_hz` (zero-order hold of the command); the
//! integrator steps at `sim.dt_s`. Metrics are accumulated as the ride runs by the comfort
//! sink; only the cushion and floor accelerations are kept (for the weighting and the PSD), and
//! decimated histories when asked.

//!
//! One entry point runs a ride: [`run`] of any controller on a [`RideRoad`] planned once
//! ([`RideRoad::plan`], or [`RideRoad::sample`] for a road read whole). Rides that share a
//! floor (one-way coupling: the same truck, road, speed and seed) ride one integration of the
//! truck: [`run_on_one_floor`] ([`run_kinds_on_one_floor`] for the built-in controllers; or
//! [`floor_ride`] each, then [`ride_floor`]).

mod config;
mod prediction;
mod road;
mod run;
mod shared;
mod summary;

pub use config::RideConfig;
pub use prediction::passive_cushion_rms_prediction;
pub use road::{RideRoad, StartedRoad};
pub(crate) use run::diverged;
pub use run::run;
pub(crate) use shared::RidesDone;
pub use shared::{floor_ride, ride_floor, run_kinds_on_one_floor, run_on_one_floor, FloorRide};
pub use summary::{
    metrics_config, summarize, CommandMetrics, RideHistory, RideResult, RideSummary, RoadMetrics,
};

#[cfg(test)]
mod tests;
