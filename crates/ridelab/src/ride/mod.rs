//! The ride (the paper's Section 5 and Fig. 11): the seat block on the truck over a road, judged
//! by the cushion acceleration against ISO 2631.
//!
//! The controller samples at `control.sample_rate_hz` (zero-order hold of the command); the
//! integrator steps at `sim.dt_s`. Metrics are accumulated as the ride runs by the comfort
//! sink; only the cushion and floor accelerations are kept (for the weighting and the PSD), and
//! decimated histories when asked.

//!
//! One entry point runs a ride: [`run`] of any controller on a [`RideRoad`] planned once
//! ([`RideRoad::plan`], or [`RideRoad::sample`] for a road read whole).

mod config;
mod prediction;
mod road;
mod run;
mod summary;

pub use config::RideConfig;
pub use prediction::passive_cushion_rms_prediction;
pub use road::{RideRoad, StartedRoad};
pub(crate) use run::diverged;
pub use run::run;
pub use summary::{
    metrics_config, summarize, CommandMetrics, RideHistory, RideResult, RideSummary, RoadMetrics,
};

#[cfg(test)]
mod tests;
