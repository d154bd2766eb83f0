//! A logged damper command replayed as the controller (`ridelab validate` with the command
//! column of a measured test): what the seat's controller actually asked, sample by sample,
//! instead of what a model of it would ask.

use super::controller::{Controller, Demand, Observation};
use crate::error::{Error, Result};
use std::sync::Arc;

/// The command of sample `k` (in the damper's own unit, e.g. A for `current_a`) from
/// t = k·dt until the next sample: the zero-order hold of a data logger.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayedCommand {
    inverse_dt: f64,
    commands: Arc<[f64]>,
}

impl ReplayedCommand {
    /// The commands `commands`, `dt_s` apart, each within the damper's `range`; `column` names
    /// them in the error for one that is not (no command is clamped).
    pub fn new(column: &str, dt_s: f64, commands: Vec<f64>, range: (f64, f64)) -> Result<Self> {
        if let Some((k, v)) =
            commands.iter().enumerate().find(|(_, v)| !(v.is_finite() && (range.0..=range.1).contains(*v)))
        {
            return Err(Error::invalid(
                format!("{column} (sample {k})"),
                format!("a command within the damper's range {} to {}", range.0, range.1),
                v,
            ));
        }
        if commands.is_empty() {
            return Err(Error::invalid(column, "at least one command", "none"));
        }
        Ok(Self { inverse_dt: 1.0 / dt_s, commands: commands.into() })
    }
}

impl Controller for ReplayedCommand {
    #[inline]
    fn demand(&mut self, obs: &Observation) -> Demand {
        // A sample's own time may round just below k·dt: a millionth of a sample is its own.
        let k = ((obs.t_s * self.inverse_dt) + 1e-6).max(0.0) as usize;
        Demand::Command(self.commands[k.min(self.commands.len() - 1)])
    }

    fn name(&self) -> &str {
        "replayed-command"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_command_holds_over_its_sample_and_none_beyond_the_range_is_taken() {
        let mut c = ReplayedCommand::new("current_a", 0.01, vec![0.0, 0.5, 1.0], (0.0, 2.0)).unwrap();
        let at = |t_s: f64| Observation { t_s, ..Default::default() };
        let got: Vec<Demand> =
            [0.0, 0.0099, 0.01 - 1e-12, 0.015, 0.02, 5.0].iter().map(|&t| c.demand(&at(t))).collect();
        let want = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0].map(Demand::Command);
        assert_eq!(got, want);
        let e = ReplayedCommand::new("current_a", 0.01, vec![0.0, 2.5], (0.0, 2.0)).unwrap_err().to_string();
        assert!(e.contains("current_a (sample 1)") && e.contains("2.5"), "{e}");
        assert!(ReplayedCommand::new("current_a", 0.01, vec![f64::NAN], (0.0, 2.0)).is_err());
    }
}
