//! Signal tools: the least-squares sine fit and the Welch power spectral density.

mod sine_fit;
mod welch;

pub use sine_fit::{fit_sine, SineFit};
pub use welch::{welch_psd, Psd};
