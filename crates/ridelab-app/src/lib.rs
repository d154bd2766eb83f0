//! The application layer of ridelab: what a command does between its inputs and its files.
//!
//! Each command is a typed request ([`commands`]) that the command line and the Python package
//! both fill in and run; it returns a typed report whose `summary()` is what `--json` prints and
//! what Python returns. A request's named inputs become scenario keys through one declared
//! table ([`params`]) and one [`Settings::apply`]: the scenario is validated once and its
//! [`ridelab::System`] built once ([`Input::prepare`]). An error names the input it came from as
//! its caller knows it: `--driver-mass` on the command line, `driver_mass` in Python ([`Caller`]).
//!
//! The command line keeps its flags, files, plots and tables; Python its arguments and arrays.

mod columns;
pub mod commands;
mod error;
mod groups;
mod input;
pub mod params;
mod progress;
mod settings;
pub mod work;

pub use columns::Columns;
pub use error::{Error, Result};
pub use groups::{Control, Models, Road};
pub use input::{Input, Prepared};
pub use params::{Arg, Caller, Param};
pub use progress::{progress_bar, Progress};
pub use ridelab::cancel;
pub use settings::{parse_set, Params, Settings};
