//! `ridelab rig`: the rig emulator, a stand-in for a real rig's firmware.

use crate::common::ScenarioArgs;
use crate::rig_link::{interrupt_flag, KeyArgs};
use anyhow::{Context, Result};
use ridelab_app::commands::rig::RigEmulator;
use ridelab_hil::udp::ServeEvent;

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

pub fn run_rig(args: RigArgs) -> Result<()> {
    let emulator = RigEmulator {
        rate_hz: args.rate,
        ideal: args.ideal,
        drop: args.drop,
        delay_ms: args.delay_ms,
        duplicate: args.duplicate,
        corrupt: args.corrupt,
        seed: args.seed,
        sessions: args.sessions,
        session_timeout_s: args.session_timeout,
        key: args.key.load()?,
    }
    .prepare(&args.scenario.input()?)?;
    let socket = std::net::UdpSocket::bind(&args.listen)
        .with_context(|| format!("cannot listen on {}", args.listen))?;
    eprintln!(
        "ridelab rig: listening on {} ({})",
        socket.local_addr()?,
        if emulator.keyed() { "datagrams sealed with the shared key" } else { "no key: CRC-32 only" }
    );
    let stop = interrupt_flag();
    let mut on_event = |e| match e {
        ServeEvent::Opened { peer, session } => {
            eprintln!("ridelab rig: session {session:016x} opened by {peer}")
        }
        ServeEvent::Closed { peer, commands, timed_out } => eprintln!(
            "ridelab rig: session of {peer} {} after {commands} commands",
            if timed_out { "timed out" } else { "stopped" }
        ),
    };
    let stats = emulator.serve(&socket, &stop, &mut on_event)?;
    eprintln!(
        "ridelab rig: {} sessions ({} timed out), {} commands ({} refused), {} answers dropped; rejected: \
         {} malformed, {} unauthenticated, {} foreign, {} replayed, {} out of window, {} hellos while busy; \
         half-open sessions: {} replaced, {} expired",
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
        stats.busy,
        stats.replaced,
        stats.half_open_expired
    );
    Ok(())
}
