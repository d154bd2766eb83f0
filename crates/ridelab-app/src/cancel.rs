//! Stopping a long command from outside (Ctrl-C in a Python session): progress bars check a
//! process-wide flag and unwind the work at its next ride or frequency.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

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
