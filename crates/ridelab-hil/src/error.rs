//! Errors of the hardware-in-the-loop layer. Options are named as [`HilOptions`](crate::hil::HilOptions)
//! names them; a front end (the command line) maps them to its own flags.

use thiserror::Error;

/// An option of the loop or the rig link.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HilOption {
    /// `HilOptions::rate_hz`.
    RateHz,
    /// `HilOptions::watchdog_periods`.
    WatchdogPeriods,
    /// `HilOptions::rt_priority`.
    RtPriority,
    /// `HilOptions::pin_cpu`.
    PinCpu,
    /// The rig's network address.
    RigAddress,
}

impl HilOption {
    /// The option's name in the library.
    pub fn name(self) -> &'static str {
        match self {
            HilOption::RateHz => "rate_hz",
            HilOption::WatchdogPeriods => "watchdog_periods",
            HilOption::RtPriority => "rt_priority",
            HilOption::PinCpu => "pin_cpu",
            HilOption::RigAddress => "rig address",
        }
    }
}

impl std::fmt::Display for HilOption {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Errors of the loop, the rigs and the link.
#[derive(Debug, Error)]
pub enum HilError {
    /// An option is invalid: `problem` says how (it follows the option's name).
    #[error("{option} {problem}")]
    InvalidOption {
        /// The option.
        option: HilOption,
        /// What is wrong with it.
        problem: String,
    },
    /// The configuration cannot run in the loop.
    #[error("{0}")]
    Config(String),
    /// The network failed.
    #[error("network: {0}")]
    Io(#[from] std::io::Error),
    /// A model error.
    #[error(transparent)]
    Model(#[from] ridelab::Error),
    /// No valid sample for too long.
    #[error("watchdog: no valid sample for {periods} periods (at tick {tick}); went fail-safe")]
    Watchdog {
        /// Periods without a valid sample.
        periods: u32,
        /// The tick it fired at.
        tick: u64,
    },
    /// A command the host was about to send is outside the rig's limits.
    #[error("at tick {tick}: {why}; went fail-safe")]
    Limit {
        /// The tick.
        tick: u64,
        /// Which limit.
        why: String,
    },
    /// Stopped by the user (or by SIGTERM, SIGHUP).
    #[error("interrupted; went fail-safe")]
    Interrupted,
}

impl HilError {
    /// An invalid `option`.
    pub fn option(option: HilOption, problem: impl Into<String>) -> Self {
        HilError::InvalidOption { option, problem: problem.into() }
    }
}
