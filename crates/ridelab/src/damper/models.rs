//! The built-in dampers, one line each (see [`crate::registry`]): the name in scenario files and
//! on the command line, the type, its build from [`DamperInputs`](super::DamperInputs) and its
//! own section, if it has one. A new built-in damper is its own file (the type, its section,
//! its `build`; copy `tanh.rs`) and one line here.

/// The list of built-in dampers, handed to the registry's macro `$callback` with `$args`.
#[doc(hidden)]
#[macro_export]
macro_rules! damper_models {
    ($callback:ident ! $args:tt) => {
        $crate::$callback! { $args
            /// The paper's ER damper (Eqs. 2–8), the default.
            Er = "er" => $crate::damper::ErDamper, $crate::damper::ErDamper::build;
            /// Spencer et al.'s modified Bouc–Wen MR damper (`[damper.mr_spencer]`).
            MrSpencer = "mr-spencer" => $crate::damper::SpencerDamper, $crate::damper::SpencerDamper::build
                [mr_spencer: $crate::damper::SpencerConfig];
            /// The hyperbolic-tangent MR damper (`[damper.mr_tanh]`, which has no defaults).
            MrTanh = "mr-tanh" => $crate::damper::TanhDamper, $crate::damper::TanhDamper::build
                [mr_tanh: Option<$crate::damper::TanhConfig>];
            /// A damper from a dyno table (`[damper.table]`, whose file the scenario reads).
            Table = "table" => $crate::damper::TableDamper, $crate::damper::TableDamper::build
                [table: Option<$crate::damper::TableConfig>];
            /// A passive linear damper: the ER damper with the field off (k_e, c_e).
            Linear = "linear" => $crate::damper::LinearDamper, $crate::damper::ErDamper::build_passive;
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
