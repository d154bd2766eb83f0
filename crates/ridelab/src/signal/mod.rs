//! Signal tools: the least-squares sine fit and the Welch power spectral density.

mod sine_fit;
mod welch;

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::cell::RefCell;
use std::sync::Arc;

thread_local! {
    static PLANNER: RefCell<RealFftPlanner<f64>> = RefCell::new(RealFftPlanner::new());
}

/// A forward real FFT of length `n` from this thread's planner (plans are cached).
pub fn forward_fft(n: usize) -> Arc<dyn RealToComplex<f64>> {
    PLANNER.with(|p| p.borrow_mut().plan_fft_forward(n))
}

/// An inverse real FFT of length `n` from this thread's planner (plans are cached).
pub fn inverse_fft(n: usize) -> Arc<dyn ComplexToReal<f64>> {
    PLANNER.with(|p| p.borrow_mut().plan_fft_inverse(n))
}

pub use sine_fit::{fit_sine, SineFit};
pub use welch::{welch_psd, Psd};
