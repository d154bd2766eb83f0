//! The macros that a family's list calls back with its lines (see the [module](super)).

/// Declares a family's name enum from its list (called back by the list).
#[doc(hidden)]
#[macro_export]
macro_rules! __names {
    (
        ($(#[$kind_doc:meta])* kind $Kind:ident ($what:literal), default $Default:ident;)
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path $([$section:ident : $Config:ty])?; )+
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
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path $([$section:ident : $Config:ty])?; )+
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
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path $([$section:ident : $Config:ty])?; )+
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
        $( $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path $([$section:ident : $Config:ty])?; )+
    ) => {
        match $value {
            $( $crate::$module::$Any::$Variant($bound) => $crate::$module::$Any::$Variant($body), )+
        }
    };
}
