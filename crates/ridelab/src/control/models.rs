//! The built-in controllers, one line each (see [`crate::registry`]): the name in scenario files
//! and on the command line, the type, its build from [`ControllerInputs`] and its own section,
//! if it has one. A new built-in controller is its own file (the type, its section, its
//! `build`; copy `classic/groundhook.rs`) and one line here;
//! a user's own controller needs neither (the closed loop is generic over [`Controller`]).
//!
//! [`Controller`]: super::Controller
//! [`ControllerInputs`]: super::ControllerInputs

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
                $crate::control::classic::ConstantField::build [constant: $crate::control::ConstantConfig];
            /// Continuous skyhook (`control.skyhook`).
            Skyhook = "skyhook" => $crate::control::classic::Skyhook, $crate::control::classic::Skyhook::build
                [skyhook: $crate::control::SkyhookConfig];
            /// On–off skyhook (`control.skyhook`).
            SkyhookOnOff = "skyhook-onoff" => $crate::control::classic::SkyhookOnOff,
                $crate::control::classic::SkyhookOnOff::build;
            /// Groundhook (`control.groundhook`).
            Groundhook = "groundhook" => $crate::control::classic::Groundhook,
                $crate::control::classic::Groundhook::build [groundhook: $crate::control::GroundhookConfig];
            /// Hybrid skyhook–groundhook (`control.hybrid`; its sky velocity `control.skyhook.reference`).
            Hybrid = "hybrid" => $crate::control::classic::Hybrid, $crate::control::classic::Hybrid::build
                [hybrid: $crate::control::HybridConfig];
            /// The paper's sliding-mode controller (Eqs. 14–17, `control.smc`), the default.
            Smc = "smc" => $crate::control::smc::SlidingModeController,
                $crate::control::smc::SlidingModeController::build [smc: $crate::control::smc::SmcConfig];
            /// The sliding-mode controller designed rather than printed: the surface from the
            /// poles, K at the Eq. 16 bound, the boundary layer from the loop's delay (`control.smc`).
            SmcDesigned = "smc-designed" => $crate::control::smc::SlidingModeController,
                $crate::control::smc::SlidingModeController::build_designed;
            /// Clipped-optimal control: the LQR of the nominal linear seat, clipped by Eq. 18
            /// (`control.lqr`).
            Lqr = "lqr" => $crate::control::lqr::ClippedLqr, $crate::control::lqr::ClippedLqr::build
                [lqr: $crate::control::lqr::LqrConfig];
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
