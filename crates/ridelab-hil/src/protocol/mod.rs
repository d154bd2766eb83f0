//! The rig protocol (`docs/rig-protocol.md`, version 3): fixed-layout binary messages over UDP,
//! a session opened by a hello/accept handshake and the host's first command (a challenge–response), every datagram sealed by a CRC-32 or, with a
//! shared key, an HMAC-SHA256; sequence numbers that wrap.

pub mod auth;
pub mod message;
pub mod sequence;

pub use auth::Key;
pub use message::{
    status, Accept, Command, Hello, Message, Payload, ProtocolError, Quantity, Reject, RejectReason,
    RigLimits, Sample, HEADER_LEN, MAGIC, MAX_LEN, VERSION,
};
pub use sequence::{distance, Mark, SeenWindow};
