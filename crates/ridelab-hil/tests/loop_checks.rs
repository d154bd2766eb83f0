//! The loop end to end: against `ridelab ride`, with the estimator, over UDP to the emulator,
//! with injected faults.

use ridelab::control::ControllerKind;
use ridelab::ride::{self, RideConfig};
use ridelab::System;
use ridelab_hil::hil::{self, HilOptions, HilReport, StateSource};
use ridelab_hil::protocol::{status, Command, Key, Message, Payload, Quantity, Sample, MAX_LEN};
use ridelab_hil::rig::FaultCounters;
use ridelab_hil::rig::{Rig, SimRig, SimRigConfig};
use ridelab_hil::udp::{serve, Injection, LinkOptions, ServeOptions, ServeStats, UdpRig};
use ridelab_hil::HilError;
use std::net::UdpSocket;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

/// The paper's system on the paved road for `duration` s.
struct Scenario {
    system: System,
    ride: RideConfig,
}

fn scenario(duration: f64) -> Scenario {
    Scenario {
        system: System::default(),
        ride: RideConfig { road: "paved".into(), duration_s: duration, ..Default::default() },
    }
}

fn sim_rig(s: &Scenario, cfg: SimRigConfig) -> SimRig {
    SimRig::new(cfg, s.system.er_seat(), 1e-3).unwrap()
}

fn run_loop<R: Rig>(
    s: &Scenario,
    kind: ControllerKind,
    rig: &mut R,
    opts: &HilOptions,
) -> (HilReport, Option<HilError>) {
    let c = s.system.controller(kind).unwrap();
    hil::run(&s.system, &s.ride, c, rig, opts, &AtomicBool::new(false), &mut |_| {}).unwrap()
}

fn afap() -> HilOptions {
    HilOptions { as_fast_as_possible: true, ..Default::default() }
}

/// The scalar ride of the built-in `kind` on the scenario's road: the truth a rig's loop is held to.
fn ride_of(s: &Scenario, kind: ControllerKind) -> ride::RideSummary {
    let (spec, road) = ride::RideRoad::plan(&s.system, &s.ride, None).unwrap();
    ride::run(&s.system, &s.ride, s.system.controller(kind).unwrap(), &spec, &road).unwrap().summary
}

#[test]
fn ideal_rig_with_the_true_state_gives_the_ride_results() {
    let s = scenario(20.0);
    for kind in [ControllerKind::Passive, ControllerKind::Smc, ControllerKind::Skyhook] {
        let mut rig = sim_rig(&s, SimRigConfig::ideal());
        let opts = HilOptions { state: StateSource::Truth, ..afap() };
        let (rep, err) = run_loop(&s, kind, &mut rig, &opts);
        assert!(err.is_none() && !rep.failsafe);
        let h = rep.ride.unwrap();
        let r = ride_of(&s, kind);
        for (name, a, b) in [
            ("a_w", h.cushion.aw_m_s2, r.cushion.aw_m_s2),
            ("rms", h.cushion.rms_m_s2, r.cushion.rms_m_s2),
            ("vdv", h.cushion.vdv_m_s175, r.cushion.vdv_m_s175),
            ("floor", h.floor.aw_m_s2, r.floor.aw_m_s2),
            ("travel", h.travel.rms_m, r.travel.rms_m),
        ] {
            // Second order in the period (the rig extrapolates the floor over each period): 1e-4 at 1 kHz.
            assert!((a / b - 1.0).abs() < 5e-4, "{kind} {name}: loop {a} vs ride {b}");
        }
    }
}

#[test]
fn the_mr_seat_in_the_loop_gives_its_ride_and_a_rig_of_another_quantity_is_refused() {
    let mut mr = ridelab::scenario::Scenario::default();
    mr.damper.model = ridelab::damper::DamperModel::MrSpencer;
    let s = Scenario { system: mr.system().unwrap(), ..scenario(10.0) };
    let spencer = ridelab::damper::SpencerDamper::new(&mr.damper.mr_spencer);
    let mut rig = SimRig::new(SimRigConfig::ideal(), s.system.seat_with(spencer), 1e-3).unwrap();
    let opts = HilOptions { state: StateSource::Truth, ..afap() };
    let (rep, err) = run_loop(&s, ControllerKind::Skyhook, &mut rig, &opts);
    assert!(err.is_none() && !rep.failsafe);
    let (h, r) = (rep.ride.unwrap(), ride_of(&s, ControllerKind::Skyhook));
    assert!(
        (h.cushion.aw_m_s2 / r.cushion.aw_m_s2 - 1.0).abs() < 5e-4,
        "{} vs {}",
        h.cushion.aw_m_s2,
        r.cushion.aw_m_s2
    );
    assert_eq!(r.command.signal.unit, "V");
    // The paper's host against the MR rig: the quantities differ.
    let er = scenario(1.0);
    let c = er.system.controller(ControllerKind::Smc).unwrap();
    let e = hil::run(&er.system, &er.ride, c, &mut rig, &afap(), &AtomicBool::new(false), &mut |_| {})
        .unwrap_err();
    assert!(e.to_string().contains("the damper's command is in kV/mm but the rig's damper takes V"), "{e}");
}

#[test]
fn the_estimator_tracks_the_seat_from_lvdt_and_accelerometer() {
    let s = scenario(20.0);
    let mut rig = sim_rig(&s, SimRigConfig::default());
    let (rep, _) = run_loop(&s, ControllerKind::Smc, &mut rig, &afap());
    let err = rep.estimation_error_rms.unwrap();
    // The paved road moves the seat by centimetres at ~0.1 m/s: errors well below that.
    assert!(err[0] < 1e-3 && err[1] < 2e-3, "position errors {err:?}");
    assert!(err[2] < 0.02 && err[3] < 0.03, "velocity errors {err:?}");
    let with_est = rep.ride.unwrap().cushion.aw_m_s2;
    let truth = ride_of(&s, ControllerKind::Smc).cushion.aw_m_s2;
    assert!((with_est / truth - 1.0).abs() < 0.1, "{with_est} vs {truth}");
}

type Emulator = (String, Arc<AtomicBool>, std::thread::JoinHandle<ServeStats>);

fn emulator_with(s: &Scenario, opts: ServeOptions) -> Emulator {
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    let addr = socket.local_addr().unwrap().to_string();
    let stop = Arc::new(AtomicBool::new(false));
    let system = s.system.clone();
    let flag = stop.clone();
    let h = std::thread::spawn(move || {
        let mut new_rig = || SimRig::new(SimRigConfig::ideal(), system.er_seat(), 1e-3);
        serve(&socket, &mut new_rig, &opts, &flag, &mut |_| {}).unwrap()
    });
    (addr, stop, h)
}

fn emulator(s: &Scenario, inject: Injection) -> Emulator {
    emulator_with(s, ServeOptions { inject, ..Default::default() })
}

fn connect(addr: &str) -> UdpRig {
    UdpRig::connect(addr, &LinkOptions::default()).unwrap()
}

fn finish(stop: &AtomicBool, h: std::thread::JoinHandle<ServeStats>) -> ServeStats {
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    h.join().unwrap()
}

#[test]
fn loopback_udp_run_equals_the_in_process_rig() {
    let s = scenario(5.0);
    let (addr, stop, h) = emulator(&s, Injection::default());
    let mut udp = connect(&addr);
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &afap());
    finish(&stop, h);
    assert!(err.is_none(), "{err:?}");
    assert_eq!(rep.faults.lost + rep.faults.malformed + rep.faults.late, 0);
    let mut local = sim_rig(&s, SimRigConfig::ideal());
    let (lrep, _) = run_loop(&s, ControllerKind::Smc, &mut local, &afap());
    assert_eq!(rep.ride.unwrap().cushion.aw_m_s2, lrep.ride.unwrap().cushion.aw_m_s2);
}

#[test]
fn injected_loss_delay_duplicates_and_corruption_are_counted() {
    let mut s = scenario(2.0);
    s.ride.warmup_s = 0.0;
    let inject = Injection { drop: 0.05, duplicate: 0.05, corrupt: 0.05, delay: Duration::ZERO, seed: 3 };
    let (addr, stop, h) = emulator(&s, inject);
    let mut udp = connect(&addr);
    let opts = HilOptions { reply_timeout: Duration::from_millis(5), ..afap() };
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &opts);
    finish(&stop, h);
    assert!(err.is_none(), "{err:?}");
    let f = rep.faults;
    let ticks = rep.ticks as f64;
    // 5 % each of 2000 ticks: about a hundred each, counted as lost (dropped or corrupted), malformed, duplicated.
    assert!(f.lost as f64 > 0.05 * ticks && (f.lost as f64) < 0.2 * ticks, "{f:?}");
    assert!(f.malformed as f64 > 0.02 * ticks, "{f:?}");
    assert!(f.duplicated as f64 > 0.02 * ticks, "{f:?}");

    // A delay longer than the reply timeout: every sample is late, the watchdog fires.
    let inject = Injection { delay: Duration::from_millis(30), ..Default::default() };
    let (addr, stop, h) = emulator(&s, inject);
    let mut udp = connect(&addr);
    let opts =
        HilOptions { reply_timeout: Duration::from_millis(10), watchdog_periods: 5, ramp_s: 0.01, ..afap() };
    // (30 ms delay against a 10 ms wait: the samples of earlier ticks arrive while later ones wait.)
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &opts);
    finish(&stop, h);
    assert!(rep.failsafe && matches!(err, Some(HilError::Watchdog { .. })), "{err:?}");
    assert!(rep.faults.lost >= 5);
    assert!(rep.faults.late >= 1, "{:?}", rep.faults);
}

#[test]
fn real_time_loop_runs_at_its_rate_and_reports_timing() {
    let s = scenario(1.0);
    let mut rig = sim_rig(&s, SimRigConfig::default());
    let mut sc = scenario(1.0);
    sc.ride.warmup_s = 0.0;
    let started = std::time::Instant::now();
    let (rep, err) = run_loop(&sc, ControllerKind::Smc, &mut rig, &HilOptions::default());
    assert!(err.is_none());
    assert_eq!(rep.ticks, 1000);
    // 1000 ticks at 1 kHz take (at least) a second of wall time: the loop waited for its deadlines.
    assert!(started.elapsed() >= std::time::Duration::from_millis(999), "{:?}", started.elapsed());
    assert!(rep.timing.real_time && rep.timing.period_jitter_us.max >= 0.0);
    assert!(rep.timing.compute_us.p50 < 1000.0, "a tick's work fits its period: {:?}", rep.timing.compute_us);
}

/// A raw socket speaking the protocol by hand: a stranger on the host, or a test's own client.
struct Raw {
    socket: UdpSocket,
    key: Option<Key>,
}

impl Raw {
    fn to(addr: &str, key: Option<Key>) -> Self {
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        socket.connect(addr).unwrap();
        socket.set_read_timeout(Some(Duration::from_millis(200))).unwrap();
        Self { socket, key }
    }

    fn send(&self, session: u64, seq: u32, payload: Payload) {
        let mut buf = [0u8; MAX_LEN];
        let n = Message { session, seq, timestamp_us: 0, payload }.encode(self.key.as_ref(), &mut buf);
        self.socket.send(&buf[..n]).unwrap();
    }

    fn recv(&self) -> Option<Message> {
        let mut buf = [0u8; 256];
        let n = self.socket.recv(&mut buf).ok()?;
        Message::decode(&buf[..n], self.key.as_ref()).ok()
    }

    /// Opens a session whose first command is `first_seq`; returns its id.
    fn hello(&self, first_seq: u32) -> Option<u64> {
        let h = ridelab_hil::protocol::Hello { nonce: 42, rate_hz: 1000.0, quantity: Quantity::FieldKvMm };
        self.send(0, first_seq, Payload::Hello(h));
        match self.recv()? {
            Message { session, payload: Payload::Accept(_), .. } => Some(session),
            _ => None,
        }
    }
}

fn field(platform_m: f64, e: f64) -> Payload {
    Payload::Command(Command {
        platform_m,
        platform_velocity_m_s: 0.0,
        command: e,
        quantity: Quantity::FieldKvMm,
    })
}

fn sample(m: Option<Message>) -> Option<Sample> {
    match m?.payload {
        Payload::Sample(s) => Some(s),
        _ => None,
    }
}

#[test]
fn strangers_cannot_stop_or_steer_a_session() {
    let s = scenario(5.0);
    let (addr, stop, h) = emulator(&s, Injection::default());
    let mut udp = connect(&addr);
    let stranger = Raw::to(&addr, None);
    // Before the run: a Stop and a flood of commands with a guessed session id, and with none.
    for guess in [0u64, 1, udp.session() ^ 1] {
        stranger.send(guess, 0, Payload::Stop);
        for k in 0..200 {
            stranger.send(guess, k, field(0.01, 5.0));
        }
    }
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &afap());
    let stats = finish(&stop, h);
    assert!(err.is_none(), "{err:?}");
    // (The kernel may drop part of a 603-datagram burst before the emulator reads it.)
    assert!(stats.foreign > 0 && stats.foreign <= 603, "strangers' datagrams counted and dropped: {stats:?}");
    assert_eq!(stats.sessions, 1);
    let mut local = sim_rig(&s, SimRigConfig::ideal());
    let (lrep, _) = run_loop(&s, ControllerKind::Smc, &mut local, &afap());
    // Not steered: the run is the local one. The flood can make the kernel drop a reply too; that
    // sample is held (and counted in `lost`), which moves a_w in the 13th digit, not more.
    let (a, b) = (rep.ride.as_ref().unwrap(), lrep.ride.as_ref().unwrap());
    let what = format!(
        "the run was not steered: {:?}, a_w {} vs {}",
        rep.faults, a.cushion.aw_m_s2, b.cushion.aw_m_s2
    );
    if rep.faults.lost == 0 {
        assert_eq!(a.cushion.aw_m_s2, b.cushion.aw_m_s2, "{what}");
    } else {
        assert!(rep.faults.lost <= 3 && (a.cushion.aw_m_s2 / b.cushion.aw_m_s2 - 1.0).abs() < 1e-9, "{what}");
    }
}

#[test]
fn with_a_key_spoofed_datagrams_from_anywhere_are_rejected() {
    let s = scenario(2.0);
    let key = Key::new(b"lab rig key, 16+ bytes long".to_vec()).unwrap();
    let opts = ServeOptions { key: Some(key.clone()), sessions: Some(1), ..Default::default() };
    let (addr, _stop, h) = emulator_with(&s, opts);
    // No key, or another key: no session.
    let e = UdpRig::connect(
        &addr,
        &LinkOptions { handshake_timeout: Duration::from_millis(300), ..Default::default() },
    )
    .unwrap_err();
    assert!(e.to_string().contains("no rig accepted a session"), "{e}");
    let other = Key::new(vec![1; 32]).unwrap();
    let opts = |k: &Key| LinkOptions {
        key: Some(k.clone()),
        handshake_timeout: Duration::from_millis(300),
        ..Default::default()
    };
    assert!(UdpRig::connect(&addr, &opts(&other)).is_err());
    let mut udp = UdpRig::connect(&addr, &opts(&key)).unwrap();
    // Someone who knows the session id (sniffed it) but not the key: CRC-sealed and wrongly keyed.
    let spoof = Raw::to(&addr, None);
    let forger = Raw::to(&addr, Some(other));
    for k in 0..100 {
        spoof.send(udp.session(), k, Payload::Stop);
        forger.send(udp.session(), k, field(0.01, 5.0));
    }
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &afap());
    // The session's Stop ends the emulator: every command before it was served.
    let stats = h.join().unwrap();
    assert!(err.is_none() && rep.ride.is_some(), "{err:?}");
    assert!(stats.unauthenticated >= 200, "{stats:?}");
    assert_eq!(stats.commands, rep.ticks, "{stats:?}");
}

/// A session of a raw host, established: its Hello accepted and its first command answered.
fn established(host: &Raw) -> u64 {
    let id = host.hello(0).unwrap();
    host.send(id, 0, field(0.0, 0.0));
    assert!(sample(host.recv()).is_some(), "the first command is answered");
    id
}

#[test]
fn one_session_at_a_time_then_the_next() {
    let mut s = scenario(1.0);
    s.ride.warmup_s = 0.0;
    let (addr, stop, h) = emulator_with(&s, ServeOptions { sessions: Some(3), ..Default::default() });
    let mut first = connect(&addr);
    let (r1, _) = run_loop(&s, ControllerKind::Passive, &mut first, &afap());
    // The loop sent Stop: the rig takes the next host, a fresh rig at rest.
    let mut second = connect(&addr);
    let (r2, _) = run_loop(&s, ControllerKind::Passive, &mut second, &afap());
    // While a session is established, another host is refused.
    let raw = Raw::to(&addr, None);
    let id = established(&raw);
    let e = UdpRig::connect(&addr, &LinkOptions::default()).unwrap_err();
    assert!(e.to_string().contains("serves another session"), "{e}");
    raw.send(id, 1, Payload::Stop);
    let stats = h.join().unwrap();
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    assert_eq!((stats.sessions, stats.busy, stats.timed_out), (3, 1, 0), "{stats:?}");
    assert_eq!(r1.ride.unwrap().cushion.aw_m_s2, r2.ride.unwrap().cushion.aw_m_s2);
}

#[test]
fn a_silent_session_times_out_and_frees_the_rig() {
    let s = scenario(1.0);
    let opts = ServeOptions { session_timeout: Duration::from_millis(100), ..Default::default() };
    let (addr, stop, h) = emulator_with(&s, opts);
    let silent = Raw::to(&addr, None);
    established(&silent);
    assert!(UdpRig::connect(
        &addr,
        &LinkOptions { handshake_timeout: Duration::from_millis(50), ..Default::default() }
    )
    .is_err());
    std::thread::sleep(Duration::from_millis(150));
    let _next = connect(&addr);
    let stats = finish(&stop, h);
    // The next host's session is half-open (no command yet): not counted as a session.
    assert_eq!((stats.sessions, stats.timed_out), (1, 1), "{stats:?}");
}

#[test]
fn a_replayed_hello_cannot_hold_a_keyed_rig() {
    let s = scenario(1.0);
    let key = Key::new(b"lab rig key, 16+ bytes long".to_vec()).unwrap();
    let (addr, stop, h) = emulator_with(&s, ServeOptions { key: Some(key.clone()), ..Default::default() });
    // The Hello of a finished keyed session, as captured on the wire (the replayer has its bytes,
    // not the key), re-sent from the replayer's own port.
    let mut captured = [0u8; MAX_LEN];
    let hello = ridelab_hil::protocol::Hello { nonce: 42, rate_hz: 1000.0, quantity: Quantity::FieldKvMm };
    let n = Message { session: 0, seq: 0, timestamp_us: 0, payload: Payload::Hello(hello) }
        .encode(Some(&key), &mut captured);
    let replayer = Raw::to(&addr, None);
    let replay = || {
        replayer.socket.send(&captured[..n]).unwrap();
        let mut buf = [0u8; 256];
        let got = replayer.socket.recv(&mut buf).unwrap();
        match Message::decode(&buf[..got], Some(&key)).unwrap() {
            Message { session, payload: Payload::Accept(_), .. } => session,
            m => panic!("expected an Accept, got {m:?}"),
        }
    };
    let id = replay();
    // It reads the session id from the Accept but cannot answer the challenge without the key.
    replayer.send(id, 0, field(0.01, 5.0));
    Raw { socket: replayer.socket.try_clone().unwrap(), key: Some(Key::new(vec![7; 32]).unwrap()) }.send(
        id,
        0,
        field(0.01, 5.0),
    );
    // The legitimate host is accepted at once (its Hello replaces the half-open session) and runs.
    let link = LinkOptions { key: Some(key.clone()), ..Default::default() };
    let mut udp = UdpRig::connect(&addr, &link).unwrap();
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &afap());
    assert!(err.is_none() && rep.ride.is_some(), "{err:?}");
    // Replayed again after the run: half-open, gone within 200 ms, then the host is taken again.
    replay();
    std::thread::sleep(ridelab_hil::udp::HALF_OPEN_TIMEOUT + Duration::from_millis(100));
    let mut again = UdpRig::connect(&addr, &link).unwrap();
    let (_, err) = run_loop(&s, ControllerKind::Passive, &mut again, &afap());
    assert!(err.is_none(), "{err:?}");
    let stats = finish(&stop, h);
    assert_eq!(
        (stats.sessions, stats.busy, stats.replaced, stats.half_open_expired),
        (2, 0, 1, 1),
        "{stats:?}"
    );
    assert!(stats.unauthenticated >= 2, "{stats:?}");
}

#[test]
fn a_host_late_with_its_first_command_opens_the_session_again() {
    let s = scenario(2.0);
    let (addr, stop, h) = emulator(&s, Injection::default());
    let mut udp = connect(&addr);
    let first = udp.session();
    // The host is slower than the half-open timeout between its Accept and its first Command:
    // the rig has let the session go. Its Hello again (on the first lost Sample) opens another.
    std::thread::sleep(ridelab_hil::udp::HALF_OPEN_TIMEOUT + Duration::from_millis(100));
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &afap());
    let stats = finish(&stop, h);
    assert!(err.is_none() && rep.ride.is_some() && !rep.failsafe, "{err:?}");
    assert_ne!(udp.session(), first, "the session id of the new Accept");
    assert_eq!((stats.sessions, stats.half_open_expired), (1, 1), "{stats:?}");
    // The Commands sent under the old id went unanswered until the new Accept came back.
    assert!((1..=3).contains(&rep.faults.lost), "{:?}", rep.faults);
    let mut local = sim_rig(&s, SimRigConfig::ideal());
    let (lrep, _) = run_loop(&s, ControllerKind::Smc, &mut local, &afap());
    let (a, b) = (rep.ride.as_ref().unwrap(), lrep.ride.as_ref().unwrap());
    // The new session's rig starts at rest under the next Command, at the ride's start: the run
    // is the local one but for the held samples (8e-14 of a_w when measured).
    let rel = a.cushion.aw_m_s2 / b.cushion.aw_m_s2 - 1.0;
    assert!(rel.abs() < 1e-9, "a_w {} against the local run's {}", a.cushion.aw_m_s2, b.cushion.aw_m_s2);
}

#[test]
fn a_half_open_session_expires_after_200_ms_and_the_newest_hello_replaces_it() {
    use ridelab_hil::protocol::Hello;
    use ridelab_hil::udp::{Emulator, HALF_OPEN_TIMEOUT};
    use std::net::SocketAddr;
    use std::time::Instant;
    let system = ridelab::System::default();
    let mut new_rig = || SimRig::new(SimRigConfig::ideal(), system.er_seat(), 1e-3);
    let mut emu = Emulator::new(&mut new_rig, &ServeOptions::default());
    let (a, b) = (SocketAddr::from(([127, 0, 0, 1], 4000)), SocketAddr::from(([127, 0, 0, 1], 4001)));
    let encode = |session: u64, seq: u32, payload: Payload| {
        let mut buf = [0u8; MAX_LEN];
        let n = Message { session, seq, timestamp_us: 0, payload }.encode(None, &mut buf);
        buf[..n].to_vec()
    };
    let hello =
        |nonce| encode(0, 0, Payload::Hello(Hello { nonce, rate_hz: 1000.0, quantity: Quantity::FieldKvMm }));
    let mut answers: Vec<Message> = Vec::new();
    let on = |emu: &mut Emulator<_, _>, bytes: &[u8], from, at| {
        let mut out = Vec::new();
        emu.expire(at, &mut |_| {});
        emu.handle(
            bytes,
            from,
            at,
            &mut |b: &[u8], _, _| out.push(Message::decode(b, None).unwrap()),
            &mut |_| {},
        )
        .unwrap();
        out
    };
    let t0 = Instant::now();
    let ms = |k: u64| t0 + Duration::from_millis(k);
    answers.extend(on(&mut emu, &hello(1), a, t0));
    answers.extend(on(&mut emu, &hello(2), b, ms(150)));
    let ids: Vec<u64> = answers
        .iter()
        .map(|m| match m.payload {
            Payload::Accept(_) => m.session,
            _ => panic!("{m:?}"),
        })
        .collect();
    assert_eq!(emu.stats().replaced, 1, "b's hello replaced a's half-open session");
    // a's session is gone: its first command is foreign; b's half-open one expires unanswered.
    assert!(on(&mut emu, &encode(ids[0], 0, field(0.0, 0.0)), a, ms(160)).is_empty());
    emu.expire(ms(150) + HALF_OPEN_TIMEOUT + Duration::from_millis(1), &mut |_| {});
    assert!(on(&mut emu, &encode(ids[1], 0, field(0.0, 0.0)), b, ms(400)).is_empty());
    let st = emu.stats();
    assert_eq!((st.sessions, st.half_open_expired, st.foreign), (0, 1, 2), "{st:?}");
    // Answered within 200 ms, a session is established: then a newer hello is refused as busy.
    let accept = on(&mut emu, &hello(3), a, ms(500));
    assert!(!on(&mut emu, &encode(accept[0].session, 0, field(0.0, 0.0)), a, ms(690)).is_empty());
    let busy = on(&mut emu, &hello(4), b, ms(700));
    assert!(matches!(busy[0].payload, Payload::Reject(_)), "{busy:?}");
    assert_eq!((emu.stats().sessions, emu.stats().busy), (1, 1));
}

#[test]
fn sequence_numbers_wrap_and_replays_are_dropped() {
    let s = scenario(1.0);
    let (addr, stop, h) = emulator(&s, Injection::default());
    let host = Raw::to(&addr, None);
    let start = u32::MAX - 3;
    let id = host.hello(start).unwrap();
    for i in 0..8u32 {
        host.send(id, start.wrapping_add(i), field(0.001, 1.0));
        let m = host.recv().unwrap();
        assert_eq!(m.seq, start.wrapping_add(i), "answered in order across 0xFFFFFFFF");
        assert_eq!(sample(Some(m)).unwrap().status, status::OK);
    }
    host.send(id, u32::MAX, field(0.001, 1.0)); // a replay of a command before the wrap
    host.send(id, 4 + 1000, field(0.001, 1.0)); // far ahead of the window
    assert!(host.recv().is_none());
    host.send(id, 4, field(0.001, 1.0));
    assert_eq!(host.recv().unwrap().seq, 4);
    host.send(id, 5, Payload::Stop);
    let stats = finish(&stop, h);
    assert_eq!((stats.commands, stats.replayed, stats.out_of_window), (9, 1, 1), "{stats:?}");
}

#[test]
fn the_emulator_refuses_commands_outside_its_limits() {
    let s = scenario(1.0);
    let (addr, stop, h) = emulator(&s, Injection::default());
    let host = Raw::to(&addr, None);
    let id = host.hello(0).unwrap();
    host.send(id, 0, field(1e300, 0.0));
    assert_eq!(sample(host.recv()).unwrap().status, status::COMMAND_REFUSED);
    host.send(id, 1, field(0.0, 50.0));
    assert_eq!(sample(host.recv()).unwrap().status, status::COMMAND_REFUSED);
    host.send(id, 2, field(0.001, 1.0));
    let ok = sample(host.recv()).unwrap();
    assert!(ok.status == status::OK && ok.platform_m.abs() < 0.01, "the state was not poisoned: {ok:?}");
    let stats = finish(&stop, h);
    assert_eq!(stats.refused, 2);
}

/// A rig whose LVDT reads `bad` from tick `from` on.
struct BrokenLvdt {
    inner: SimRig,
    from: u32,
    bad: f64,
}

impl Rig for BrokenLvdt {
    fn send(&mut self, seq: u32, t: u64, cmd: &Command) -> Result<(), HilError> {
        self.inner.send(seq, t, cmd)
    }
    fn receive(&mut self, seq: u32, timeout: Duration) -> Result<Option<Sample>, HilError> {
        let s = self.inner.receive(seq, timeout)?;
        Ok(s.map(|s| if seq >= self.from { Sample { lvdt_m: self.bad, ..s } } else { s }))
    }
    fn faults(&self) -> FaultCounters {
        self.inner.faults()
    }
    fn limits(&self) -> ridelab_hil::protocol::RigLimits {
        self.inner.limits()
    }
}

#[test]
fn implausible_sensor_values_feed_the_watchdog() {
    let mut s = scenario(2.0);
    s.ride.warmup_s = 0.0;
    for bad in [5.0, 1e300, 0.1] {
        // 5 m and 1e300 are out of the LVDT's range; 0.1 m is in range but a jump no seat makes in 1 ms.
        let mut rig = BrokenLvdt { inner: sim_rig(&s, SimRigConfig::ideal()), from: 500, bad };
        let opts = HilOptions { watchdog_periods: 20, ramp_s: 0.01, ..afap() };
        let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut rig, &opts);
        assert!(matches!(err, Some(HilError::Watchdog { tick: 520, .. })), "{bad}: {err:?}");
        assert_eq!(rep.faults.implausible, 20, "{bad}: {:?}", rep.faults);
    }
}

#[test]
fn a_command_beyond_the_rigs_stroke_goes_fail_safe_instead_of_being_sent() {
    let mut s = scenario(3.0);
    s.ride.road = "bump:0.3:1".into();
    s.ride.speed_m_s = 10.0;
    s.ride.warmup_s = 0.0;
    let cfg = SimRigConfig { platform_travel_m: 0.02, ..SimRigConfig::ideal() };
    let mut rig = SimRig::new(cfg, s.system.er_seat(), 1e-3).unwrap();
    let (rep, err) = run_loop(&s, ControllerKind::Passive, &mut rig, &HilOptions { ramp_s: 0.01, ..afap() });
    let e = err.unwrap();
    assert!(rep.failsafe && e.to_string().contains("outside the rig's travel ±0.02 m"), "{e}");
}
