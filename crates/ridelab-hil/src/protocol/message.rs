//! The messages of the rig protocol, version 3 (`docs/rig-protocol.md`): a 28-byte header, a
//! payload, a trailer (CRC-32, or HMAC-SHA256 with a shared key). Little-endian throughout.
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 2 | magic `b"RL"` |
//! | 2 | 1 | version (2) |
//! | 3 | 1 | type: 1 Command, 2 Sample, 3 Stop, 4 Hello, 5 Accept, 6 Reject |
//! | 4 | 8 | session id (u64; 0 in Hello, and in Reject) |
//! | 12 | 4 | sequence number (u32, wraps) |
//! | 16 | 8 | timestamp, µs since the host's loop started (u64) |
//! | 24 | 2 | payload length n (u16) |
//! | 26 | 1 | trailer: 0 CRC-32, 1 HMAC-SHA256 |
//! | 27 | 1 | reserved, 0 |
//! | 28 | n | payload |
//! | 28 + n | 4 or 32 | the trailer over bytes 0 .. 28 + n |

use super::auth::{self, Key, MAC_LEN};
use thiserror::Error;

/// The first two bytes of every message.
pub const MAGIC: [u8; 2] = *b"RL";
/// The protocol version this implements.
pub const VERSION: u8 = 3;
/// Header bytes.
pub const HEADER_LEN: usize = 28;
/// The longest valid message.
pub const MAX_LEN: usize = HEADER_LEN + ACCEPT_PAYLOAD + MAC_LEN;

const COMMAND_PAYLOAD: usize = 32;
const SAMPLE_PAYLOAD: usize = 32;
const HELLO_PAYLOAD: usize = 24;
const ACCEPT_PAYLOAD: usize = 72;
const REJECT_PAYLOAD: usize = 12;

/// The quantity a damper is commanded in, with its unit: the command says which it carries, so a
/// rig never reads a coil voltage as a field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Electric field of an ER damper, kV/mm (code 1).
    FieldKvMm,
    /// Coil voltage of an MR damper's driver, V (code 2).
    CoilVoltageV,
    /// Coil current of an MR damper's driver, A (code 3).
    CoilCurrentA,
}

impl Quantity {
    /// The wire code.
    pub fn code(self) -> u32 {
        match self {
            Quantity::FieldKvMm => 1,
            Quantity::CoilVoltageV => 2,
            Quantity::CoilCurrentA => 3,
        }
    }

    fn from_code(c: u32) -> Option<Self> {
        match c {
            1 => Some(Quantity::FieldKvMm),
            2 => Some(Quantity::CoilVoltageV),
            3 => Some(Quantity::CoilCurrentA),
            _ => None,
        }
    }

    /// The quantity of a damper's command signal, by its unit.
    pub fn of_unit(unit: &str) -> Option<Self> {
        match unit {
            "kV/mm" => Some(Quantity::FieldKvMm),
            "V" => Some(Quantity::CoilVoltageV),
            "A" => Some(Quantity::CoilCurrentA),
            _ => None,
        }
    }

    /// The unit.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::FieldKvMm => "kV/mm",
            Quantity::CoilVoltageV => "V",
            Quantity::CoilCurrentA => "A",
        }
    }
}

/// Host → rig: where the platform should be and the damper command to apply.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Platform (cabin floor) displacement command, m.
    pub platform_m: f64,
    /// Platform velocity of the commanded trajectory, m/s (for rigs that feed it forward).
    pub platform_velocity_m_s: f64,
    /// The damper command, in `quantity`'s unit (the field in kV/mm for the paper's ER damper).
    pub command: f64,
    /// What `command` is.
    pub quantity: Quantity,
}

/// Status bits of a sample.
pub mod status {
    /// The rig is running normally.
    pub const OK: u32 = 0;
    /// The platform servo reports a fault.
    pub const SERVO_FAULT: u32 = 1;
    /// The damper's amplifier or driver reports a fault.
    pub const AMPLIFIER_FAULT: u32 = 2;
    /// The command was outside the rig's limits and was not applied (the last one is held).
    pub const COMMAND_REFUSED: u32 = 4;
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

/// Host → rig: asks for a session.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hello {
    /// The host's random number, echoed in the answer (binds it to this hello).
    pub nonce: u64,
    /// The loop rate the commands will come at, Hz.
    pub rate_hz: f64,
    /// The damper command quantity the host will send.
    pub quantity: Quantity,
}

/// What a rig can take and what its sensors can plausibly show: the rig's description, sent in
/// the Accept. Every bound is symmetric about 0 but the command's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigLimits {
    /// The damper's command quantity.
    pub quantity: Quantity,
    /// Smallest command, in the quantity's unit.
    pub command_min: f64,
    /// Largest command.
    pub command_max: f64,
    /// Platform stroke: |displacement command| ≤ this, m.
    pub platform_travel_m: f64,
    /// |platform velocity command| ≤ this, m/s.
    pub platform_velocity_m_s: f64,
    /// The LVDT's range: |deflection| ≤ this, m.
    pub lvdt_range_m: f64,
    /// The fastest plausible change of the LVDT reading, m/s.
    pub lvdt_rate_m_s: f64,
    /// The accelerometer's range, m/s².
    pub accel_range_m_s2: f64,
}

impl RigLimits {
    /// Why a command is outside the limits (`None`: within them).
    pub fn refuse(&self, c: &Command) -> Option<String> {
        if c.quantity != self.quantity {
            return Some(format!(
                "the command is a {:?} but the rig's damper takes {:?}",
                c.quantity, self.quantity
            ));
        }
        if c.platform_m.abs() > self.platform_travel_m {
            return Some(format!(
                "platform command {} m is outside the rig's travel ±{} m",
                c.platform_m, self.platform_travel_m
            ));
        }
        if c.platform_velocity_m_s.abs() > self.platform_velocity_m_s {
            return Some(format!(
                "platform velocity command {} m/s is outside the rig's ±{} m/s",
                c.platform_velocity_m_s, self.platform_velocity_m_s
            ));
        }
        if !(self.command_min..=self.command_max).contains(&c.command) {
            return Some(format!(
                "damper command {} {} is outside the rig's {}..{}",
                c.command,
                c.quantity.unit(),
                self.command_min,
                self.command_max
            ));
        }
        None
    }
}

/// Rig → host: the session is open.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Accept {
    /// The hello's nonce.
    pub nonce: u64,
    /// Commands more than this many numbers ahead of the next expected one are refused.
    pub window: u32,
    /// The rig's description.
    pub limits: RigLimits,
}

/// Why a rig did not open a session.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RejectReason {
    /// It serves another session (until that one sends Stop or times out).
    Busy,
    /// Its damper takes another command quantity.
    Quantity,
    /// It runs at another rate.
    Rate,
}

/// Rig → host: no session.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reject {
    /// The hello's nonce.
    pub nonce: u64,
    /// Why.
    pub reason: RejectReason,
}

/// A message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Payload {
    /// Host → rig, every tick.
    Command(Command),
    /// Rig → host, every tick.
    Sample(Sample),
    /// End of the session.
    Stop,
    /// Host → rig: open a session.
    Hello(Hello),
    /// Rig → host: opened.
    Accept(Accept),
    /// Rig → host: refused.
    Reject(Reject),
}

/// A message with its header fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Message {
    /// The session (0 before one is open).
    pub session: u64,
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
    /// Too short.
    #[error("message of {0} bytes is shorter than a header and a trailer")]
    TooShort(usize),
    /// Wrong magic.
    #[error("bad magic {0:02x?} (expected \"RL\")")]
    BadMagic([u8; 2]),
    /// Wrong version.
    #[error("unsupported protocol version {0} (this is version {VERSION})")]
    BadVersion(u8),
    /// Unknown type.
    #[error("unknown message type {0}")]
    BadType(u8),
    /// The payload length does not fit the type.
    #[error("payload length {got} does not fit message type {kind} (expects {expected})")]
    BadPayloadLength {
        /// The message type.
        kind: u8,
        /// The length in the header.
        got: usize,
        /// The type's length.
        expected: usize,
    },
    /// The length does not match the header.
    #[error("message length {got} does not match its header ({expected})")]
    BadLength {
        /// The datagram's length.
        got: usize,
        /// The header's.
        expected: usize,
    },
    /// Sealed with a CRC where a key is configured, with a MAC where none is, or an unknown code.
    #[error("trailer type {got} where {expected} is configured (0 CRC-32, 1 HMAC-SHA256)")]
    WrongAuth {
        /// In the header.
        got: u8,
        /// Configured here.
        expected: u8,
    },
    /// The CRC or the MAC does not match.
    #[error("checksum or MAC mismatch")]
    BadTrailer,
    /// Reserved bytes not zero.
    #[error("reserved header bytes are not zero")]
    Reserved,
    /// A non-finite float.
    #[error("non-finite value in field {0}")]
    NonFinite(&'static str),
    /// A field out of its domain (an unknown quantity code, a rate ≤ 0, limits out of order).
    #[error("invalid field {0}")]
    Invalid(&'static str),
}

impl ProtocolError {
    /// Whether the datagram failed the key (spoofed, or sealed otherwise) rather than arriving
    /// damaged: with a key (`keyed`) a MAC mismatch is counted so, since a forgery and damage
    /// look alike.
    pub fn is_unauthenticated(&self, keyed: bool) -> bool {
        matches!(self, ProtocolError::WrongAuth { .. }) || (keyed && *self == ProtocolError::BadTrailer)
    }
}

struct Writer<'a> {
    buf: &'a mut [u8],
    at: usize,
}

impl Writer<'_> {
    fn put(&mut self, b: &[u8]) {
        self.buf[self.at..self.at + b.len()].copy_from_slice(b);
        self.at += b.len();
    }
    fn f64(&mut self, v: f64) {
        self.put(&v.to_le_bytes());
    }
    fn u32(&mut self, v: u32) {
        self.put(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.put(&v.to_le_bytes());
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut a = [0u8; N];
        a.copy_from_slice(&self.b[self.at..self.at + N]);
        self.at += N;
        a
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn f64(&mut self, name: &'static str) -> Result<f64, ProtocolError> {
        let v = f64::from_le_bytes(self.take());
        if v.is_finite() {
            Ok(v)
        } else {
            Err(ProtocolError::NonFinite(name))
        }
    }
    fn positive(&mut self, name: &'static str) -> Result<f64, ProtocolError> {
        let v = self.f64(name)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(ProtocolError::Invalid(name))
        }
    }
    fn quantity(&mut self, name: &'static str) -> Result<Quantity, ProtocolError> {
        Quantity::from_code(self.u32()).ok_or(ProtocolError::Invalid(name))
    }
}

impl Payload {
    fn kind(&self) -> u8 {
        match self {
            Payload::Command(_) => 1,
            Payload::Sample(_) => 2,
            Payload::Stop => 3,
            Payload::Hello(_) => 4,
            Payload::Accept(_) => 5,
            Payload::Reject(_) => 6,
        }
    }

    fn len_of(kind: u8) -> Option<usize> {
        Some(match kind {
            1 => COMMAND_PAYLOAD,
            2 => SAMPLE_PAYLOAD,
            3 => 0,
            4 => HELLO_PAYLOAD,
            5 => ACCEPT_PAYLOAD,
            6 => REJECT_PAYLOAD,
            _ => return None,
        })
    }

    fn write(&self, w: &mut Writer) {
        match *self {
            Payload::Command(c) => {
                w.f64(c.platform_m);
                w.f64(c.platform_velocity_m_s);
                w.f64(c.command);
                w.u32(c.quantity.code());
                w.u32(0);
            }
            Payload::Sample(s) => {
                w.f64(s.lvdt_m);
                w.f64(s.accel_m_s2);
                w.f64(s.platform_m);
                w.u32(s.status);
                w.u32(0);
            }
            Payload::Stop => {}
            Payload::Hello(h) => {
                w.u64(h.nonce);
                w.f64(h.rate_hz);
                w.u32(h.quantity.code());
                w.u32(0);
            }
            Payload::Accept(a) => {
                let l = a.limits;
                w.u64(a.nonce);
                w.u32(a.window);
                w.u32(l.quantity.code());
                for v in [
                    l.command_min,
                    l.command_max,
                    l.platform_travel_m,
                    l.platform_velocity_m_s,
                    l.lvdt_range_m,
                    l.lvdt_rate_m_s,
                    l.accel_range_m_s2,
                ] {
                    w.f64(v);
                }
            }
            Payload::Reject(r) => {
                w.u64(r.nonce);
                w.u32(match r.reason {
                    RejectReason::Busy => 1,
                    RejectReason::Quantity => 2,
                    RejectReason::Rate => 3,
                });
            }
        }
    }

    fn read(kind: u8, r: &mut Reader) -> Result<Payload, ProtocolError> {
        let pad =
            |r: &mut Reader, name| if r.u32() == 0 { Ok(()) } else { Err(ProtocolError::Invalid(name)) };
        Ok(match kind {
            1 => {
                let c = Command {
                    platform_m: r.f64("platform_m")?,
                    platform_velocity_m_s: r.f64("platform_velocity_m_s")?,
                    command: r.f64("command")?,
                    quantity: r.quantity("quantity")?,
                };
                pad(r, "command padding")?;
                Payload::Command(c)
            }
            2 => {
                let s = Sample {
                    lvdt_m: r.f64("lvdt_m")?,
                    accel_m_s2: r.f64("accel_m_s2")?,
                    platform_m: r.f64("platform_m")?,
                    status: r.u32(),
                };
                pad(r, "sample padding")?;
                Payload::Sample(s)
            }
            3 => Payload::Stop,
            4 => {
                let h = Hello {
                    nonce: r.u64(),
                    rate_hz: r.positive("rate_hz")?,
                    quantity: r.quantity("quantity")?,
                };
                pad(r, "hello padding")?;
                Payload::Hello(h)
            }
            5 => {
                let nonce = r.u64();
                let window = r.u32();
                if window == 0 {
                    return Err(ProtocolError::Invalid("window"));
                }
                let quantity = r.quantity("quantity")?;
                let (command_min, command_max) = (r.f64("command_min")?, r.f64("command_max")?);
                if command_min > command_max {
                    return Err(ProtocolError::Invalid("command_max"));
                }
                let limits = RigLimits {
                    quantity,
                    command_min,
                    command_max,
                    platform_travel_m: r.positive("platform_travel_m")?,
                    platform_velocity_m_s: r.positive("platform_velocity_m_s")?,
                    lvdt_range_m: r.positive("lvdt_range_m")?,
                    lvdt_rate_m_s: r.positive("lvdt_rate_m_s")?,
                    accel_range_m_s2: r.positive("accel_range_m_s2")?,
                };
                Payload::Accept(Accept { nonce, window, limits })
            }
            _ => {
                let nonce = r.u64();
                let reason = match r.u32() {
                    1 => RejectReason::Busy,
                    2 => RejectReason::Quantity,
                    3 => RejectReason::Rate,
                    _ => return Err(ProtocolError::Invalid("reason")),
                };
                Payload::Reject(Reject { nonce, reason })
            }
        })
    }
}

impl Message {
    /// Encodes into `buf`, sealed with `key` (HMAC-SHA256) or a CRC-32 without; returns the length.
    pub fn encode(&self, key: Option<&Key>, buf: &mut [u8; MAX_LEN]) -> usize {
        let kind = self.payload.kind();
        let n = Payload::len_of(kind).unwrap_or(0);
        let code = auth::auth_code(key);
        let mut w = Writer { buf: &mut buf[..], at: 0 };
        w.put(&MAGIC);
        w.put(&[VERSION, kind]);
        w.u64(self.session);
        w.u32(self.seq);
        w.u64(self.timestamp_us);
        w.put(&(n as u16).to_le_bytes());
        w.put(&[code, 0]);
        self.payload.write(&mut w);
        let end = HEADER_LEN + n;
        let (body, trailer) = buf.split_at_mut(end);
        auth::seal(key, body, trailer);
        end + auth::trailer_len(code)
    }

    /// Decodes one message sealed as `key` says (a CRC-32 without), rejecting anything malformed.
    pub fn decode(b: &[u8], key: Option<&Key>) -> Result<Message, ProtocolError> {
        if b.len() < HEADER_LEN + auth::CRC_LEN {
            return Err(ProtocolError::TooShort(b.len()));
        }
        if b[0..2] != MAGIC {
            return Err(ProtocolError::BadMagic([b[0], b[1]]));
        }
        if b[2] != VERSION {
            return Err(ProtocolError::BadVersion(b[2]));
        }
        let kind = b[3];
        let expected = Payload::len_of(kind).ok_or(ProtocolError::BadType(kind))?;
        let n = u16::from_le_bytes([b[24], b[25]]) as usize;
        if n != expected {
            return Err(ProtocolError::BadPayloadLength { kind, got: n, expected });
        }
        let want = auth::auth_code(key);
        if b[26] != want {
            return Err(ProtocolError::WrongAuth { got: b[26], expected: want });
        }
        let total = HEADER_LEN + n + auth::trailer_len(want);
        if b.len() != total {
            return Err(ProtocolError::BadLength { got: b.len(), expected: total });
        }
        if !auth::verify(key, &b[..HEADER_LEN + n], &b[HEADER_LEN + n..]) {
            return Err(ProtocolError::BadTrailer);
        }
        if b[27] != 0 {
            return Err(ProtocolError::Reserved);
        }
        let mut r = Reader { b, at: 4 };
        let session = r.u64();
        let seq = r.u32();
        let timestamp_us = r.u64();
        r.at = HEADER_LEN;
        let payload = Payload::read(kind, &mut r)?;
        Ok(Message { session, seq, timestamp_us, payload })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn finite() -> impl Strategy<Value = f64> {
        -1e6f64..1e6
    }

    fn quantity() -> impl Strategy<Value = Quantity> {
        prop_oneof![Just(Quantity::FieldKvMm), Just(Quantity::CoilVoltageV), Just(Quantity::CoilCurrentA)]
    }

    fn limits() -> impl Strategy<Value = RigLimits> {
        (quantity(), finite(), 0.0f64..10.0, proptest::array::uniform5(1e-3f64..1e3)).prop_map(
            |(q, lo, w, p)| RigLimits {
                quantity: q,
                command_min: lo,
                command_max: lo + w,
                platform_travel_m: p[0],
                platform_velocity_m_s: p[1],
                lvdt_range_m: p[2],
                lvdt_rate_m_s: p[3],
                accel_range_m_s2: p[4],
            },
        )
    }

    fn message() -> impl Strategy<Value = Message> {
        let payload = prop_oneof![
            (finite(), finite(), finite(), quantity()).prop_map(|(a, b, c, q)| Payload::Command(Command {
                platform_m: a,
                platform_velocity_m_s: b,
                command: c,
                quantity: q,
            })),
            (finite(), finite(), finite(), any::<u32>()).prop_map(|(a, b, c, s)| Payload::Sample(Sample {
                lvdt_m: a,
                accel_m_s2: b,
                platform_m: c,
                status: s
            })),
            Just(Payload::Stop),
            (any::<u64>(), 1e-3f64..1e5, quantity())
                .prop_map(|(nonce, rate_hz, quantity)| Payload::Hello(Hello { nonce, rate_hz, quantity })),
            (any::<u64>(), 1u32..u32::MAX, limits())
                .prop_map(|(nonce, window, limits)| Payload::Accept(Accept { nonce, window, limits })),
            (
                any::<u64>(),
                prop_oneof![Just(RejectReason::Busy), Just(RejectReason::Quantity), Just(RejectReason::Rate)]
            )
                .prop_map(|(nonce, reason)| Payload::Reject(Reject { nonce, reason })),
        ];
        (any::<u64>(), any::<u32>(), any::<u64>(), payload)
            .prop_map(|(session, seq, timestamp_us, payload)| Message { session, seq, timestamp_us, payload })
    }

    fn key() -> Key {
        Key::new(b"a test key of 32 bytes, no more!".to_vec()).unwrap()
    }

    proptest! {
        #[test]
        fn encode_decode_round_trips_with_and_without_a_key(m in message(), keyed in any::<bool>()) {
            let k = key();
            let key = keyed.then_some(&k);
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(key, &mut buf);
            prop_assert_eq!(Message::decode(&buf[..n], key), Ok(m));
        }

        #[test]
        fn any_single_bit_flip_is_rejected(m in message(), keyed in any::<bool>(), bit in 0usize..(8 * MAX_LEN)) {
            let k = key();
            let key = keyed.then_some(&k);
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(key, &mut buf);
            let bit = bit % (8 * n);
            buf[bit / 8] ^= 1 << (bit % 8);
            prop_assert!(Message::decode(&buf[..n], key).is_err());
        }

        #[test]
        fn truncated_or_extended_messages_are_rejected(m in message(), cut in 0usize..MAX_LEN, extra in 1usize..8) {
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(None, &mut buf);
            prop_assert!(Message::decode(&buf[..cut.min(n - 1)], None).is_err());
            let mut long = buf[..n].to_vec();
            long.extend(std::iter::repeat_n(0u8, extra));
            prop_assert!(Message::decode(&long, None).is_err());
        }

        #[test]
        fn a_datagram_sealed_otherwise_is_unauthenticated(m in message()) {
            let k = key();
            let other = Key::new(vec![9; 32]).unwrap();
            let mut buf = [0u8; MAX_LEN];
            let n = m.encode(None, &mut buf);
            prop_assert!(Message::decode(&buf[..n], Some(&k)).unwrap_err().is_unauthenticated(true));
            let n = m.encode(Some(&other), &mut buf);
            prop_assert_eq!(Message::decode(&buf[..n], Some(&k)), Err(ProtocolError::BadTrailer));
            prop_assert!(Message::decode(&buf[..n], None).unwrap_err().is_unauthenticated(false));
        }

        #[test]
        fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..160)) {
            let _ = Message::decode(&bytes, None);
            let _ = Message::decode(&bytes, Some(&key()));
        }
    }

    fn field_command(session: u64, seq: u32, timestamp_us: u64, p: f64, v: f64, e: f64) -> Message {
        let c =
            Command { platform_m: p, platform_velocity_m_s: v, command: e, quantity: Quantity::FieldKvMm };
        Message { session, seq, timestamp_us, payload: Payload::Command(c) }
    }

    #[test]
    fn non_finite_values_are_rejected_even_with_a_valid_checksum() {
        let m = field_command(5, 1, 2, 0.0, 0.0, 1.0);
        let mut buf = [0u8; MAX_LEN];
        let n = m.encode(None, &mut buf);
        buf[HEADER_LEN + 16..HEADER_LEN + 24].copy_from_slice(&f64::NAN.to_le_bytes());
        let crc = crc32fast::hash(&buf[..n - auth::CRC_LEN]);
        buf[n - auth::CRC_LEN..n].copy_from_slice(&crc.to_le_bytes());
        assert_eq!(Message::decode(&buf[..n], None), Err(ProtocolError::NonFinite("command")));
    }

    /// The example of docs/rig-protocol.md.
    #[test]
    fn the_documented_command_bytes() {
        let m = field_command(0x0123_4567_89ab_cdef, 7, 7000, 0.01, 0.1, 2.5);
        let mut buf = [0u8; MAX_LEN];
        let n = m.encode(None, &mut buf);
        let expect: [u8; 60] = [
            0x52, 0x4c, 0x03, 0x01, 0xef, 0xcd, 0xab, 0x89, 0x67, 0x45, 0x23, 0x01, 0x07, 0, 0, 0, 0x58,
            0x1b, 0, 0, 0, 0, 0, 0, 0x20, 0, 0, 0, 0x7b, 0x14, 0xae, 0x47, 0xe1, 0x7a, 0x84, 0x3f, 0x9a,
            0x99, 0x99, 0x99, 0x99, 0x99, 0xb9, 0x3f, 0, 0, 0, 0, 0, 0, 0x04, 0x40, 1, 0, 0, 0, 0, 0, 0, 0,
        ];
        assert_eq!(n, 64);
        assert_eq!(&buf[..60], &expect);
        // The CRC-32 the document prints, as Python's zlib.crc32 computes it (independent of crc32fast).
        assert_eq!(&buf[60..64], &[0x06, 0x7a, 0x57, 0x1d]);
    }
}
