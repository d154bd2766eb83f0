//! Road inputs under the front and rear tyres (the paper's Section 5.2).
//!
//! - The paper's homogeneous Gaussian road ([`gaussian`]): exponential correlation
//!   R(ξ) = σ²·exp(−α|ξ|), in time dq/dt = −αV·q + w with noise intensity 2αVσ², discretised
//!   exactly. Presets `asphalt` (α = 0.15 1/m, σ² = 9 mm², V = 20 m/s) and `paved`
//!   (0.45 1/m, 300 mm², 7 m/s).
//! - ISO 8608 classes A–H ([`iso8608`]), by a sum of sinusoids with random phases.
//! - Deterministic inputs: sine, step, half-sine bump, haversine bump, pothole, and a measured
//!   profile of distance and elevation.
//!
//! Every road is sampled once on the integration grid into a [`RoadSignal`], or, for the Gaussian
//! roads of a single ride, generated as the ride runs ([`StreamingRoad`], the same numbers); the
//! rear tyre sees the front profile delayed by the wheelbase over the speed, or an independent
//! profile.

pub mod gaussian;
pub mod iso8608;
mod signal;
mod spec;
mod streaming;

pub use signal::{RoadInput, RoadProfile, RoadSignal};
pub use spec::{GaussianRoad, MeasuredProfile, RearInput, RoadConfig, RoadSpec};
pub use streaming::{GaussianStream, StreamingRoad};
