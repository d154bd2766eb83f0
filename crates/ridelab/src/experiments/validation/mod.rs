//! The model against a measured seat test: the floor (platform) and seat (cushion)
//! accelerations that every ISO 10326-1 / ISO 7096 laboratory and every field measurement
//! records (`ridelab validate`; the objective of `ridelab fit`).
//!
//! 1. **The floor the model is driven with.** The measured floor acceleration is integrated to
//!    velocity and displacement drift-free ([`integrate_twice`](crate::signal::integrate_twice): the frequency domain, through
//!    the zero-phase high-pass at `validate.highpass_hz`), or a measured floor displacement is
//!    high-passed and differentiated (central differences). The samples are replayed as a
//!    prescribed platform, **interpolated at the integrator's stage times** within each sample
//!    interval ([`SampledPlatform`](crate::sim::SampledPlatform)), not held over the step as an FMI importer's input is (a
//!    held floor lags by half a step). The measurement's sample interval is a whole number of
//!    `sim.dt_s`.
//! 2. **The prediction.** The scenario's seat under its controller — or under the measured
//!    command, replayed sample by sample ([`ReplayedCommand`](crate::control::ReplayedCommand)) — from rest; the cushion
//!    acceleration at each sample time.
//! 3. **The comparison**, over the records after `validate.settle_s`, every signal in the same
//!    band (the measured cushion through the same high-pass): the transmissibility floor → seat
//!    by the H1 estimator with the coherence ([`CrossSpectra`](crate::signal::CrossSpectra), Welch segments of
//!    `validate.segment_s`), the predicted one referenced to the floor the model was driven with;
//!    SEAT (Wk, ISO 2631-1) measured and predicted; the cushion's PSDs, a_w, VDV and peak; the
//!    normalised r.m.s. error and the correlation in time. Bins whose measured coherence is below
//!    `validate.min_coherence` are shown but not scored.

mod compare;
mod fit;
mod measured;
mod predict;
mod synthetic;

pub use compare::{
    compare, correlation, nrmse, Comparison, CushionMetrics, Pair, Psds, TransmissibilityComparison,
};
pub use fit::{fit, FitConfig, FitKey, FitResult, FittedKey, Objective};
pub use measured::{driven_floor, DrivenFloor, MeasuredTest};
pub use predict::{predict, Prediction};
pub use synthetic::{example_seat_test, synthetic_test, SyntheticTest, EXAMPLE_TRUTH};
