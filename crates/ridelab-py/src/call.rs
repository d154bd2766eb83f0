//! Calling Rust from Python: errors as `ValueError`, long calls with the GIL released and
//! interruptible by Ctrl-C.

use pyo3::exceptions::{PyKeyboardInterrupt, PyValueError};
use pyo3::prelude::*;
use ridelab_app::cancel;
use std::sync::mpsc;
use std::time::Duration;

/// A Rust error as Python's `ValueError`.
pub fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Runs `f` on a worker thread with the GIL released, checking for Ctrl-C every 50 ms; on an
/// interrupt the worker is told to stop ([`cancel`]: at its next ride or frequency, or within
/// a ride every [`cancel::RIDE_CHECK_STEPS`] steps) and `KeyboardInterrupt` is raised.
pub fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    f: impl FnOnce() -> anyhow::Result<T> + Send + 'static,
) -> PyResult<T> {
    cancel::reset();
    let (tx, rx) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        let _ = tx.send(cancel::run(f));
    });
    let mut rx = rx;
    loop {
        // The receiver goes into the GIL-free wait and comes back (it may not be shared).
        let (got, back) = py.detach(move || (rx.recv_timeout(Duration::from_millis(50)), rx));
        rx = back;
        match got {
            Ok(r) => {
                let _ = worker.join();
                // A Ctrl-C that came as the work ended is the caller's still: raised here, before
                // the result meets numpy (whose first import fails with an interrupt pending).
                py.check_signals()?;
                return match r {
                    Some(r) => r.map_err(value_error),
                    None => Err(PyKeyboardInterrupt::new_err("interrupted")),
                };
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {
                if let Err(e) = py.check_signals() {
                    cancel::request();
                    let _ = py.detach(move || rx.recv());
                    let _ = worker.join();
                    return Err(e);
                }
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                let _ = worker.join();
                return Err(PyValueError::new_err("internal error: the computation stopped"));
            }
        }
    }
}
