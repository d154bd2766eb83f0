//! The rig emulator (`ridelab rig`): serves one session at a time, bound by the hello/accept
//! handshake to one host address and a random session id (and, with a shared key, to the key);
//! every other datagram is counted by cause and dropped. A new session is accepted only after
//! the current one sent Stop or fell silent for the session timeout.

use super::client::count;
use super::nothing_to_read;
use crate::error::HilError;
use crate::protocol::{distance, Accept, Key, Message, Payload, Reject, RejectReason, RigLimits, MAX_LEN};
use crate::rig::{FaultCounters, Rig, SimRig};
use rand::{RngExt, SeedableRng};
use ridelab::damper::Damper;
use ridelab::occupant::Occupant;
use serde::Serialize;
use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Fault injection of the emulator.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Injection {
    /// Probability of not answering a command.
    pub drop: f64,
    /// Delay of every answer.
    pub delay: Duration,
    /// Probability of sending an answer twice.
    pub duplicate: f64,
    /// Probability of flipping a byte of an answer.
    pub corrupt: f64,
    /// Seed of the injected faults.
    pub seed: u64,
}

/// How the emulator serves.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    /// Faults injected into the answers.
    pub inject: Injection,
    /// The shared key; `None`: CRC-32 only.
    pub key: Option<Key>,
    /// Commands more than this many sequence numbers ahead of the next expected one are refused.
    pub window: u32,
    /// A session silent this long is over.
    pub session_timeout: Duration,
    /// Return after this many sessions (`None`: until stopped).
    pub sessions: Option<u64>,
}

impl Default for ServeOptions {
    fn default() -> Self {
        Self {
            inject: Injection::default(),
            key: None,
            window: 64,
            session_timeout: Duration::from_secs(2),
            sessions: None,
        }
    }
}

/// What the emulator saw, every dropped datagram by cause.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ServeStats {
    /// Sessions opened.
    pub sessions: u64,
    /// Sessions that ended by falling silent rather than by Stop.
    pub timed_out: u64,
    /// Commands applied and answered.
    pub commands: u64,
    /// Commands outside the rig's limits (answered with `COMMAND_REFUSED`, not applied).
    pub refused: u64,
    /// Answers dropped by the injection.
    pub dropped: u64,
    /// Datagrams that failed to decode.
    pub malformed: u64,
    /// Datagrams that failed the key.
    pub unauthenticated: u64,
    /// Valid datagrams of no open session (another id, another address, none open, a rig's type).
    pub foreign: u64,
    /// Commands whose sequence number was already passed (replays, duplicates, reordering).
    pub replayed: u64,
    /// Commands further ahead than the window.
    pub out_of_window: u64,
    /// Hellos refused while a session was open.
    pub busy: u64,
}

/// A session's start and end, for the emulator's log.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ServeEvent {
    /// A session opened.
    Opened {
        /// The host.
        peer: SocketAddr,
        /// Its id.
        session: u64,
    },
    /// A session ended.
    Closed {
        /// The host.
        peer: SocketAddr,
        /// Commands it sent that were applied.
        commands: u64,
        /// It fell silent instead of sending Stop.
        timed_out: bool,
    },
}

struct Session<D: Damper, O: Occupant> {
    id: u64,
    peer: SocketAddr,
    nonce: u64,
    next: u32,
    commands: u64,
    heard: Instant,
    rig: SimRig<D, O>,
}

/// Serves the protocol on `socket` with simulated rigs (a fresh one from `new_rig` per session)
/// until `stop` is set or `opts.sessions` sessions are over.
pub fn serve<D: Damper, O: Occupant>(
    socket: &UdpSocket,
    new_rig: &mut dyn FnMut() -> Result<SimRig<D, O>, HilError>,
    opts: &ServeOptions,
    stop: &AtomicBool,
    on_event: &mut dyn FnMut(ServeEvent),
) -> Result<ServeStats, HilError> {
    let inject = opts.inject;
    let key = opts.key.as_ref();
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(inject.seed);
    let mut stats = ServeStats::default();
    let mut queue: Vec<(Instant, Vec<u8>, SocketAddr)> = Vec::new();
    let mut buf = [0u8; 256];
    let mut out = [0u8; MAX_LEN];
    let mut session: Option<Session<D, O>> = None;
    let mut ended = 0u64;
    socket.set_read_timeout(Some(Duration::from_millis(1)))?;
    while !stop.load(Ordering::Relaxed) && opts.sessions.is_none_or(|n| ended < n) {
        let now = Instant::now();
        let mut i = 0;
        while i < queue.len() {
            if queue[i].0 <= now {
                let (_, bytes, to) = queue.swap_remove(i);
                let _ = socket.send_to(&bytes, to);
            } else {
                i += 1;
            }
        }
        if session.as_ref().is_some_and(|s| s.heard.elapsed() > opts.session_timeout) {
            if let Some(s) = session.take() {
                stats.timed_out += 1;
                ended += 1;
                on_event(ServeEvent::Closed { peer: s.peer, commands: s.commands, timed_out: true });
            }
            continue;
        }
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(x) => x,
            Err(e) if nothing_to_read(&e) => continue,
            Err(e) => return Err(e.into()),
        };
        let msg = match Message::decode(&buf[..n], key) {
            Ok(m) => m,
            Err(e) => {
                let mut f = FaultCounters::default();
                count(&mut f, &e, key.is_some());
                stats.malformed += f.malformed;
                stats.unauthenticated += f.unauthenticated;
                continue;
            }
        };
        if let Payload::Hello(h) = msg.payload {
            let reply = |payload| Message { session: 0, seq: msg.seq, timestamp_us: 0, payload };
            match &session {
                // A resent hello (its Accept was lost): the same answer again.
                Some(s) if s.peer == from && s.nonce == h.nonce => {
                    let a = accept(s.id, h.nonce, opts.window, s.rig.limits());
                    let len = Message { session: s.id, ..a }.encode(key, &mut out);
                    let _ = socket.send_to(&out[..len], from);
                }
                Some(_) => {
                    stats.busy += 1;
                    let r = reply(Payload::Reject(Reject { nonce: h.nonce, reason: RejectReason::Busy }));
                    let len = r.encode(key, &mut out);
                    let _ = socket.send_to(&out[..len], from);
                }
                None => {
                    let rig = new_rig()?;
                    let limits = rig.limits();
                    let reason = if h.quantity != limits.quantity {
                        Some(RejectReason::Quantity)
                    } else if (h.rate_hz * rig.period_s() - 1.0).abs() > 1e-9 {
                        Some(RejectReason::Rate)
                    } else {
                        None
                    };
                    if let Some(reason) = reason {
                        let len =
                            reply(Payload::Reject(Reject { nonce: h.nonce, reason })).encode(key, &mut out);
                        let _ = socket.send_to(&out[..len], from);
                        continue;
                    }
                    let mut id = 0u64;
                    while id == 0 {
                        id = rand::rng().random();
                    }
                    let len = accept(id, h.nonce, opts.window, limits).encode(key, &mut out);
                    let _ = socket.send_to(&out[..len], from);
                    stats.sessions += 1;
                    on_event(ServeEvent::Opened { peer: from, session: id });
                    session = Some(Session {
                        id,
                        peer: from,
                        nonce: h.nonce,
                        next: msg.seq,
                        commands: 0,
                        heard: Instant::now(),
                        rig,
                    });
                }
            }
            continue;
        }
        let Some(s) = session.as_mut().filter(|s| s.peer == from && s.id == msg.session) else {
            stats.foreign += 1;
            continue;
        };
        let cmd = match msg.payload {
            Payload::Command(c) => c,
            Payload::Stop => {
                if let Some(s) = session.take() {
                    ended += 1;
                    on_event(ServeEvent::Closed { peer: s.peer, commands: s.commands, timed_out: false });
                }
                continue;
            }
            _ => {
                stats.foreign += 1;
                continue;
            }
        };
        let ahead = distance(msg.seq, s.next);
        if ahead < 0 {
            stats.replayed += 1;
            continue;
        }
        if ahead as u32 >= opts.window {
            stats.out_of_window += 1;
            continue;
        }
        s.next = msg.seq.wrapping_add(1);
        s.heard = Instant::now();
        s.commands += 1;
        stats.commands += 1;
        let sample = s.rig.advance(&cmd);
        if sample.status & crate::protocol::status::COMMAND_REFUSED != 0 {
            stats.refused += 1;
        }
        if rng.random_range(0.0..1.0) < inject.drop {
            stats.dropped += 1;
            continue;
        }
        let answer = Message {
            session: s.id,
            seq: msg.seq,
            timestamp_us: msg.timestamp_us,
            payload: Payload::Sample(sample),
        };
        let len = answer.encode(key, &mut out);
        if rng.random_range(0.0..1.0) < inject.corrupt {
            let k = rng.random_range(0..len);
            out[k] ^= 0x5a;
        }
        let copies = if rng.random_range(0.0..1.0) < inject.duplicate { 2 } else { 1 };
        for _ in 0..copies {
            if inject.delay.is_zero() {
                let _ = socket.send_to(&out[..len], from);
            } else {
                queue.push((Instant::now() + inject.delay, out[..len].to_vec(), from));
            }
        }
    }
    Ok(stats)
}

fn accept(session: u64, nonce: u64, window: u32, limits: RigLimits) -> Message {
    Message { session, seq: 0, timestamp_us: 0, payload: Payload::Accept(Accept { nonce, window, limits }) }
}
