//! The built-in models of a family (dampers, controllers, occupants), each declared by one line
//! of its family's list: `Variant = "name" => Type, build_fn`. From that list come the name enum
//! with `ALL`, `NAMES`, `name()`, parsing and `Display`; the enum of built models with `kind()`,
//! `build()` (`__built!`) and the dispatch macro (`with_damper!`, `with_controller!`, `with_occupant!`) that
//! hands generic code the concrete model once per run (no match per step).
//!
//! A family's list is a macro (`damper_models!` in `damper/models.rs`, and so on) that calls
//! back the macros here with its lines, so that the lines are written once: adding a built-in
//! model is its own file (the type, its config and its `build`) plus one line there.
//!
//! Each line reads `$(#[doc])* Variant = "name" => Type, path::to::build`, where `build` takes
//! the family's inputs (`&DamperInputs`, `&ControllerInputs`, `&OccupantInputs`) and returns
//! `Result<Type>`.

/// Declares a family's name enum from its list (called back by the list).
#[doc(hidden)]
#[macro_export]
macro_rules! __names {
    (
        ($(#[$kind_doc:meta])* kind $Kind:ident ($what:literal), default $Default:ident;)
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path; )+
    ) => {
        $(#[$kind_doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
        pub enum $Kind {
            $( $(#[$doc])* #[serde(rename = $name)] $Variant, )+
        }

        impl Default for $Kind {
            fn default() -> Self {
                $Kind::$Default
            }
        }

        impl $Kind {
            /// How many there are.
            pub const COUNT: usize = [$($name),+].len();
            /// Every one, in the order of the family's list.
            pub const ALL: [$Kind; Self::COUNT] = [$($Kind::$Variant),+];
            /// Every name, in the same order.
            pub const NAMES: [&'static str; Self::COUNT] = [$($name),+];

            /// The name on the command line and in scenario files.
            pub fn name(self) -> &'static str {
                match self {
                    $( $Kind::$Variant => $name, )+
                }
            }
        }

        $crate::names::named_choice!($Kind, $what);
    };
}

/// Declares a family's built-model enum from its list (called back by the list); its name enum
/// `$Kind` (of [`__names!`]) must be in scope.
#[doc(hidden)]
#[macro_export]
macro_rules! __built {
    (
        (
            $(#[$any_doc:meta])* any $Any:ident of $Kind:ident: $($derive:path),+;
            $(#[$build_doc:meta])* build from $Inputs:ty;
        )
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path; )+
    ) => {
        $(#[$any_doc])*
        #[derive($($derive),+)]
        pub enum $Any {
            $( $(#[$doc])* $Variant($Type), )+
        }

        impl $Any {
            $(#[$build_doc])*
            pub fn build(kind: $Kind, inputs: &$Inputs) -> $crate::error::Result<Self> {
                Ok(match kind {
                    $( $Kind::$Variant => $Any::$Variant($build(inputs)?), )+
                })
            }

            /// Which of the family this is.
            pub fn kind(&self) -> $Kind {
                match self {
                    $( $Any::$Variant(_) => $Kind::$Variant, )+
                }
            }
        }
    };
}

/// `match $value { Any::Variant($bound) => $body, … }` over a family's list (called back by
/// the list for `with_damper!` and its kin).
#[doc(hidden)]
#[macro_export]
macro_rules! __dispatch {
    (
        ($value:expr, $module:ident :: $Any:ident, |$bound:ident| $body:expr)
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path; )+
    ) => {
        match $value {
            $( $crate::$module::$Any::$Variant($bound) => $body, )+
        }
    };
}

/// `match $value { Any::Variant($bound) => Any::Variant($body), … }`: the same model, changed
/// (called back by a family's list).
#[doc(hidden)]
#[macro_export]
macro_rules! __map {
    (
        ($value:expr, $module:ident :: $Any:ident, |$bound:ident| $body:expr)
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path; )+
    ) => {
        match $value {
            $( $crate::$module::$Any::$Variant($bound) => $crate::$module::$Any::$Variant($body), )+
        }
    };
}

#[cfg(test)]
mod tests {
    use crate::error::Result;

    /// What the toy family is built from.
    pub struct ToyInputs {
        pub gain: f64,
    }

    /// A model of the toy family, in a file of its own in a real family.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Doubler(f64);

    impl Doubler {
        fn build(inputs: &ToyInputs) -> Result<Self> {
            Ok(Self(2.0 * inputs.gain))
        }
        fn refuse(_: &ToyInputs) -> Result<Self> {
            Err(crate::error::Error::invalid("toy.gain", "given", "no section"))
        }
    }

    // A family is its list: adding a model is one line here.
    macro_rules! toy_models {
        ($callback:ident ! $args:tt) => {
            crate::$callback! { $args
                /// Twice the gain.
                Double = "double" => Doubler, Doubler::build;
                /// The same type under another name, built otherwise.
                Refused = "refused" => Doubler, Doubler::refuse;
            }
        };
    }

    toy_models!(__names!(
        /// The toys by name.
        kind ToyKind ("toy"), default Double;
    ));
    toy_models!(__built!(
        /// A built toy.
        any AnyToy of ToyKind: Debug, Clone, Copy, PartialEq;
        /// Builds a toy.
        build from ToyInputs;
    ));

    #[test]
    fn one_line_gives_the_name_the_parse_the_build_and_the_kind() {
        assert_eq!(ToyKind::NAMES, ["double", "refused"]);
        assert_eq!(ToyKind::ALL, [ToyKind::Double, ToyKind::Refused]);
        assert_eq!((ToyKind::default(), ToyKind::COUNT), (ToyKind::Double, 2));
        assert_eq!("refused".parse::<ToyKind>().unwrap(), ToyKind::Refused);
        assert_eq!(ToyKind::Refused.to_string(), "refused");
        let e = "x".parse::<ToyKind>().unwrap_err().to_string();
        assert_eq!(e, "toy must be one of double, refused, got \"x\"");
        let inputs = ToyInputs { gain: 3.0 };
        let built = AnyToy::build(ToyKind::Double, &inputs).unwrap();
        assert_eq!((built, built.kind()), (AnyToy::Double(Doubler(6.0)), ToyKind::Double));
        assert!(AnyToy::build(ToyKind::Refused, &inputs).unwrap_err().to_string().contains("toy.gain"));
        // The name is the scenario's spelling, both ways.
        assert_eq!(toml::Value::try_from(ToyKind::Refused).unwrap().as_str(), Some("refused"));
    }
}
