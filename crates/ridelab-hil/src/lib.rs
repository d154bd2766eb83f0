//! # ridelab-hil
//!
//! Hardware-in-the-loop for ridelab, as the paper's Section 5 (Fig. 10): the truck model runs in
//! real time and drives a seat rig's platform with the cabin-floor displacement; the rig's LVDT and
//! cushion accelerometer come back, a Kalman filter estimates the seat state, the controller sets the
//! field. The rig is either simulated in-process ([`rig::SimRig`]) or reached over UDP with the
//! protocol of `docs/rig-protocol.md` ([`udp::UdpRig`]); [`udp::serve`] is the rig emulator.

#![warn(missing_docs)]

pub mod error;
pub mod estimator;
pub mod executive;
pub mod hil;
pub mod protocol;
pub mod rig;
pub mod udp;

pub use error::HilError;
