//! Scenario section `control`: the controller of a run, its sample rate, the field's lag and
//! each built-in controller's own section (from the list in `models.rs`).

use super::inputs::CommandLimits;
use super::kind::ControllerKind;
use crate::error::{require_non_negative, require_positive, Result};

controller_models!(__sectioned!(__section (
    /// Scenario section `control`.
    pub struct ControlConfig ("control", context CommandLimits): Debug, Clone, PartialEq {
        /// The controller of a run.
        pub controller: ControllerKind = ControllerKind::Smc,
        /// Controller sample rate, Hz (zero-order hold between samples).
        pub sample_rate_hz: f64 = 1000.0,
        /// Time constant of the field's first-order lag, s (0 = instantaneous, as the paper).
        pub field_lag_s: f64 = 0.0,
        /// The end-stop guard around every controller (off by default).
        pub end_stop_guard: super::guard::EndStopGuardConfig = Default::default(),
    }
)));

impl ControlConfig {
    /// Checks the section and each controller's own against the seat's damper's command (a
    /// voltage key against an MR damper's range).
    pub fn validate(&self, limits: &CommandLimits) -> Result<()> {
        require_positive("control.sample_rate_hz", self.sample_rate_hz)?;
        require_non_negative("control.field_lag_s", self.field_lag_s)?;
        self.validate_sections(limits)
    }
}
