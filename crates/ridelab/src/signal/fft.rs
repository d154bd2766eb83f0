//! FFT plans made once per process and shared by every thread.

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::sync::{Arc, Mutex, OnceLock};

/// The process's FFT planner: a plan is made once and shared by every thread (a sweep's worker
/// threads would otherwise each plan the same lengths again).
fn planner() -> std::sync::MutexGuard<'static, RealFftPlanner<f64>> {
    static PLANNER: OnceLock<Mutex<RealFftPlanner<f64>>> = OnceLock::new();
    // A panic while planning leaves nothing half-made in the cache: the lock is usable.
    PLANNER.get_or_init(|| Mutex::new(RealFftPlanner::new())).lock().unwrap_or_else(|e| e.into_inner())
}

/// A forward real FFT of length `n` (plans are cached).
pub fn forward_fft(n: usize) -> Arc<dyn RealToComplex<f64>> {
    planner().plan_fft_forward(n)
}

/// An inverse real FFT of length `n` (plans are cached).
pub fn inverse_fft(n: usize) -> Arc<dyn ComplexToReal<f64>> {
    planner().plan_fft_inverse(n)
}
