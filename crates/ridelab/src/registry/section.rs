//! A built-in model's own scenario section, held by its family's section through the family's
//! list: [`ModelSection`] is what the section says of itself (its documentation and its check),
//! [`HasSection`] how a model's build finds it, and `__section!` writes the family's section
//! with one field per model section.

use crate::error::Result;

/// A built-in model's own scenario section (`[damper.mr_spencer]`, `[control.smc]`): its
/// documentation, printed by `ridelab config`, and its check. The family's section holds it as
/// a field named by the model's line.
pub trait ModelSection {
    /// What the check needs beyond the section (the controllers' the damper's command, see
    /// `control::CommandLimits`); `()` for most. One type for every section of a family.
    type Context;
    /// One line on the section, printed above it.
    const DOC: &'static str;
    /// Each key's unit, meaning and source: `("c0a_ns_m", "N·s/m; c0 at 0 V (784)")`.
    const KEYS: &'static [(&'static str, &'static str)];
    /// Checks the section; `key` is its scenario name (`damper.mr_spencer`).
    fn validate(&self, key: &str, context: &Self::Context) -> Result<()>;
    /// Whether the scenario leaves it out (an optional section not given): then it is not
    /// written either.
    fn is_absent(&self) -> bool {
        false
    }
}

/// A section with no defaults, given or not (`[damper.mr_tanh]`): checked when given; the model
/// that needs it refuses to be built without it.
impl<T: ModelSection> ModelSection for Option<T> {
    type Context = T::Context;
    const DOC: &'static str = T::DOC;
    const KEYS: &'static [(&'static str, &'static str)] = T::KEYS;
    fn validate(&self, key: &str, context: &Self::Context) -> Result<()> {
        self.as_ref().map_or(Ok(()), |s| s.validate(key, context))
    }
    fn is_absent(&self) -> bool {
        self.is_none()
    }
}

/// What a built-in model is built from gives it its own section `S`: a model's build takes
/// `&impl HasSection<S>` (and, for a controller, the family's other inputs), never the family's
/// section, so that the model's file imports nothing of the family that holds it.
pub trait HasSection<S> {
    /// The section.
    fn section(&self) -> &S;
}

/// A model section as `ridelab config` documents it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SectionDoc {
    /// Its scenario key, `damper.mr_spencer`.
    pub key: &'static str,
    /// [`ModelSection::DOC`].
    pub doc: &'static str,
    /// [`ModelSection::KEYS`].
    pub keys: &'static [(&'static str, &'static str)],
}

/// Calls back `$target!` with the sections of a family's lines (`section: Config;` each, in
/// order), the lines without one left out: `family_models!(__sectioned!(__section (args)))`.
#[doc(hidden)]
#[macro_export]
macro_rules! __sectioned {
    (@ $target:ident $args:tt [$($acc:tt)*]) => {
        $crate::$target! { $args $($acc)* }
    };
    (
        @ $target:ident $args:tt [$($acc:tt)*]
        $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path [$section:ident : $Config:ty];
        $($rest:tt)*
    ) => {
        $crate::__sectioned! { @ $target $args [$($acc)* $(#[$doc])* $section: $Config;] $($rest)* }
    };
    (
        @ $target:ident $args:tt [$($acc:tt)*]
        $(#[$doc:meta])* $Variant:ident = $name:literal => $Type:ty, $build:path;
        $($rest:tt)*
    ) => {
        $crate::__sectioned! { @ $target $args [$($acc)*] $($rest)* }
    };
    (($target:ident $args:tt) $($lines:tt)*) => {
        $crate::__sectioned! { @ $target $args [] $($lines)* }
    };
}

/// Writes a family's scenario section: its own fields, each with its default, then one field
/// per model section of the family's list (called back through [`__sectioned!`]), with
/// `Default`, `validate_sections`, `MODEL_SECTIONS` and a [`HasSection`] for each. The section
/// refuses unknown keys; an absent optional section is not written.
#[doc(hidden)]
#[macro_export]
macro_rules! __section {
    (
        (
            $(#[$meta:meta])*
            pub struct $Name:ident ($prefix:literal, context $Ctx:ty): $($derive:path),+ {
                $( $(#[$fmeta:meta])* pub $field:ident : $fty:ty = $default:expr, )+
            }
        )
        $( $(#[$sdoc:meta])* $section:ident : $Config:ty; )*
    ) => {
        $(#[$meta])*
        #[derive($($derive),+, serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields, default)]
        pub struct $Name {
            $( $(#[$fmeta])* pub $field: $fty, )+
            $(
                /// The section of a built-in model:
                $(#[$sdoc])*
                #[serde(skip_serializing_if = "crate::registry::ModelSection::is_absent")]
                pub $section: $Config,
            )*
        }

        impl Default for $Name {
            fn default() -> Self {
                Self { $( $field: $default, )+ $( $section: Default::default(), )* }
            }
        }

        impl $Name {
            /// The built-in models' own sections, in the order of the family's list.
            pub const MODEL_SECTIONS: &'static [$crate::registry::SectionDoc] = &[$(
                $crate::registry::SectionDoc {
                    key: concat!($prefix, ".", stringify!($section)),
                    doc: <$Config as $crate::registry::ModelSection>::DOC,
                    keys: <$Config as $crate::registry::ModelSection>::KEYS,
                },
            )*];

            /// Checks every built-in model's own section (errors name the key).
            #[allow(unused_variables)]
            pub fn validate_sections(&self, context: &$Ctx) -> $crate::error::Result<()> {
                $(
                    $crate::registry::ModelSection::validate(
                        &self.$section,
                        concat!($prefix, ".", stringify!($section)),
                        context,
                    )?;
                )*
                Ok(())
            }
        }

        $(
            impl $crate::registry::HasSection<$Config> for $Name {
                fn section(&self) -> &$Config {
                    &self.$section
                }
            }
        )*
    };
}

/// Writes the trait of what holds every model section of a family (called back through
/// [`__sectioned!`]): a family below the section that holds its models' sections (the
/// occupants, whose sections are the seat's) is built from `&dyn` that trait.
#[doc(hidden)]
#[macro_export]
macro_rules! __bound {
    (
        ($(#[$meta:meta])* pub trait $Name:ident)
        $( $(#[$sdoc:meta])* $section:ident : $Config:ty; )*
    ) => {
        $(#[$meta])*
        pub trait $Name: $( $crate::registry::HasSection<$Config> + )* {}

        impl<T: $( $crate::registry::HasSection<$Config> + )* ?Sized> $Name for T {}
    };
}
