//! The application layer's error: a model's error, or one that names the input it came from.

/// What a request can fail with. Every variant's text names the input (flag or Python
/// argument, `--set KEY=VALUE`) and the value.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A model or scenario error that names its key and value.
    #[error(transparent)]
    Model(#[from] ridelab::Error),
    /// A model or scenario error caused by the input `by` (`--driver-mass`, `driver_mass`,
    /// `--set seat.k2_n_m=-1`).
    #[error("{by}: {error}")]
    By {
        /// The input as its caller names it.
        by: String,
        /// What went wrong.
        error: ridelab::Error,
    },
    /// An input that no scenario key checks, with the reason naming it.
    #[error("{0}")]
    Input(String),
}

/// The application layer's result.
pub type Result<T> = std::result::Result<T, Error>;
