//! The controller's sampling: it runs every whole number of integration steps and its command is
//! held in between (zero-order hold).

use crate::error::{Error, Result};

/// Counts integration steps down to the controller's next sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sampler {
    hold_steps: usize,
    /// Steps until the controller samples again (0 = this step).
    steps_to_sample: usize,
}

impl Sampler {
    /// For integration step `dt_s` and controller rate `sample_rate_hz`: 1/(rate·dt) must be a
    /// whole number ≥ 1.
    pub fn new(dt_s: f64, sample_rate_hz: f64) -> Result<Self> {
        let ratio = 1.0 / (sample_rate_hz * dt_s);
        let hold = ratio.round();
        if !(hold >= 1.0 && (ratio - hold).abs() <= 1e-6 * ratio) {
            return Err(Error::invalid(
                "control.sample_rate_hz",
                format!("such that 1/(rate·sim.dt_s) is a whole number ≥ 1 (sim.dt_s = {dt_s})"),
                sample_rate_hz,
            ));
        }
        Ok(Self { hold_steps: hold as usize, steps_to_sample: 0 })
    }

    /// Integration steps per sample.
    pub fn hold_steps(&self) -> usize {
        self.hold_steps
    }

    /// Called once per integration step: true when the controller samples at this step.
    #[inline(always)]
    pub fn due(&mut self) -> bool {
        let due = self.steps_to_sample == 0;
        if due {
            self.steps_to_sample = self.hold_steps;
        }
        self.steps_to_sample -= 1;
        due
    }

    /// Samples again at the next step.
    pub fn reset(&mut self) {
        self.steps_to_sample = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_every_whole_number_of_steps() {
        let mut s = Sampler::new(1e-3, 250.0).unwrap();
        let due: Vec<bool> = (0..9).map(|_| s.due()).collect();
        assert_eq!(due, [true, false, false, false, true, false, false, false, true]);
        let e = Sampler::new(1e-3, 300.0).unwrap_err().to_string();
        assert!(e.starts_with("control.sample_rate_hz must be such that"), "{e}");
        assert!(Sampler::new(1e-3, 2000.0).is_err());
        assert!(Sampler::new(1e-3, f64::NAN).is_err());
    }
}
