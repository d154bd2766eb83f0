//! Signal tools: the least-squares sine fit, the Welch power spectral density and the shared
//! FFT plans.

mod fft;
mod sine_fit;
mod welch;

pub use fft::{forward_fft, inverse_fft};
pub use sine_fit::{fit_sine, SineFit};
pub use welch::{welch_psd, Psd, WelchStream};
