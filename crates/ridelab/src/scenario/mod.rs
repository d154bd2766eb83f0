//! Scenario files: one TOML schema for every parameter, with the paper's values as defaults.
//!
//! `Scenario::default()` is the paper as printed. [`Scenario::to_commented_toml`] writes the
//! complete default scenario with a comment (unit, meaning, source) on every key;
//! [`Scenario::from_toml_str`] parses and validates one, rejecting unknown keys and invalid values
//! with an error that names the key and the value.

mod diff;
mod docs;
mod files;
mod keys;
mod schema;
pub mod sections;
mod warnings;

pub use docs::key_doc;
pub use files::{read_damper_table, MAX_DAMPER_TABLE_BYTES};
pub use keys::KeyValue;
pub use schema::{Scenario, SimConfig};

#[cfg(test)]
mod tests;
