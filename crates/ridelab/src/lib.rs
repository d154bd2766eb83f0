//! # ridelab
//!
//! Models, controllers and tests of the semi-active electrorheological (ER) seat suspension of
//! Choi & Han, "Vibration Control of an ER Seat Suspension for a Commercial Vehicle",
//! ASME J. Dyn. Sys., Meas., Control 125 (2003).
//!
//! Data flows road → [`truck`] → cabin floor → [`seat`] ↔ [`damper`] ↔ controller → metrics.
//! Every quantity is in SI units (m, s, kg, N) except the electric field, which is in kV/mm as in
//! the paper. Equation numbers in the doc comments refer to the paper.

pub mod comfort;
pub mod control;
pub mod damper;
pub mod error;
pub mod experiments;
pub mod fluid;
pub mod identify;
pub mod linear;
pub mod road;
pub mod scenario;
pub mod seat;
pub mod signal;
pub mod sim;
pub mod truck;

pub use error::{Error, Result};
