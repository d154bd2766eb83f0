//! The rig over UDP: the client the loop uses ([`UdpRig`]) and the emulator server ([`serve`],
//! `ridelab rig`), both speaking `docs/rig-protocol.md`.

pub mod client;
pub mod server;

pub use client::{LinkOptions, ReplyFilter, UdpRig};
pub use server::{
    serve, Emulator, Injection, Outbox, ServeEvent, ServeOptions, ServeStats, HALF_OPEN_TIMEOUT,
};

/// A receive that found nothing to read: a timeout, a peer that went away (ICMP port
/// unreachable shows as a refused or reset connection on the next receive), or a signal that
/// interrupted the wait (EINTR: SIGTERM's handler ran; the loop then sees its flag and ends).
pub(crate) fn nothing_to_read(e: &std::io::Error) -> bool {
    use std::io::ErrorKind::*;
    matches!(e.kind(), WouldBlock | TimedOut | ConnectionReset | ConnectionRefused | Interrupted)
}
