//! # ridelab
//!
//! Models, controllers and tests of semi-active seat suspensions, after the electrorheological
//! (ER) seat of Choi & Han, "Vibration Control of an ER Seat Suspension for a Commercial
//! Vehicle", ASME J. Dyn. Sys., Meas., Control 125 (2003).
//!
//! Data flows road → [`truck`] → cabin floor → [`seat`] ↔ [`damper`] ↔ [`control`] → [`comfort`].
//! Each extension is one file behind one trait: a damper ([`damper::Damper`]), an occupant
//! ([`occupant::Occupant`]), a controller ([`control::Controller`]); [`sim`] integrates the seat
//! on its base under any controller, [`cosim`] makes it a block with named inputs and outputs
//! ([`cosim::Block`]). A [`System`] holds the built models of a run; the experiments take it
//! with their own settings; [`scenario::Scenario`] is the TOML schema that builds it.
//!
//! Every quantity is in SI units (m, s, kg, N) except the electric field, in kV/mm as in the
//! paper; signal names carry their unit ([`signals`]). Equation numbers in the doc comments
//! refer to the paper.

#![warn(missing_docs)]

pub mod budget;
pub mod cancel;
pub mod comfort;
pub mod control;
pub mod cosim;
pub mod damper;
pub mod error;
pub mod experiments;
pub mod fluid;
pub mod grid;
#[cfg(doctest)]
mod guide;
pub mod identify;
pub mod lanes;
pub mod linear;
mod names;
#[macro_use]
pub mod occupant;
pub mod optimize;
pub mod registry;
pub mod ride;
pub mod road;
pub mod scenario;
pub mod seat;
pub mod signal;
pub mod signals;
pub mod sim;
pub mod state;
pub mod sweep;
pub mod system;
pub mod table_file;
pub mod test_input;
pub mod truck;

pub use error::{Error, Result};
pub use system::{PaperSeat, System};
