//! Parameter identification from rig measurements, as the paper's Sections 2.1 and 4.1 do it:
//! the Bingham fluid from viscometer data, the spring rate from a force–deflection curve, the
//! cushion from a Lissajous loop (Eq. 20) and the damper from force loops at several fields; MR
//! dampers (Spencer's and the tanh model) from force loops at several coil voltages.
//!
//! Each result gives the parameters by their scenario names with standard errors and R².

pub mod examples;
mod lsq;
mod methods;
mod mr;

pub use lsq::{fit, LinearFit};
pub use methods::{cushion, damper, find_frequency, fluid, spring, FitCurve, Identification, Param};
pub use mr::{spencer as mr_spencer, tanh as mr_tanh};
