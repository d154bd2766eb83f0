//! `ridelab rig`: the rig emulator, a stand-in for a real rig's firmware.

use crate::common::ScenarioArgs;
use crate::rig_link::{interrupt_flag, KeyArgs};
use anyhow::{bail, Context, Result};
use ridelab_hil::hil;
use ridelab_hil::rig::{SimRig, SimRigConfig};
use ridelab_hil::udp::{serve, Injection, ServeEvent, ServeOptions};
use std::time::Duration;

/// Serve the rig protocol with a simulated rig: a stand-in for a real rig's firmware.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Serves one host at a time: a hello opens a session (a random id that every later datagram must \
carry, from the host's address); commands are answered with one sample after stepping a fresh simulated seat one \
period; the session ends on the host's Stop or after --session-timeout of silence, and the next hello is served. \
Datagrams of no open session, replays, commands beyond the window and (with a key) datagrams failing the key are \
counted by cause and dropped; commands outside the rig's travel, velocity or damper limits are answered with a \
fault status and not applied. Stops after --sessions sessions, or on Ctrl-C, SIGTERM, SIGHUP.\n\nExamples:\n  \
ridelab rig --listen 127.0.0.1:9000 --drop 0.01 --delay-ms 2\n  \
RIDELAB_RIG_KEY=$(cat lab.key) ridelab rig --listen 0.0.0.0:9000 --sessions 1"
)]
pub struct RigArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Address to listen on, HOST:PORT.
    #[arg(long, value_name = "ADDR")]
    listen: String,
    /// The loop rate the commands come at, Hz (one period of physics per command).
    #[arg(long, default_value_t = 1000.0, allow_hyphen_values = true)]
    rate: f64,
    /// No servo lag, no sensor noise.
    #[arg(long)]
    ideal: bool,
    /// Probability of dropping an answer.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    drop: f64,
    /// Delay of every answer, ms.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    delay_ms: f64,
    /// Probability of answering twice.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    duplicate: f64,
    /// Probability of corrupting an answer.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    corrupt: f64,
    /// Seed of the injected faults.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Serve this many sessions, then exit (default: until stopped).
    #[arg(long, value_name = "N")]
    sessions: Option<u64>,
    /// A session silent this long is over and the rig free for the next host, s.
    #[arg(long, default_value_t = 2.0, value_name = "S", allow_hyphen_values = true)]
    session_timeout: f64,
    #[command(flatten)]
    key: KeyArgs,
}

/// The longest injected answer delay, ms.
const MAX_DELAY_MS: f64 = 1000.0;
/// The longest session timeout, s.
const MAX_SESSION_TIMEOUT_S: f64 = 3600.0;

pub fn run_rig(args: RigArgs) -> Result<()> {
    let scenario = args.scenario.load()?;
    for (k, p) in [("--drop", args.drop), ("--duplicate", args.duplicate), ("--corrupt", args.corrupt)] {
        if !(0.0..=1.0).contains(&p) {
            bail!("{k} must be a probability in [0, 1], got {p}");
        }
    }
    if !(args.delay_ms.is_finite() && (0.0..=MAX_DELAY_MS).contains(&args.delay_ms)) {
        bail!("--delay-ms must be 0 to {MAX_DELAY_MS} ms, got {:?}", args.delay_ms);
    }
    if !(args.rate.is_finite() && args.rate > 0.0 && args.rate <= hil::MAX_RATE_HZ) {
        bail!("--rate must be > 0 and at most {} Hz, got {:?}", hil::MAX_RATE_HZ, args.rate);
    }
    if !(args.session_timeout.is_finite()
        && args.session_timeout > 0.0
        && args.session_timeout <= MAX_SESSION_TIMEOUT_S)
    {
        bail!(
            "--session-timeout must be > 0 and at most {MAX_SESSION_TIMEOUT_S} s, got {:?}",
            args.session_timeout
        );
    }
    if args.sessions == Some(0) {
        bail!("--sessions must be at least 1, got 0");
    }
    let key = args.key.load()?;
    let cfg = if args.ideal { SimRigConfig::ideal() } else { SimRigConfig::default() };
    let system = crate::common::built(&scenario)?;
    let period = 1.0 / args.rate;
    // Checked before listening: a rig that cannot be built is an error now, not at the first hello.
    ridelab::with_seat!(system, |seat| SimRig::new(cfg, seat, period).map(|_| ()))?;
    let socket = std::net::UdpSocket::bind(&args.listen)
        .with_context(|| format!("cannot listen on {}", args.listen))?;
    eprintln!(
        "ridelab rig: listening on {} ({})",
        socket.local_addr()?,
        if key.is_some() { "datagrams sealed with the shared key" } else { "no key: CRC-32 only" }
    );
    let stop = interrupt_flag();
    let opts = ServeOptions {
        inject: Injection {
            drop: args.drop,
            delay: Duration::from_secs_f64(args.delay_ms / 1000.0),
            duplicate: args.duplicate,
            corrupt: args.corrupt,
            seed: args.seed,
        },
        key,
        session_timeout: Duration::from_secs_f64(args.session_timeout),
        sessions: args.sessions,
        ..Default::default()
    };
    let mut on_event = |e| match e {
        ServeEvent::Opened { peer, session } => {
            eprintln!("ridelab rig: session {session:016x} opened by {peer}")
        }
        ServeEvent::Closed { peer, commands, timed_out } => eprintln!(
            "ridelab rig: session of {peer} {} after {commands} commands",
            if timed_out { "timed out" } else { "stopped" }
        ),
    };
    let stats = ridelab::with_seat!(system, |seat| {
        let mut new_rig = || SimRig::new(cfg, seat, period);
        serve(&socket, &mut new_rig, &opts, &stop, &mut on_event)
    })?;
    eprintln!(
        "ridelab rig: {} sessions ({} timed out), {} commands ({} refused), {} answers dropped; rejected: \
         {} malformed, {} unauthenticated, {} foreign, {} replayed, {} out of window, {} hellos while busy",
        stats.sessions,
        stats.timed_out,
        stats.commands,
        stats.refused,
        stats.dropped,
        stats.malformed,
        stats.unauthenticated,
        stats.foreign,
        stats.replayed,
        stats.out_of_window,
        stats.busy
    );
    Ok(())
}
