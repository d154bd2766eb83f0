//! Stopping a long computation from outside (Ctrl-C in a Python session): a process-wide flag,
//! checked by the application's progress bars at each ride or frequency and by a ride itself
//! every [`RIDE_CHECK_STEPS`] steps, unwinds the work to [`run`]. Nothing in the library requests
//! it; a caller that never does pays one relaxed load per check.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// How often a ride checks the flag: every 2¹⁶ steps (65 s of ride at 1 ms, a few milliseconds
/// of work), so that one long ride stops within far less than a second.
pub const RIDE_CHECK_STEPS: usize = 1 << 16;

/// The payload of the unwinding that a cancellation starts.
struct Cancelled;

/// Clears the flag (before a new call).
pub fn reset() {
    REQUESTED.store(false, Ordering::SeqCst);
}

/// Asks every running command to stop at its next step of progress.
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Called at each step of progress: unwinds when a stop was asked for.
pub fn check() {
    if REQUESTED.load(Ordering::Relaxed) {
        // resume_unwind does not run the panic hook: nothing is printed.
        resume_unwind(Box::new(Cancelled));
    }
}

/// Runs `f`; `None` when it was cancelled (any other panic goes on unwinding).
pub fn run<T>(f: impl FnOnce() -> T) -> Option<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(v) => Some(v),
        Err(p) if p.is::<Cancelled>() => None,
        Err(p) => resume_unwind(p),
    }
}
