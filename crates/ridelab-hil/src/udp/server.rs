//! The rig emulator (`ridelab rig`): serves one session at a time, bound by the hello/accept
//! handshake to one host address and a random session id (and, with a shared key, to the key);
//! every other datagram is counted by cause and dropped.
//!
//! Version 3 of the protocol opens a session in two steps, so that a replayed Hello cannot hold
//! the rig: the Accept's session id is a fresh random challenge, and the session is only
//! *half-open* until the host's first valid Command carries it back (sealed under the key, when
//! there is one: a replayer without the key cannot answer). A half-open session never blocks a
//! new Hello (the newest replaces it) and expires after [`HALF_OPEN_TIMEOUT`]. An established
//! session ends on Stop or after the session timeout without a valid command; only then is a
//! Hello from another host accepted.

use super::nothing_to_read;
use crate::error::HilError;
use crate::protocol::{
    distance, status, Accept, Command, Hello, Key, Message, Payload, Reject, RejectReason, RigLimits, MAX_LEN,
};
use crate::rig::{Rig, SimRig};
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
    /// Half-open sessions replaced by a newer Hello before their first command.
    pub replaced: u64,
    /// Half-open sessions that expired without a first command.
    pub half_open_expired: u64,
}

/// How long a half-open session (accepted, no valid command yet) waits for its first command.
pub const HALF_OPEN_TIMEOUT: Duration = Duration::from_millis(200);

/// A session's start and end, for the emulator's log.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ServeEvent {
    /// A session opened: its host's first valid command answered the Accept.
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
    /// When it was accepted (half-open) or last heard a valid command (established).
    heard: Instant,
    /// Whether a valid command has answered the Accept.
    established: bool,
    rig: SimRig<D, O>,
}

/// Where the emulator's answers go: `(bytes, to, after)`, sent after the delay `after`.
pub type Outbox<'a> = dyn FnMut(&[u8], SocketAddr, Duration) + 'a;

/// The emulator without its socket: one datagram in, its answers out. [`serve`] drives it from a
/// socket; a test or a fuzzer drives it directly.
pub struct Emulator<'a, D: Damper, O: Occupant> {
    new_rig: &'a mut dyn FnMut() -> Result<SimRig<D, O>, HilError>,
    opts: ServeOptions,
    rng: rand::rngs::ChaCha8Rng,
    stats: ServeStats,
    session: Option<Session<D, O>>,
    ended: u64,
    out: [u8; MAX_LEN],
    session_id: fn() -> u64,
}

/// A random non-zero session id from the operating system's generator.
fn random_session_id() -> u64 {
    loop {
        let id: u64 = rand::rng().random();
        if id != 0 {
            return id;
        }
    }
}

impl<'a, D: Damper, O: Occupant> Emulator<'a, D, O> {
    /// An emulator building a fresh rig per session with `new_rig`.
    pub fn new(new_rig: &'a mut dyn FnMut() -> Result<SimRig<D, O>, HilError>, opts: &ServeOptions) -> Self {
        Self {
            new_rig,
            rng: rand::rngs::ChaCha8Rng::seed_from_u64(opts.inject.seed),
            opts: opts.clone(),
            stats: ServeStats::default(),
            session: None,
            ended: 0,
            out: [0; MAX_LEN],
            session_id: random_session_id,
        }
    }

    /// Session ids from `f` instead of the operating system's generator: for tests and fuzzing,
    /// which must be able to address a session (never for a rig on a network).
    pub fn with_session_ids(mut self, f: fn() -> u64) -> Self {
        self.session_id = f;
        self
    }

    /// What it saw so far.
    pub fn stats(&self) -> ServeStats {
        self.stats
    }

    /// Sessions that ended (by Stop or timeout).
    pub fn sessions_ended(&self) -> u64 {
        self.ended
    }

    /// Ends a session silent for longer than the session timeout at `now`, and a half-open one
    /// older than [`HALF_OPEN_TIMEOUT`].
    pub fn expire(&mut self, now: Instant, on_event: &mut dyn FnMut(ServeEvent)) {
        let Some(s) = self.session.as_ref() else { return };
        let timeout = if s.established { self.opts.session_timeout } else { HALF_OPEN_TIMEOUT };
        if now.saturating_duration_since(s.heard) <= timeout {
            return;
        }
        if let Some(s) = self.session.take() {
            if s.established {
                self.stats.timed_out += 1;
                self.ended += 1;
                on_event(ServeEvent::Closed { peer: s.peer, commands: s.commands, timed_out: true });
            } else {
                self.stats.half_open_expired += 1;
            }
        }
    }

    fn reply(&mut self, m: &Message, to: SocketAddr, send: &mut Outbox) {
        let len = m.encode(self.opts.key.as_ref(), &mut self.out);
        send(&self.out[..len], to, Duration::ZERO);
    }

    /// Handles one datagram `bytes` from `from` received at `now`.
    pub fn handle(
        &mut self,
        bytes: &[u8],
        from: SocketAddr,
        now: Instant,
        send: &mut Outbox,
        on_event: &mut dyn FnMut(ServeEvent),
    ) -> Result<(), HilError> {
        let key = self.opts.key.as_ref();
        let msg = match Message::decode(bytes, key) {
            Ok(m) => m,
            Err(e) if e.is_unauthenticated(key.is_some()) => {
                self.stats.unauthenticated += 1;
                return Ok(());
            }
            Err(_) => {
                self.stats.malformed += 1;
                return Ok(());
            }
        };
        if let Payload::Hello(h) = msg.payload {
            return self.on_hello(&h, msg.seq, from, now, send);
        }
        let Some(s) = self.session.as_ref().filter(|s| s.peer == from && s.id == msg.session) else {
            self.stats.foreign += 1;
            return Ok(());
        };
        match msg.payload {
            Payload::Command(c) => self.on_command(&c, &msg, from, now, send, on_event),
            Payload::Stop => {
                let (peer, commands, established) = (s.peer, s.commands, s.established);
                self.session = None;
                if established {
                    self.ended += 1;
                    on_event(ServeEvent::Closed { peer, commands, timed_out: false });
                }
            }
            _ => self.stats.foreign += 1,
        }
        Ok(())
    }

    /// A hello: the same Accept again to its own host, Busy to another while a session is
    /// established, else a new half-open session replacing any half-open one (or a Reject for
    /// another quantity or rate).
    fn on_hello(
        &mut self,
        h: &Hello,
        seq: u32,
        from: SocketAddr,
        now: Instant,
        send: &mut Outbox,
    ) -> Result<(), HilError> {
        let reject = |reason| Message {
            session: 0,
            seq,
            timestamp_us: 0,
            payload: Payload::Reject(Reject { nonce: h.nonce, reason }),
        };
        if let Some(s) = &self.session {
            // A resent hello of the session's own host (its Accept was lost): the same answer.
            if s.peer == from && s.nonce == h.nonce {
                let answer = accept(s.id, h.nonce, self.opts.window, s.rig.limits());
                self.reply(&answer, from, send);
                return Ok(());
            }
            if s.established {
                self.stats.busy += 1;
                self.reply(&reject(RejectReason::Busy), from, send);
                return Ok(());
            }
            self.stats.replaced += 1;
            self.session = None;
        }
        let rig = (self.new_rig)()?;
        let limits = rig.limits();
        if h.quantity != limits.quantity {
            self.reply(&reject(RejectReason::Quantity), from, send);
        } else if (h.rate_hz * rig.period_s() - 1.0).abs() > 1e-9 {
            self.reply(&reject(RejectReason::Rate), from, send);
        } else {
            let id = (self.session_id)();
            self.reply(&accept(id, h.nonce, self.opts.window, limits), from, send);
            let established = false;
            self.session = Some(Session {
                id,
                peer: from,
                nonce: h.nonce,
                next: seq,
                commands: 0,
                heard: now,
                established,
                rig,
            });
        }
        Ok(())
    }

    /// A command of the open session: applied if within the window, answered with the sample
    /// (through the fault injection); the first one establishes a half-open session.
    fn on_command(
        &mut self,
        cmd: &Command,
        msg: &Message,
        from: SocketAddr,
        now: Instant,
        send: &mut Outbox,
        on_event: &mut dyn FnMut(ServeEvent),
    ) {
        let Some(s) = self.session.as_mut() else { return };
        let ahead = distance(msg.seq, s.next);
        if ahead < 0 {
            self.stats.replayed += 1;
            return;
        }
        if ahead as u32 >= self.opts.window {
            self.stats.out_of_window += 1;
            return;
        }
        if !s.established {
            s.established = true;
            self.stats.sessions += 1;
            on_event(ServeEvent::Opened { peer: from, session: s.id });
        }
        s.next = msg.seq.wrapping_add(1);
        s.heard = now;
        s.commands += 1;
        self.stats.commands += 1;
        let sample = s.rig.advance(cmd);
        let id = s.id;
        if sample.status & status::COMMAND_REFUSED != 0 {
            self.stats.refused += 1;
        }
        let inject = self.opts.inject;
        if self.rng.random_range(0.0..1.0) < inject.drop {
            self.stats.dropped += 1;
            return;
        }
        let answer = Message {
            session: id,
            seq: msg.seq,
            timestamp_us: msg.timestamp_us,
            payload: Payload::Sample(sample),
        };
        let len = answer.encode(self.opts.key.as_ref(), &mut self.out);
        if self.rng.random_range(0.0..1.0) < inject.corrupt {
            let k = self.rng.random_range(0..len);
            self.out[k] ^= 0x5a;
        }
        let copies = if self.rng.random_range(0.0..1.0) < inject.duplicate { 2 } else { 1 };
        for _ in 0..copies {
            send(&self.out[..len], from, inject.delay);
        }
    }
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
    let mut emulator = Emulator::new(new_rig, opts);
    let mut queue: Vec<(Instant, Vec<u8>, SocketAddr)> = Vec::new();
    let mut buf = [0u8; 256];
    socket.set_read_timeout(Some(Duration::from_millis(1)))?;
    while !stop.load(Ordering::Relaxed) && opts.sessions.is_none_or(|n| emulator.sessions_ended() < n) {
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
        emulator.expire(now, on_event);
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(x) => x,
            Err(e) if nothing_to_read(&e) => continue,
            Err(e) => return Err(e.into()),
        };
        let mut send = |bytes: &[u8], to: SocketAddr, after: Duration| {
            if after.is_zero() {
                let _ = socket.send_to(bytes, to);
            } else {
                queue.push((Instant::now() + after, bytes.to_vec(), to));
            }
        };
        emulator.handle(&buf[..n], from, Instant::now(), &mut send, on_event)?;
    }
    Ok(emulator.stats())
}

fn accept(session: u64, nonce: u64, window: u32, limits: RigLimits) -> Message {
    Message { session, seq: 0, timestamp_us: 0, payload: Payload::Accept(Accept { nonce, window, limits }) }
}
