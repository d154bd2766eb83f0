//! The library's error type: every error names the quantity and the value that caused it.

/// Errors of the ridelab library.
#[derive(Debug, Clone, thiserror::Error)]
pub enum Error {
    /// A parameter is outside its valid range: `key` is its scenario name.
    #[error("{key} must be {requirement}, got {value}")]
    InvalidParameter {
        /// The scenario key (or the option) at fault.
        key: String,
        /// What it must be.
        requirement: String,
        /// What it was.
        value: String,
    },
    /// A scenario file could not be parsed.
    #[error("{0}")]
    Parse(String),
    /// An integration step is too large for the fastest mode of the model.
    #[error(
        "step size {} s is unstable for the fastest mode of the {model} model \
         (|λ| = {} rad/s); the largest stable RK4 step is {max_dt_s:.3e} s",
        Num(*dt_s),
        Num((fastest_rad_s * 10.0).round() / 10.0)
    )]
    UnstableStep {
        /// The model whose step it is.
        model: String,
        /// The step, s.
        dt_s: f64,
        /// The largest stable step, s.
        max_dt_s: f64,
        /// |λ| of the fastest mode, rad/s.
        fastest_rad_s: f64,
    },
    /// A data file (a CSV of measurements, a damper's table) could not be read, or holds what
    /// it must not; the message names the file and the line.
    #[error("{0}")]
    Data(String),
    /// A numerical operation failed (singular matrix and the like).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// Result with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(key: impl Into<String>, requirement: impl Into<String>, value: impl Shown) -> Self {
        Error::InvalidParameter { key: key.into(), requirement: requirement.into(), value: value.shown() }
    }
}

/// A number as an error message shows it: the shortest text that reads back as the same `f64`,
/// in scientific notation when very large or small (`1e300`, `1e-7`, not 300 digits), otherwise
/// as Rust's `Display` (`-5`, `0.25`). CSV and JSON keep their own formats.
#[derive(Debug, Clone, Copy)]
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let debug = format!("{:?}", self.0);
        if debug.contains('e') {
            f.write_str(&debug)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// A value as [`Error::invalid`] shows it: numbers as [`Num`], text as it is.
pub trait Shown {
    /// The text of the value.
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn shown(&self) -> String {
        Num(*self).to_string()
    }
}

impl Shown for f32 {
    fn shown(&self) -> String {
        Num(f64::from(*self)).to_string()
    }
}

macro_rules! shown_as_display {
    ($($t:ty),*) => { $(impl Shown for $t {
        fn shown(&self) -> String {
            self.to_string()
        }
    })* };
}
shown_as_display!(str, String, char, bool, u8, u16, u32, u64, u128, usize, i8, i16, i32, i64, i128, isize);

impl<T: Shown + ?Sized> Shown for &T {
    fn shown(&self) -> String {
        (**self).shown()
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(key: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, "> 0", value))
    }
}

/// Checks that `value` is finite and not negative.
pub fn require_non_negative(key: &str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, ">= 0", value))
    }
}

/// Checks that `value` is finite.
pub fn require_finite(key: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(key, "finite", value))
    }
}

/// At most 40 characters of a value found in a user's file, escaped and quoted: enough to find
/// it, never whole lines of a file that was not meant to be read.
pub fn excerpt(s: &str) -> String {
    const MAX: usize = 40;
    let cut: String = s.chars().take(MAX).collect::<String>().escape_debug().collect();
    if s.chars().count() > MAX {
        format!("\"{cut}…\" ({} characters)", s.chars().count())
    } else {
        format!("\"{cut}\"")
    }
}

#[cfg(test)]
mod tests {
    use super::{Error, Num};

    #[test]
    fn numbers_in_errors_are_short_and_read_back_exactly() {
        for (v, text) in [
            (1e300, "1e300"),
            (-5.0, "-5"),
            (0.25, "0.25"),
            (1e-7, "1e-7"),
            (1e9, "1000000000"),
            (0.1 + 0.2, "0.30000000000000004"),
        ] {
            assert_eq!(Num(v).to_string(), text);
            assert_eq!(text.parse::<f64>().unwrap(), v, "round trip");
        }
        let e = Error::invalid("seat.driver_mass_kg", "> 0", -1e300).to_string();
        assert_eq!(e, "seat.driver_mass_kg must be > 0, got -1e300");
        let e = Error::UnstableStep {
            model: "seat".into(),
            dt_s: 1e-3,
            max_dt_s: 5.6e-299,
            fastest_rad_s: 5e298,
        };
        assert!(e.to_string().len() < 200, "{e}");
    }
}
