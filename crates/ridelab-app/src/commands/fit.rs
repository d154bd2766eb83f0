//! `fit`: scenario keys fitted to a measured seat test, by
//! [`ridelab::experiments::validation::fit`].

use super::validate::{driven_by, measured_test, Validate};
use crate::columns::Columns;
use crate::error::{Error, Result};
use crate::input::Input;
use ridelab::experiments::validation::{self, FitConfig, FitKey, FitResult, Objective};
use ridelab::optimize::DesignVar;
use ridelab::scenario::Scenario;
use serde::{Serialize, Serializer};

/// The keys to fit, how, and the comparison's settings.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The controller, the driver and the comparison's band and segments, as `validate`.
    pub validate: Validate,
    /// The keys and their bounds (`--fit KEY=LO:HI`), checked as `--vary`'s.
    pub keys: Vec<DesignVar>,
    /// The residuals (`--objective`).
    pub objective: Objective,
    /// Starts beyond the scenario's values (`--starts`).
    pub starts: usize,
    /// The seed of the starts' Latin hypercube (`--seed`).
    pub seed: u64,
}

/// The fit and the scenario it gives.
pub struct FitReport {
    /// What drove the damper: the controller's name, or the logged command's column.
    pub controller: String,
    /// The fit.
    pub result: FitResult,
    /// The scenario with the fitted values.
    pub fitted: Scenario,
}

impl Fit {
    /// Fits the keys of `input`'s scenario to the measured test in `data`.
    pub fn run(&self, input: &Input, data: &dyn Columns) -> Result<FitReport> {
        let p = input.prepare(|s| self.validate.settings(s))?;
        let by = |error| Error::By { by: data.source().to_string(), error };
        let measured = measured_test(data, p.system.damper.command_signal().name)?;
        let kind = p.scenario.control.controller;
        let mut keys = Vec::with_capacity(self.keys.len());
        for k in &self.keys {
            k.validate_for("--fit", &p.scenario)?;
            keys.push(FitKey { key: k.key.clone(), lo: k.lo, hi: k.hi });
        }
        let cfg = FitConfig { objective: self.objective, starts: self.starts, seed: self.seed };
        let result = validation::fit(&p.scenario, kind, &measured, &keys, &cfg).map_err(|e| match e {
            ridelab::Error::InvalidParameter { .. } => Error::from(e),
            other => by(other),
        })?;
        let mut fitted = p.scenario.clone();
        let values: Vec<(&str, f64)> = result.params.iter().map(|k| (k.key.as_str(), k.value)).collect();
        fitted.set_many(&values)?;
        Ok(FitReport { controller: driven_by(&measured, kind), result, fitted })
    }
}

impl FitReport {
    /// The fitted scenario as a commented TOML file, saying where it came from.
    pub fn to_toml(&self, source: &str) -> String {
        let keys: Vec<String> = self
            .result
            .params
            .iter()
            .map(|k| {
                format!(
                    "#   {} = {} ± {} (from {}, bounds {}:{})",
                    k.key, k.value, k.stderr, k.start, k.lo, k.hi
                )
            })
            .collect();
        format!(
            "# Fitted by `ridelab fit` to {source} ({} objective, residual {} -> {}):\n{}\n# `ridelab validate {source} --config THIS_FILE` shows the fit.\n{}",
            serde_json::to_value(self.result.objective).unwrap_or_default().as_str().unwrap_or_default(),
            self.result.residual_before,
            self.result.residual_after,
            keys.join("\n"),
            self.fitted.to_commented_toml()
        )
    }
}

impl Serialize for FitReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let mut v = serde_json::to_value(&self.result).map_err(S::Error::custom)?;
        v["controller"] = self.controller.clone().into();
        v.serialize(s)
    }
}
