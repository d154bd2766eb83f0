//! The loop end to end: against `ridelab ride`, with the estimator, over UDP to the emulator,
//! with injected faults.

use ridelab::control::ControllerKind;
use ridelab::experiments::ride::{self, RideConfig};
use ridelab::System;
use ridelab_hil::hil::{self, HilOptions, HilReport, StateSource};
use ridelab_hil::rig::{Rig, SimRig, SimRigConfig};
use ridelab_hil::udp::{serve, Injection, UdpRig};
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
    SimRig::new(cfg, s.system.seat(), 1e-3).unwrap()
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

#[test]
fn ideal_rig_with_the_true_state_gives_the_ride_results() {
    let s = scenario(20.0);
    for kind in [ControllerKind::Passive, ControllerKind::Smc, ControllerKind::Skyhook] {
        let mut rig = sim_rig(&s, SimRigConfig::ideal());
        let opts = HilOptions { state: StateSource::Truth, ..afap() };
        let (rep, err) = run_loop(&s, kind, &mut rig, &opts);
        assert!(err.is_none() && !rep.failsafe);
        let h = rep.ride.unwrap();
        let r = ride::run(&s.system, &s.ride, kind, None).unwrap().summary;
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
fn the_estimator_tracks_the_seat_from_lvdt_and_accelerometer() {
    let s = scenario(20.0);
    let mut rig = sim_rig(&s, SimRigConfig::default());
    let (rep, _) = run_loop(&s, ControllerKind::Smc, &mut rig, &afap());
    let err = rep.estimation_error_rms.unwrap();
    // The paved road moves the seat by centimetres at ~0.1 m/s: errors well below that.
    assert!(err[0] < 1e-3 && err[1] < 2e-3, "position errors {err:?}");
    assert!(err[2] < 0.02 && err[3] < 0.03, "velocity errors {err:?}");
    let with_est = rep.ride.unwrap().cushion.aw_m_s2;
    let truth = ride::run(&s.system, &s.ride, ControllerKind::Smc, None).unwrap().summary.cushion.aw_m_s2;
    assert!((with_est / truth - 1.0).abs() < 0.1, "{with_est} vs {truth}");
}

fn emulator(s: &Scenario, inject: Injection) -> (String, Arc<AtomicBool>, std::thread::JoinHandle<()>) {
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    let addr = socket.local_addr().unwrap().to_string();
    let stop = Arc::new(AtomicBool::new(false));
    let rig = sim_rig(s, SimRigConfig::ideal());
    let flag = stop.clone();
    let h = std::thread::spawn(move || {
        serve(&socket, rig, inject, &flag).unwrap();
    });
    (addr, stop, h)
}

#[test]
fn loopback_udp_run_equals_the_in_process_rig() {
    let s = scenario(5.0);
    let (addr, stop, h) = emulator(&s, Injection::default());
    let mut udp = UdpRig::connect(&addr).unwrap();
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &afap());
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    h.join().unwrap();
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
    let mut udp = UdpRig::connect(&addr).unwrap();
    let opts = HilOptions { reply_timeout: Duration::from_millis(5), ..afap() };
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &opts);
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    h.join().unwrap();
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
    let mut udp = UdpRig::connect(&addr).unwrap();
    let opts =
        HilOptions { reply_timeout: Duration::from_millis(10), watchdog_periods: 5, ramp_s: 0.01, ..afap() };
    // (30 ms delay against a 10 ms wait: the samples of earlier ticks arrive while later ones wait.)
    let (rep, err) = run_loop(&s, ControllerKind::Smc, &mut udp, &opts);
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    h.join().unwrap();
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
