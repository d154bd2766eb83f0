//! # ridelab-fmu
//!
//! The seat of ridelab (damper, occupant, controller, semi-active stage) as an FMI 2.0
//! Co-Simulation FMU: a hand-written C ABI ([`abi`]) over the co-simulation block, one variable
//! table per scenario ([`vars`]) that drives both `fmi2GetReal`/`fmi2SetReal` and `modelDescription.xml`.
//! `ridelab fmu FILE.fmu` packs the shared library of this crate with the XML and the scenario.

#![warn(missing_docs)]

pub mod abi;
pub mod instance;
pub mod vars;

pub use instance::Instance;
pub use vars::{model_description_xml, variables, Causality, Var, MODEL_IDENTIFIER};
