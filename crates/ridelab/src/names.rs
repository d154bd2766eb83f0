//! Choices by name (a controller, a damper, an occupant): `Display` and `FromStr` from the
//! enum's `ALL` and `name()`, the error naming what was chosen and listing every name.

/// Implements `Display` and `FromStr` for `$ty`, which has `ALL` and `name()`; `$what` names the
/// choice in errors (`damper must be one of er, mr-spencer, …, got "x"`).
macro_rules! named_choice {
    ($ty:ty, $what:literal) => {
        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl std::str::FromStr for $ty {
            type Err = $crate::error::Error;
            fn from_str(s: &str) -> $crate::error::Result<Self> {
                Self::ALL.into_iter().find(|k| k.name() == s).ok_or_else(|| {
                    let names: Vec<&str> = Self::ALL.iter().map(|k| k.name()).collect();
                    $crate::error::Error::invalid(
                        $what,
                        format!("one of {}", names.join(", ")),
                        format!("\"{s}\""),
                    )
                })
            }
        }
    };
}

pub(crate) use named_choice;
