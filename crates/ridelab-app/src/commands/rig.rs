//! `rig`: the rig emulator, a simulated seat serving the rig protocol (docs/rig-protocol.md).

use crate::error::{Error, Result};
use crate::input::{Input, Prepared};
use crate::params::{
    RIG_CORRUPT, RIG_DELAY, RIG_DROP, RIG_DUPLICATE, RIG_RATE, RIG_SESSIONS, RIG_SESSION_TIMEOUT,
};
use ridelab_hil::hil;
use ridelab_hil::protocol::Key;
use ridelab_hil::rig::{SimRig, SimRigConfig};
use ridelab_hil::udp::{serve, Injection, ServeEvent, ServeOptions, ServeStats};
use std::net::UdpSocket;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// The longest injected answer delay, ms.
pub const MAX_DELAY_MS: f64 = 1000.0;
/// The longest session timeout, s.
pub const MAX_SESSION_TIMEOUT_S: f64 = 3600.0;

/// The emulator's options: its rate, its faults and its sessions.
#[derive(Clone)]
pub struct RigEmulator {
    /// The rig's sample rate, Hz.
    pub rate_hz: f64,
    /// No servo lag and no sensor noise.
    pub ideal: bool,
    /// The probability of dropping an answer.
    pub drop: f64,
    /// The delay of every answer, ms.
    pub delay_ms: f64,
    /// The probability of answering twice.
    pub duplicate: f64,
    /// The probability of corrupting an answer.
    pub corrupt: f64,
    /// The seed of the faults.
    pub seed: u64,
    /// Stop after this many sessions.
    pub sessions: Option<u64>,
    /// A session ends after this long without a datagram, s.
    pub session_timeout_s: f64,
    /// The shared key that seals the datagrams, if any.
    pub key: Option<Key>,
}

/// The emulator checked and its seat built, ready to serve.
pub struct Emulator {
    prepared: Prepared,
    cfg: SimRigConfig,
    period_s: f64,
    opts: ServeOptions,
}

impl RigEmulator {
    /// Checks the options (named for `input`'s caller) and builds the seat once, so that a rig that
    /// cannot be built is an error now, not at the first hello.
    pub fn prepare(&self, input: &Input) -> Result<Emulator> {
        let caller = input.caller();
        for (arg, p) in
            [(&RIG_DROP, self.drop), (&RIG_DUPLICATE, self.duplicate), (&RIG_CORRUPT, self.corrupt)]
        {
            if !(0.0..=1.0).contains(&p) {
                return Err(Error::Input(format!(
                    "{} must be a probability in [0, 1], got {p}",
                    arg.name(caller)
                )));
            }
        }
        if !(self.delay_ms.is_finite() && (0.0..=MAX_DELAY_MS).contains(&self.delay_ms)) {
            let name = RIG_DELAY.name(caller);
            return Err(Error::Input(format!(
                "{name} must be 0 to {MAX_DELAY_MS} ms, got {:?}",
                self.delay_ms
            )));
        }
        if !(self.rate_hz.is_finite() && self.rate_hz > 0.0 && self.rate_hz <= hil::MAX_RATE_HZ) {
            let name = RIG_RATE.name(caller);
            return Err(Error::Input(format!(
                "{name} must be > 0 and at most {} Hz, got {:?}",
                hil::MAX_RATE_HZ,
                self.rate_hz
            )));
        }
        let t = self.session_timeout_s;
        if !(t.is_finite() && t > 0.0 && t <= MAX_SESSION_TIMEOUT_S) {
            let name = RIG_SESSION_TIMEOUT.name(caller);
            return Err(Error::Input(format!(
                "{name} must be > 0 and at most {MAX_SESSION_TIMEOUT_S} s, got {t:?}"
            )));
        }
        if self.sessions == Some(0) {
            return Err(Error::Input(format!("{} must be at least 1, got 0", RIG_SESSIONS.name(caller))));
        }
        let prepared = input.prepare(|_| {})?;
        let cfg = if self.ideal { SimRigConfig::ideal() } else { SimRigConfig::default() };
        let period_s = 1.0 / self.rate_hz;
        ridelab::with_seat!(prepared.system, |seat| SimRig::new(cfg, seat, period_s).map(|_| ()))
            .map_err(|e| Error::Input(e.to_string()))?;
        let opts = ServeOptions {
            inject: Injection {
                drop: self.drop,
                delay: Duration::from_secs_f64(self.delay_ms / 1000.0),
                duplicate: self.duplicate,
                corrupt: self.corrupt,
                seed: self.seed,
            },
            key: self.key.clone(),
            session_timeout: Duration::from_secs_f64(t),
            sessions: self.sessions,
            ..Default::default()
        };
        Ok(Emulator { prepared, cfg, period_s, opts })
    }
}

impl Emulator {
    /// Whether the datagrams are sealed with a key.
    pub fn keyed(&self) -> bool {
        self.opts.key.is_some()
    }

    /// Serves `socket` until `stop`, or the sessions asked for; each session opened or closed is
    /// told to `on_event`.
    pub fn serve(
        &self,
        socket: &UdpSocket,
        stop: &AtomicBool,
        on_event: &mut dyn FnMut(ServeEvent),
    ) -> Result<ServeStats> {
        let (cfg, period) = (self.cfg, self.period_s);
        ridelab::with_seat!(self.prepared.system, |seat| {
            let mut new_rig = || SimRig::new(cfg, seat, period);
            serve(socket, &mut new_rig, &self.opts, stop, on_event)
        })
        .map_err(|e| Error::Input(e.to_string()))
    }
}
