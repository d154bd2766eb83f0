//! The built-in dampers, one line each (see [`crate::registry`]): the name in scenario files and
//! on the command line, the type, and its build from [`DamperInputs`]. A new built-in damper is
//! its own file (the type, its config section, its `build`) plus one line here.

use super::DamperConfig;
use crate::fluid::BinghamFluid;

/// What a built-in damper is built from: the damper section, the fluid, and the field's lag of
/// the controllers' section.
#[derive(Debug, Clone, Copy)]
pub struct DamperInputs<'a> {
    /// The damper section.
    pub config: &'a DamperConfig,
    /// The ER fluid.
    pub fluid: &'a BinghamFluid,
    /// The field's first-order lag, s (`control.field_lag_s`).
    pub field_lag_s: f64,
}

/// The list of built-in dampers, handed to the registry's macro `$callback` with `$args`.
#[doc(hidden)]
#[macro_export]
macro_rules! damper_models {
    ($callback:ident ! $args:tt) => {
        $crate::$callback! { $args
            /// The paper's ER damper (Eqs. 2–8), the default.
            Er = "er" => $crate::damper::ErDamper, $crate::damper::ErDamper::build;
            /// Spencer et al.'s modified Bouc–Wen MR damper (`[damper.mr_spencer]`).
            MrSpencer = "mr-spencer" => $crate::damper::SpencerDamper, $crate::damper::SpencerDamper::build;
            /// The hyperbolic-tangent MR damper (`[damper.mr_tanh]`, which has no defaults).
            MrTanh = "mr-tanh" => $crate::damper::TanhDamper, $crate::damper::TanhDamper::build;
            /// A passive linear damper: the ER damper with the field off (k_e, c_e).
            Linear = "linear" => $crate::damper::LinearDamper, $crate::damper::LinearDamper::build;
        }
    };
}

/// Evaluates `$body` with `$d` bound to the concrete damper inside an
/// [`AnyDamper`](crate::damper::AnyDamper): one match per run, the body monomorphised for each
/// model.
#[macro_export]
macro_rules! with_damper {
    ($damper:expr, |$d:ident| $body:expr) => {
        $crate::damper_models!(__dispatch!($damper, damper::AnyDamper, |$d| $body))
    };
}
