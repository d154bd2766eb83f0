//! The rig protocol: small fixed-layout binary messages over UDP (see `docs/rig-protocol.md`).
//!
//! Every message: a 20-byte header, a payload, a CRC-32 (IEEE) of header and payload.
//! All integers and floats little-endian.
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 2 | magic `b"RL"` |
//! | 2 | 1 | version (1) |
//! | 3 | 1 | message type: 1 command, 2 sample, 3 stop |
//! | 4 | 4 | sequence number (u32) |
//! | 8 | 8 | timestamp, µs since the loop started (u64) |
//! | 16 | 2 | payload length in bytes (u16) |
//! | 18 | 2 | reserved, 0 |
//! | 20 | n | payload |
//! | 20 + n | 4 | CRC-32 of bytes 0 .. 20 + n |

use thiserror::Error;

/// The first two bytes of every message.
pub const MAGIC: [u8; 2] = *b"RL";
/// The protocol version this implements.
pub const VERSION: u8 = 1;
/// Header bytes.
pub const HEADER_LEN: usize = 20;
/// Checksum bytes.
pub const CRC_LEN: usize = 4;
/// The longest valid message.
pub const MAX_LEN: usize = HEADER_LEN + SAMPLE_PAYLOAD + CRC_LEN;

const COMMAND_PAYLOAD: usize = 24;
const SAMPLE_PAYLOAD: usize = 28;

/// Host → rig: where the platform should be and the field to apply.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Platform (cabin floor) displacement command, m.
    pub platform_m: f64,
    /// Platform velocity of the commanded trajectory, m/s (for rigs that feed it forward).
    pub platform_velocity_m_s: f64,
    /// Field for the ER damper's amplifier, kV/mm.
    pub field_kv_mm: f64,
}

/// Status bits of a sample.
pub mod status {
    /// The rig is running normally.
    pub const OK: u32 = 0;
    /// The platform servo reports a fault.
    pub const SERVO_FAULT: u32 = 1;
    /// The high-voltage amplifier reports a fault.
    pub const AMPLIFIER_FAULT: u32 = 2;
}

/// Rig → host: the sensors, for the command with the same sequence number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// LVDT: seat suspension deflection q1 − q0, m.
    pub lvdt_m: f64,
    /// Cushion accelerometer, m/s².
    pub accel_m_s2: f64,
    /// Measured platform displacement, m.
    pub platform_m: f64,
    /// [`status`] bits.
    pub status: u32,
}

/// A message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Payload {
    /// Host → rig.
    Command(Command),
    /// Rig → host.
    Sample(Sample),
    /// End of the session.
    Stop,
}

/// A message with its header fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Message {
    /// Sequence number (the tick).
    pub seq: u32,
    /// µs since the host's loop started (echoed by the rig).
    pub timestamp_us: u64,
    /// The payload.
    pub payload: Payload,
}

/// Why bytes are not a valid message.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ProtocolError {
    #[error("message of {0} bytes is shorter than header and checksum ({min})", min = HEADER_LEN + CRC_LEN)]
    /// Too short.
    TooShort(usize),
    #[error("bad magic {0:02x?} (expected \"RL\")")]
    /// Wrong magic.
    BadMagic([u8; 2]),
    #[error("unsupported protocol version {0} (this is version {VERSION})")]
    /// Wrong version.
    BadVersion(u8),
    #[error("unknown message type {0}")]
    /// Unknown type.
    BadType(u8),
    #[error("payload length {got} does not fit message type {kind} (expects {expected})")]
    /// The payload length does not fit the type.
    BadPayloadLength {
        /// The message type.
        kind: u8,
        /// The length in the header.
        got: usize,
        /// The type's length.
        expected: usize,
    },
    #[error("message length {got} does not match its header ({expected})")]
    /// The length does not match the header.
    BadLength {
        /// The datagram's length.
        got: usize,
        /// The header's.
        expected: usize,
    },
    #[error("checksum mismatch (message {got:08x}, computed {computed:08x})")]
    /// The CRC does not match.
    BadChecksum {
        /// In the message.
        got: u32,
        /// Of its bytes.
        computed: u32,
    },
    #[error("reserved header bytes are not zero")]
    /// Reserved bytes not zero.
    Reserved,
    #[error("non-finite value in field {0}")]
    /// A non-finite float.
    NonFinite(&'static str),
}

impl Message {
    fn kind(&self) -> u8 {
        match self.payload {
            Payload::Command(_) => 1,
            Payload::Sample(_) => 2,
            Payload::Stop => 3,
        }
    }

    /// Encodes into `buf` (at least [`MAX_LEN`] bytes); returns the length.
    pub fn encode(&self, buf: &mut [u8; MAX_LEN]) -> usize {
        let mut payload = [0u8; SAMPLE_PAYLOAD];
        let n = match self.payload {
            Payload::Command(c) => {
                payload[0..8].copy_from_slice(&c.platform_m.to_le_bytes());
                payload[8..16].copy_from_slice(&c.platform_velocity_m_s.to_le_bytes());
                payload[16..24].copy_from_slice(&c.field_kv_mm.to_le_bytes());
                COMMAND_PAYLOAD
            }
            Payload::Sample(s) => {
                payload[0..8].copy_from_slice(&s.lvdt_m.to_le_bytes());
                payload[8..16].copy_from_slice(&s.accel_m_s2.to_le_bytes());
                payload[16..24].copy_from_slice(&s.platform_m.to_le_bytes());
                payload[24..28].copy_from_slice(&s.status.to_le_bytes());
                SAMPLE_PAYLOAD
            }
            Payload::Stop => 0,
        };
        buf[0..2].copy_from_slice(&MAGIC);
        buf[2] = VERSION;
        buf[3] = self.kind();
        buf[4..8].copy_from_slice(&self.seq.to_le_bytes());
        buf[8..16].copy_from_slice(&self.timestamp_us.to_le_bytes());
        buf[16..18].copy_from_slice(&(n as u16).to_le_bytes());
        buf[18..20].copy_from_slice(&[0, 0]);
        buf[HEADER_LEN..HEADER_LEN + n].copy_from_slice(&payload[..n]);
        let crc = crc32fast::hash(&buf[..HEADER_LEN + n]);
        buf[HEADER_LEN + n..HEADER_LEN + n + CRC_LEN].copy_from_slice(&crc.to_le_bytes());
        HEADER_LEN + n + CRC_LEN
    }

    /// Decodes one message, rejecting anything malformed.
    pub fn decode(b: &[u8]) -> Result<Message, ProtocolError> {
        if b.len() < HEADER_LEN + CRC_LEN {
            return Err(ProtocolError::TooShort(b.len()));
        }
        if b[0..2] != MAGIC {
            return Err(ProtocolError::BadMagic([b[0], b[1]]));
        }
        if b[2] != VERSION {
            return Err(ProtocolError::BadVersion(b[2]));
        }
        let kind = b[3];
        let expected = match kind {
            1 => COMMAND_PAYLOAD,
            2 => SAMPLE_PAYLOAD,
            3 => 0,
            k => return Err(ProtocolError::BadType(k)),
        };
        let n = u16::from_le_bytes([b[16], b[17]]) as usize;
        if n != expected {
            return Err(ProtocolError::BadPayloadLength { kind, got: n, expected });
        }
        if b.len() != HEADER_LEN + n + CRC_LEN {
            return Err(ProtocolError::BadLength { got: b.len(), expected: HEADER_LEN + n + CRC_LEN });
        }
        let got = u32::from_le_bytes(b[HEADER_LEN + n..].try_into().unwrap_or([0; 4]));
        let computed = crc32fast::hash(&b[..HEADER_LEN + n]);
        if got != computed {
            return Err(ProtocolError::BadChecksum { got, computed });
        }
        if b[18] != 0 || b[19] != 0 {
            return Err(ProtocolError::Reserved);
        }
        let f = |o: usize, name: &'static str| -> Result<f64, ProtocolError> {
            let v = f64::from_le_bytes(b[HEADER_LEN + o..HEADER_LEN + o + 8].try_into().unwrap_or([0; 8]));
            if v.is_finite() {
                Ok(v)
            } else {
                Err(ProtocolError::NonFinite(name))
            }
        };
        let payload = match kind {
            1 => Payload::Command(Command {
                platform_m: f(0, "platform_m")?,
                platform_velocity_m_s: f(8, "platform_velocity_m_s")?,
                field_kv_mm: f(16, "field_kv_mm")?,
            }),
            2 => Payload::Sample(Sample {
                lvdt_m: f(0, "lvdt_m")?,
                accel_m_s2: f(8, "accel_m_s2")?,
                platform_m: f(16, "platform_m")?,
                status: u32::from_le_bytes(b[HEADER_LEN + 24..HEADER_LEN + 28].try_into().unwrap_or([0; 4])),
            }),
            _ => Payload::Stop,
        };
        Ok(Message {
            seq: u32::from_le_bytes(b[4..8].try_into().unwrap_or([0; 4])),
            timestamp_us: u64::from_le_bytes(b[8..16].try_into().unwrap_or([0; 8])),
            payload,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn finite() -> impl Strategy<Value = f64> {
        -1e6f64..1e6
    }

    fn message() -> impl Strategy<Value = Message> {
        let payload =
            prop_oneof![
                (finite(), finite(), finite()).prop_map(|(a, b, c)| Payload::Command(Command {
                    platform_m: a,
                    platform_velocity_m_s: b,
                    field_kv_mm: c
                })),
                (finite(), finite(), finite(), any::<u32>()).prop_map(|(a, b, c, s)| Payload::Sample(
                    Sample { lvdt_m: a, accel_m_s2: b, platform_m: c, status: s }
                )),
                Just(Payload::Stop),
            ];
        (any::<u32>(), any::<u64>(), payload).prop_map(|(seq, timestamp_us, payload)| Message {
            seq,
            timestamp_us,
            payload,
        })
    }

    proptest! {
        #[test]
        fn encode_decode_round_trips(m in message()) {
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(&mut buf);
            prop_assert_eq!(Message::decode(&buf[..n]), Ok(m));
        }

        #[test]
        fn any_single_bit_flip_is_rejected(m in message(), bit in 0usize..(8 * MAX_LEN)) {
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(&mut buf);
            let bit = bit % (8 * n);
            buf[bit / 8] ^= 1 << (bit % 8);
            prop_assert!(Message::decode(&buf[..n]).is_err());
        }

        #[test]
        fn truncated_or_extended_messages_are_rejected(m in message(), cut in 0usize..MAX_LEN, extra in 1usize..8) {
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(&mut buf);
            prop_assert!(Message::decode(&buf[..cut.min(n - 1)]).is_err());
            let mut long = buf[..n].to_vec();
            long.extend(std::iter::repeat_n(0u8, extra));
            prop_assert!(Message::decode(&long).is_err());
        }

        #[test]
        fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..80)) {
            let _ = Message::decode(&bytes);
        }
    }

    #[test]
    fn non_finite_values_are_rejected_even_with_a_valid_checksum() {
        let m = Message {
            seq: 1,
            timestamp_us: 2,
            payload: Payload::Command(Command {
                platform_m: 0.0,
                platform_velocity_m_s: 0.0,
                field_kv_mm: 1.0,
            }),
        };
        let mut buf = [0u8; MAX_LEN];
        let n = m.encode(&mut buf);
        buf[HEADER_LEN + 16..HEADER_LEN + 24].copy_from_slice(&f64::NAN.to_le_bytes());
        let crc = crc32fast::hash(&buf[..n - CRC_LEN]);
        buf[n - CRC_LEN..n].copy_from_slice(&crc.to_le_bytes());
        assert_eq!(Message::decode(&buf[..n]), Err(ProtocolError::NonFinite("field_kv_mm")));
    }
}

#[cfg(test)]
mod doc_example {
    use super::*;

    /// The example of docs/rig-protocol.md.
    #[test]
    fn the_documented_command_bytes() {
        let m = Message {
            seq: 7,
            timestamp_us: 7000,
            payload: Payload::Command(Command {
                platform_m: 0.01,
                platform_velocity_m_s: 0.1,
                field_kv_mm: 2.5,
            }),
        };
        let mut buf = [0u8; MAX_LEN];
        let n = m.encode(&mut buf);
        let expect: [u8; 44] = [
            0x52, 0x4c, 0x01, 0x01, 0x07, 0, 0, 0, 0x58, 0x1b, 0, 0, 0, 0, 0, 0, 0x18, 0, 0, 0, 0x7b, 0x14,
            0xae, 0x47, 0xe1, 0x7a, 0x84, 0x3f, 0x9a, 0x99, 0x99, 0x99, 0x99, 0x99, 0xb9, 0x3f, 0, 0, 0, 0,
            0, 0, 0x04, 0x40,
        ];
        assert_eq!(n, 48);
        assert_eq!(&buf[..44], &expect);
    }
}
