//! What a built-in controller is built from, and what its section is checked against: kept
//! apart from the controllers' section, so that a controller's file reads its own section
//! through [`HasSection`] and imports nothing of the family that holds it.

use crate::error::{Error, Result};
use crate::registry::HasSection;
use crate::seat::LinearSeat;
use crate::signals::{self, Signal};

/// What a built-in controller is built from: the sections `C` (the controllers' section, each
/// controller's own read through [`HasSection`]), the seat's damper's command, the loop's
/// timing, the controller's model (the nominal linear seat, driver mass m20) and the plant it
/// reports its poles for (the actual linear seat).
#[derive(Debug)]
pub struct ControllerInputs<'a, C> {
    /// The sections.
    pub sections: &'a C,
    /// The seat's damper's command signal.
    pub command: &'a Signal,
    /// The controller's sample rate, Hz (`control.sample_rate_hz`).
    pub sample_rate_hz: f64,
    /// The field's first-order lag, s (`control.field_lag_s`).
    pub field_lag_s: f64,
    /// The controller's model.
    pub nominal: &'a LinearSeat,
    /// The plant.
    pub actual: &'a LinearSeat,
}

impl<C> ControllerInputs<'_, C> {
    /// Of a law's two keys for a command, the one in the damper's unit: `field_kv_mm` for an ER
    /// damper, `voltage_v` for an MR damper, zero for a damper with nothing to command.
    pub fn in_command_unit(&self, field_kv_mm: f64, voltage_v: f64) -> f64 {
        match self.command.unit {
            u if u == signals::FIELD_KV_MM.unit => field_kv_mm,
            u if u == signals::COIL_VOLTAGE_V.unit => voltage_v,
            _ => 0.0,
        }
    }
}

impl<C: HasSection<S>, S> HasSection<S> for ControllerInputs<'_, C> {
    fn section(&self) -> &S {
        self.sections.section()
    }
}

/// What a controller's section is checked against: the ER damper's maximum field and the seat's
/// damper's command and range (a voltage key is checked against an MR damper's range).
#[derive(Debug, Clone, Copy)]
pub struct CommandLimits {
    /// `damper.field_max_kv_mm`.
    pub field_max_kv_mm: f64,
    /// The seat's damper's command.
    pub command: &'static Signal,
    /// Its admissible range.
    pub range: (f64, f64),
}

impl CommandLimits {
    /// Checks the field key `key`: in [0, `damper.field_max_kv_mm`].
    pub fn field(&self, key: &str, e: f64) -> Result<()> {
        let max = self.field_max_kv_mm;
        if e.is_finite() && (0.0..=max).contains(&e) {
            Ok(())
        } else {
            Err(Error::invalid(key, format!("in [0, damper.field_max_kv_mm = {max}]"), e))
        }
    }

    /// Checks the voltage key `key` against an MR damper's range (any voltage for a damper not
    /// commanded in volts, which never reads it).
    pub fn voltage(&self, key: &str, v: f64) -> Result<()> {
        let (lo, hi) = self.range;
        if self.command.unit != signals::COIL_VOLTAGE_V.unit || (v.is_finite() && (lo..=hi).contains(&v)) {
            Ok(())
        } else {
            Err(Error::invalid(key, format!("in the MR damper's range [{lo}, {hi}] V"), v))
        }
    }
}
