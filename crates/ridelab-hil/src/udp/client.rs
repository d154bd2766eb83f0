//! The host's end of the link: opens a session with a hello, then sends a command and reads a
//! sample per tick, counting everything it drops by cause.

use super::nothing_to_read;
use crate::error::{HilError, HilOption};
use crate::protocol::{
    distance, Command, Hello, Key, Mark, Message, Payload, ProtocolError, Quantity, RejectReason, RigLimits,
    Sample, SeenWindow, MAX_LEN,
};
use crate::rig::{FaultCounters, Rig};
use rand::RngExt;
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// How the host opens the link.
#[derive(Debug, Clone)]
pub struct LinkOptions {
    /// The shared key (HMAC-SHA256 on every datagram); `None`: CRC-32 only.
    pub key: Option<Key>,
    /// The loop rate the rig must run at, Hz.
    pub rate_hz: f64,
    /// The damper command quantity the host sends.
    pub quantity: Quantity,
    /// How long to wait for the rig's Accept, over all hellos.
    pub handshake_timeout: Duration,
    /// Hellos sent within it (a lost one is resent).
    pub hellos: u32,
}

impl Default for LinkOptions {
    fn default() -> Self {
        Self {
            key: None,
            rate_hz: 1000.0,
            quantity: Quantity::FieldKvMm,
            handshake_timeout: Duration::from_secs(2),
            hellos: 10,
        }
    }
}

/// The host's judgement of one datagram from the rig: the sample of the tick it waits for, or
/// a count of why not. Separate from the socket so that it can be tested and fuzzed alone.
#[derive(Debug, Clone)]
pub struct ReplyFilter {
    key: Option<Key>,
    session: u64,
    seen: SeenWindow,
    /// What was dropped, by cause.
    pub faults: FaultCounters,
}

impl ReplyFilter {
    /// A filter for the session `session`, sealed with `key`.
    pub fn new(session: u64, key: Option<Key>) -> Self {
        Self { key, session, seen: SeenWindow::default(), faults: FaultCounters::default() }
    }

    /// The sample in `bytes` if it answers command `seq` of this session; otherwise `None`,
    /// counted (malformed, unauthenticated, foreign, duplicated, out of order, late).
    pub fn take(&mut self, bytes: &[u8], seq: u32) -> Option<Sample> {
        let msg = match Message::decode(bytes, self.key.as_ref()) {
            Ok(m) => m,
            Err(e) => {
                count(&mut self.faults, &e, self.key.is_some());
                return None;
            }
        };
        let (Payload::Sample(sample), true) = (msg.payload, msg.session == self.session) else {
            self.faults.foreign += 1;
            return None;
        };
        let ahead = distance(msg.seq, seq);
        if ahead > 0 {
            // A sample for a command not sent yet: not this session's rig.
            self.faults.foreign += 1;
            return None;
        }
        match self.seen.mark(msg.seq) {
            Mark::Duplicate => {
                self.faults.duplicated += 1;
                return None;
            }
            Mark::Stale => {
                self.faults.out_of_order += 1;
                self.faults.late += 1;
                return None;
            }
            Mark::Fresh { out_of_order } => self.faults.out_of_order += u64::from(out_of_order),
        }
        if ahead < 0 {
            self.faults.late += 1;
            return None;
        }
        Some(sample)
    }
}

/// A rig reached over UDP, in an open session.
///
/// Until the rig's first Sample arrives the session may be only half-open at the rig, and a
/// half-open session expires [`HALF_OPEN_TIMEOUT`](super::HALF_OPEN_TIMEOUT) after its Accept or is replaced by a newer Hello
/// (`docs/rig-protocol.md`, step 4): a host late with its first Command, or whose first Command
/// was lost, would get no Sample for the rest of the run. So until then, every tick whose Sample
/// is lost resends the Hello (its nonce, the next Command's sequence number). The rig answers
/// the same Accept while the session is half-open, or a new one, whose id the Commands carry
/// from then on.
pub struct UdpRig {
    socket: UdpSocket,
    filter: ReplyFilter,
    limits: RigLimits,
    next_seq: u32,
    buf: [u8; 256],
    hello: Hello,
    /// A Sample of this session arrived: the rig established it.
    confirmed: bool,
}

impl std::fmt::Debug for UdpRig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("UdpRig").field("session", &format_args!("{:016x}", self.filter.session)).finish()
    }
}

impl UdpRig {
    /// Opens a session with the rig at `addr` (`HOST:PORT`): a hello, resent until the rig's
    /// Accept arrives or the handshake times out. The first command's sequence number is 0.
    pub fn connect(addr: &str, opts: &LinkOptions) -> Result<Self, HilError> {
        let target: SocketAddr = addr.parse().map_err(|_| {
            HilError::option(HilOption::RigAddress, format!("\"{addr}\" is not a HOST:PORT socket address"))
        })?;
        let bind = if target.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" };
        let socket = UdpSocket::bind(bind)?;
        socket.connect(target)?;
        let key = opts.key.clone();
        let nonce: u64 = rand::rng().random();
        let hello = Hello { nonce, rate_hz: opts.rate_hz, quantity: opts.quantity };
        let mut out = [0u8; MAX_LEN];
        let n = hello_message(hello, 0).encode(key.as_ref(), &mut out);
        let mut buf = [0u8; 256];
        let every = opts.handshake_timeout / opts.hellos.max(1);
        let deadline = Instant::now() + opts.handshake_timeout;
        let mut faults = FaultCounters::default();
        while Instant::now() < deadline {
            if let Err(e) = socket.send(&out[..n]) {
                if !nothing_to_read(&e) {
                    return Err(e.into());
                }
            }
            let resend = (Instant::now() + every).min(deadline);
            while let Some(left) = resend.checked_duration_since(Instant::now()).filter(|d| !d.is_zero()) {
                socket.set_read_timeout(Some(left))?;
                let len = match socket.recv(&mut buf) {
                    Ok(len) => len,
                    Err(e) if nothing_to_read(&e) => break,
                    Err(e) => return Err(e.into()),
                };
                let msg = Message::decode(&buf[..len], key.as_ref());
                if let Some((session, limits)) = msg.as_ref().ok().and_then(|m| accept_of(m, nonce)) {
                    let mut filter = ReplyFilter::new(session, key);
                    filter.faults = faults;
                    return Ok(Self { socket, filter, limits, next_seq: 0, buf, hello, confirmed: false });
                }
                match msg {
                    Ok(Message { payload: Payload::Reject(r), .. }) if r.nonce == nonce => {
                        let why = match r.reason {
                            RejectReason::Busy => "serves another session (until it sends Stop or times out)",
                            RejectReason::Quantity => "has a damper taking another command quantity",
                            RejectReason::Rate => "runs at another rate",
                        };
                        return Err(HilError::option(
                            HilOption::RigAddress,
                            format!("{addr}: the rig {why}"),
                        ));
                    }
                    Ok(_) => faults.foreign += 1,
                    Err(e) => count(&mut faults, &e, key.is_some()),
                }
            }
        }
        Err(HilError::option(
            HilOption::RigAddress,
            format!(
                "{addr}: no rig accepted a session ({} hellos over {:.1} s; is `ridelab rig --listen {addr}` running, with the same key?)",
                opts.hellos,
                opts.handshake_timeout.as_secs_f64()
            ),
        ))
    }

    /// The session id the rig gave.
    pub fn session(&self) -> u64 {
        self.filter.session
    }

    /// Seals `m` under the link's key and sends it. A rig that went away (ICMP refused) shows
    /// as lost samples and the watchdog, not as an abort.
    fn send_message(&self, m: &Message) -> Result<(), HilError> {
        let mut buf = [0u8; MAX_LEN];
        let n = m.encode(self.filter.key.as_ref(), &mut buf);
        match self.socket.send(&buf[..n]) {
            Ok(_) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => Ok(()),
            Err(e) => Err(e.into()),
        }
    }

    /// Whether the datagram in `buf[..len]` is the rig's Accept of this host's Hello, and if
    /// so whether it opened a new session, whose id then replaces the old one (the old session
    /// expired or was replaced).
    fn adopt_accept(&mut self, len: usize) -> Option<bool> {
        let msg = Message::decode(&self.buf[..len], self.filter.key.as_ref()).ok()?;
        let (session, limits) = accept_of(&msg, self.hello.nonce)?;
        let new = session != self.filter.session;
        if new {
            let faults = self.filter.faults;
            self.filter = ReplyFilter::new(session, self.filter.key.clone());
            self.filter.faults = faults;
        }
        self.limits = limits;
        Some(new)
    }
}

/// The Hello `hello` for a session whose first Command will be `seq`.
fn hello_message(hello: Hello, seq: u32) -> Message {
    Message { session: 0, seq, timestamp_us: 0, payload: Payload::Hello(hello) }
}

/// The session id and rig limits of `m` if it is an Accept of the Hello with `nonce`.
fn accept_of(m: &Message, nonce: u64) -> Option<(u64, RigLimits)> {
    match m {
        Message { session, payload: Payload::Accept(a), .. } if a.nonce == nonce && *session != 0 => {
            Some((*session, a.limits))
        }
        _ => None,
    }
}

/// Counts a datagram that failed to decode: as unauthenticated when it failed the key.
fn count(f: &mut FaultCounters, e: &ProtocolError, keyed: bool) {
    if e.is_unauthenticated(keyed) {
        f.unauthenticated += 1;
    } else {
        f.malformed += 1;
    }
}

impl Rig for UdpRig {
    fn send(&mut self, seq: u32, timestamp_us: u64, cmd: &Command) -> Result<(), HilError> {
        self.next_seq = seq.wrapping_add(1);
        self.send_message(&Message {
            session: self.filter.session,
            seq,
            timestamp_us,
            payload: Payload::Command(*cmd),
        })
    }

    fn receive(&mut self, seq: u32, timeout: Duration) -> Result<Option<Sample>, HilError> {
        let deadline = Instant::now() + timeout;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                self.socket.set_nonblocking(true)?;
            } else {
                self.socket.set_nonblocking(false)?;
                self.socket.set_read_timeout(Some(left))?;
            }
            let n = match self.socket.recv(&mut self.buf) {
                Ok(n) => n,
                Err(e) if nothing_to_read(&e) => {
                    if left.is_zero() || Instant::now() >= deadline {
                        self.filter.faults.lost += 1;
                        if !self.confirmed {
                            // For the Commands from the next one on (see [`UdpRig`]). A full send
                            // buffer drops it as the network would; the next lost Sample resends it.
                            match self.send_message(&hello_message(self.hello, self.next_seq)) {
                                Err(HilError::Io(e)) if nothing_to_read(&e) => {}
                                sent => sent?,
                            }
                        }
                        return Ok(None);
                    }
                    continue;
                }
                Err(e) => return Err(e.into()),
            };
            if !self.confirmed {
                match self.adopt_accept(n) {
                    // The awaited Command went under the old id: no Sample comes for it, and the
                    // next Command, under the new id, must come before the new session expires.
                    Some(true) => {
                        self.filter.faults.lost += 1;
                        return Ok(None);
                    }
                    Some(false) => continue,
                    None => {}
                }
            }
            if let Some(sample) = self.filter.take(&self.buf[..n], seq) {
                self.confirmed = true;
                return Ok(Some(sample));
            }
        }
    }

    fn faults(&self) -> FaultCounters {
        self.filter.faults
    }

    fn limits(&self) -> RigLimits {
        self.limits
    }

    fn stop(&mut self) {
        let stop = Message {
            session: self.filter.session,
            seq: self.next_seq,
            timestamp_us: 0,
            payload: Payload::Stop,
        };
        let _ = self.send_message(&stop);
    }
}
