//! Signal tools: the least-squares sine fit, the Welch power spectral density, the H1
//! frequency response and coherence, drift-free integration and the zero-phase high-pass, and
//! the shared FFT plans.

mod cross;
mod fft;
mod integrate;
mod sine_fit;
mod welch;

pub use cross::CrossSpectra;
pub use fft::{forward_fft, inverse_fft};
pub use integrate::{highpass, highpass_gain, integrate_twice, Integrated};
pub use sine_fit::{fit_sine, SineFit};
pub use welch::{welch_psd, Psd, WelchStream};
