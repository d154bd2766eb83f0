//! The rig over UDP: the client the loop uses, and the emulator server (`ridelab rig`).

use crate::error::{HilError, HilOption};
use crate::protocol::{Command, Message, Payload, Sample, MAX_LEN};
use crate::rig::{FaultCounters, Rig, SimRig};
use rand::{RngExt, SeedableRng};
use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A receive that found nothing to read: a timeout, or a peer that went away (ICMP port
/// unreachable shows as a refused or reset connection on the next receive).
fn nothing_to_read(e: &std::io::Error) -> bool {
    use std::io::ErrorKind::*;
    matches!(e.kind(), WouldBlock | TimedOut | ConnectionReset | ConnectionRefused)
}

/// A rig reached over UDP.
pub struct UdpRig {
    socket: UdpSocket,
    faults: FaultCounters,
    /// Highest sequence number received, and a window of the 64 below it.
    highest: Option<u32>,
    seen: u64,
    buf: [u8; 256],
}

impl UdpRig {
    /// Connects to the rig at `addr` (`HOST:PORT`).
    pub fn connect(addr: &str) -> Result<Self, HilError> {
        let target: SocketAddr = addr.parse().map_err(|_| {
            HilError::option(HilOption::RigAddress, format!("\"{addr}\" is not a HOST:PORT socket address"))
        })?;
        let bind = if target.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" };
        let socket = UdpSocket::bind(bind)?;
        socket.connect(target)?;
        Ok(Self { socket, faults: FaultCounters::default(), highest: None, seen: 0, buf: [0; 256] })
    }

    /// Records `seq`; returns false for a duplicate.
    fn mark(&mut self, seq: u32) -> bool {
        match self.highest {
            None => {
                self.highest = Some(seq);
                self.seen = 1;
                true
            }
            Some(h) if seq > h => {
                let shift = seq - h;
                self.seen = if shift >= 64 { 0 } else { self.seen << shift };
                self.seen |= 1;
                self.highest = Some(seq);
                true
            }
            Some(h) => {
                let back = h - seq;
                if back >= 64 {
                    return true;
                }
                let bit = 1u64 << back;
                let fresh = self.seen & bit == 0;
                self.seen |= bit;
                fresh
            }
        }
    }
}

impl Rig for UdpRig {
    fn send(&mut self, seq: u32, timestamp_us: u64, cmd: &Command) -> Result<(), HilError> {
        let mut buf = [0u8; MAX_LEN];
        let n = Message { seq, timestamp_us, payload: Payload::Command(*cmd) }.encode(&mut buf);
        match self.socket.send(&buf[..n]) {
            Ok(_) => Ok(()),
            // A rig that went away shows as lost samples and the watchdog, not as an abort.
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => Ok(()),
            Err(e) => Err(e.into()),
        }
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
                        self.faults.lost += 1;
                        return Ok(None);
                    }
                    continue;
                }
                Err(e) => return Err(e.into()),
            };
            let msg = match Message::decode(&self.buf[..n]) {
                Ok(m) => m,
                Err(_) => {
                    self.faults.malformed += 1;
                    continue;
                }
            };
            let Payload::Sample(sample) = msg.payload else {
                self.faults.malformed += 1;
                continue;
            };
            let highest_before = self.highest;
            if !self.mark(msg.seq) {
                self.faults.duplicated += 1;
                continue;
            }
            if highest_before.is_some_and(|h| msg.seq < h) {
                self.faults.out_of_order += 1;
            }
            if msg.seq < seq {
                self.faults.late += 1;
                continue;
            }
            if msg.seq == seq {
                return Ok(Some(sample));
            }
        }
    }

    fn faults(&self) -> FaultCounters {
        self.faults
    }

    fn stop(&mut self) {
        let mut buf = [0u8; MAX_LEN];
        let n = Message { seq: u32::MAX, timestamp_us: 0, payload: Payload::Stop }.encode(&mut buf);
        let _ = self.socket.send(&buf[..n]);
    }
}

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

/// What the emulator saw.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ServeStats {
    /// Commands answered.
    pub commands: u64,
    /// Datagrams that failed to decode.
    pub malformed: u64,
    /// Answers dropped by the injection.
    pub dropped: u64,
}

/// Serves the protocol on `socket` with the simulated rig until a Stop message or `stop` is set.
pub fn serve<D: ridelab::damper::Damper, O: ridelab::occupant::Occupant>(
    socket: &UdpSocket,
    mut rig: SimRig<D, O>,
    inject: Injection,
    stop: &AtomicBool,
) -> Result<ServeStats, HilError> {
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(inject.seed);
    let mut stats = ServeStats::default();
    let mut queue: Vec<(Instant, Vec<u8>, SocketAddr)> = Vec::new();
    let mut buf = [0u8; 256];
    socket.set_read_timeout(Some(Duration::from_millis(1)))?;
    while !stop.load(Ordering::Relaxed) {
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
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(x) => x,
            Err(e) if nothing_to_read(&e) => continue,
            Err(e) => return Err(e.into()),
        };
        let msg = match Message::decode(&buf[..n]) {
            Ok(m) => m,
            Err(_) => {
                stats.malformed += 1;
                continue;
            }
        };
        let cmd = match msg.payload {
            Payload::Command(c) => c,
            Payload::Stop => break,
            Payload::Sample(_) => {
                stats.malformed += 1;
                continue;
            }
        };
        stats.commands += 1;
        let sample = rig.advance(&cmd);
        if rng.random_range(0.0..1.0) < inject.drop {
            stats.dropped += 1;
            continue;
        }
        let mut out = [0u8; MAX_LEN];
        let len = Message { seq: msg.seq, timestamp_us: msg.timestamp_us, payload: Payload::Sample(sample) }
            .encode(&mut out);
        let mut bytes = out[..len].to_vec();
        if rng.random_range(0.0..1.0) < inject.corrupt {
            let k = rng.random_range(0..len);
            bytes[k] ^= 0x5a;
        }
        let copies = if rng.random_range(0.0..1.0) < inject.duplicate { 2 } else { 1 };
        for _ in 0..copies {
            if inject.delay.is_zero() {
                let _ = socket.send_to(&bytes, from);
            } else {
                queue.push((Instant::now() + inject.delay, bytes.clone(), from));
            }
        }
    }
    Ok(stats)
}
