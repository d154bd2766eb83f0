//! What every request starts from: a scenario and the settings given beside it, applied at once;
//! then the scenario's models, built once.

use crate::error::Result;
use crate::params::Caller;
use crate::settings::{Params, Settings};
use ridelab::scenario::Scenario;
use ridelab::System;

/// A scenario (the embedded defaults, a file, Python's `Scenario`) with the settings given beside
/// it: `--set KEY=VALUE` and the inputs every command shares.
#[derive(Debug, Clone)]
pub struct Input {
    /// The scenario before the settings.
    pub scenario: Scenario,
    /// The settings, named for their caller.
    pub settings: Settings,
}

/// A request's scenario with every setting applied and validated, and its models built.
pub struct Prepared {
    /// The scenario as run.
    pub scenario: Scenario,
    /// Its models.
    pub system: System,
}

impl Input {
    /// `scenario` with no settings yet, named for `caller`.
    pub fn new(scenario: Scenario, caller: Caller) -> Self {
        Self { scenario, settings: Settings::new(caller) }
    }

    /// With the inputs of `group` too.
    pub fn with(mut self, group: &impl Params) -> Self {
        self.settings.with(group);
        self
    }

    /// Who named the inputs.
    pub fn caller(&self) -> Caller {
        self.settings.caller()
    }

    /// The scenario with these settings and the request's own (`add`), validated once.
    pub fn scenario(&self, add: impl FnOnce(&mut Settings)) -> Result<Scenario> {
        let mut all = self.settings.clone();
        add(&mut all);
        let mut scenario = self.scenario.clone();
        all.apply(&mut scenario)?;
        Ok(scenario)
    }

    /// [`Input::scenario`] and its models, built once.
    pub fn prepare(&self, add: impl FnOnce(&mut Settings)) -> Result<Prepared> {
        Prepared::build(self.scenario(add)?)
    }
}

impl Prepared {
    /// The models of `scenario`, after saying on stderr what in it is valid but implausible.
    pub fn build(scenario: Scenario) -> Result<Self> {
        let system = scenario.system()?;
        for w in scenario.warnings() {
            eprintln!("warning: {w}");
        }
        Ok(Self { scenario, system })
    }
}
