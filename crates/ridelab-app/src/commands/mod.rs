//! One request and one report per command. A request holds the command's named inputs, typed;
//! `run` applies them to an [`Input`](crate::Input) and runs the experiment; the report is the
//! experiment's result, and its serialised form is the command's `--json` summary and what the
//! Python function returns.

pub mod comfort;
pub mod config;
pub mod cosim;
pub mod damper;
pub mod durability;
pub mod fit;
pub mod fmu;
pub mod grid;
pub mod hil;
pub mod identify;
pub mod merge;
pub mod modes;
pub mod occupant;
pub mod optimize;
pub mod reproduce;
pub mod ride;
pub mod rig;
pub mod seat_test;
pub mod sine;
pub mod spectrum;
pub mod surface;
pub mod transmissibility;
pub mod validate;
pub mod weighting;
