//! `config`: the complete scenario, as every other request would run it.

use crate::error::Result;
use crate::input::Input;
use ridelab::scenario::Scenario;

/// The scenario with its settings applied and validated (its commented TOML is what `config`
/// prints).
#[derive(Debug, Clone, Copy, Default)]
pub struct Config;

impl Config {
    /// The scenario of `input`.
    pub fn run(&self, input: &Input) -> Result<Scenario> {
        input.scenario(|_| {})
    }
}
