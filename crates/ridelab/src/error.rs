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
        "step size {dt_s} s is unstable for the fastest mode of the {model} model \
         (|λ| = {fastest_rad_s:.1} rad/s); the largest stable RK4 step is {max_dt_s:.3e} s"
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
    pub fn invalid(key: impl Into<String>, requirement: impl Into<String>, value: impl ToString) -> Self {
        Error::InvalidParameter { key: key.into(), requirement: requirement.into(), value: value.to_string() }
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
