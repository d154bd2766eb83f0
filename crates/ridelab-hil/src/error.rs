//! Errors of the hardware-in-the-loop layer.

use thiserror::Error;

#[derive(Debug, Error)]
pub enum HilError {
    #[error("{0}")]
    Config(String),
    #[error("network: {0}")]
    Io(#[from] std::io::Error),
    #[error(transparent)]
    Model(#[from] ridelab::Error),
    #[error("watchdog: no valid sample for {periods} periods (at tick {tick}); went fail-safe")]
    Watchdog { periods: u32, tick: u64 },
    #[error("interrupted; went fail-safe")]
    Interrupted,
}
