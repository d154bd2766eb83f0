//! The built-in controllers, one line each (see [`crate::registry`]): the name in scenario files
//! and on the command line, the type, and its build from [`ControllerInputs`]. A new built-in
//! controller is its own file (the type, its config section, its `build`) plus one line here;
//! a user's own controller needs neither (the closed loop is generic over [`Controller`]).
//!
//! [`Controller`]: super::Controller

use super::ControlConfig;
use crate::seat::LinearSeat;
use crate::signals::{self, Signal};

/// What a built-in controller is built from: the controllers' section, the seat's damper's
/// command, the controller's model (the nominal linear seat, driver mass m20) and the plant it
/// reports its poles for (the actual linear seat).
#[derive(Debug, Clone, Copy)]
pub struct ControllerInputs<'a> {
    /// The controllers' section.
    pub config: &'a ControlConfig,
    /// The seat's damper's command signal.
    pub command: &'a Signal,
    /// The controller's model.
    pub nominal: &'a LinearSeat,
    /// The plant.
    pub actual: &'a LinearSeat,
}

impl ControllerInputs<'_> {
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

/// The list of built-in controllers, handed to the registry's macro `$callback` with `$args`;
/// the order is that of the comparison tables.
#[doc(hidden)]
#[macro_export]
macro_rules! controller_models {
    ($callback:ident ! $args:tt) => {
        $crate::$callback! { $args
            /// Field off (E = 0).
            Passive = "passive" => $crate::control::classic::Passive, $crate::control::classic::Passive::build;
            /// Constant field E0 (`control.constant`).
            Constant = "constant" => $crate::control::classic::ConstantField,
                $crate::control::classic::ConstantField::build;
            /// Continuous skyhook (`control.skyhook`).
            Skyhook = "skyhook" => $crate::control::classic::Skyhook, $crate::control::classic::Skyhook::build;
            /// On–off skyhook (`control.skyhook`).
            SkyhookOnOff = "skyhook-onoff" => $crate::control::classic::SkyhookOnOff,
                $crate::control::classic::SkyhookOnOff::build;
            /// Groundhook (`control.groundhook`).
            Groundhook = "groundhook" => $crate::control::classic::Groundhook,
                $crate::control::classic::Groundhook::build;
            /// Hybrid skyhook–groundhook (`control.hybrid`).
            Hybrid = "hybrid" => $crate::control::classic::Hybrid, $crate::control::classic::Hybrid::build;
            /// The paper's sliding-mode controller (Eqs. 14–17, `control.smc`), the default.
            Smc = "smc" => $crate::control::smc::SlidingModeController,
                $crate::control::smc::SlidingModeController::build;
            /// The sliding-mode controller designed rather than printed: the surface from the
            /// poles, K at the Eq. 16 bound, the boundary layer from the loop's delay.
            SmcDesigned = "smc-designed" => $crate::control::smc::SlidingModeController,
                $crate::control::smc::SlidingModeController::build_designed;
            /// Clipped-optimal control: the LQR of the nominal linear seat, clipped by Eq. 18
            /// (`control.lqr`).
            Lqr = "lqr" => $crate::control::lqr::ClippedLqr, $crate::control::lqr::ClippedLqr::build;
        }
    };
}

/// Evaluates `$body` with `$c` bound to the concrete controller inside an
/// [`AnyController`](crate::control::AnyController).
#[macro_export]
macro_rules! with_controller {
    ($controller:expr, |$c:ident| $body:expr) => {
        $crate::controller_models!(__dispatch!($controller, control::AnyController, |$c| $body))
    };
}
