//! The laboratory inputs of the seat-test standards: the spectral classes of EN ISO 7096,
//! EN 13490 and BS ISO 5007, and seeded test signals of them that a rig (or the simulation)
//! replays.

mod class;
mod signal;

pub use class::{butterworth, integrate_log, SpectralClass, BAND_LOW_HZ, CLASSES, CLASS_SOURCE};
pub use signal::{SignalCheck, TestSignal, TAPER_S};
