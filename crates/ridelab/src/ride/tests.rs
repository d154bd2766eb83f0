//! The ride against references independent of it: the frequency-domain prediction, determinism
//! in the seed and across threads, causality, the road's variance.

use super::run::pipelined;
use super::*;
use crate::control::ControllerKind;
use crate::system::System;

/// A ride of the built-in controller `kind` on the road of `cfg`, planned as `ride` plans it.
fn run_kind(sys: &System, cfg: &RideConfig, kind: ControllerKind) -> crate::error::Result<RideResult> {
    let (spec, road) = RideRoad::plan(sys, cfg, None)?;
    run(sys, cfg, sys.controller(kind)?, &spec, &road)
}

fn short(road: &str) -> RideConfig {
    RideConfig { road: road.into(), duration_s: 20.0, ..Default::default() }
}

#[test]
fn passive_cushion_rms_matches_the_frequency_domain_prediction() {
    // Mean square over 4 seeds × 400 s: the estimate scatters by ≈ 1 % (one seed: ≈ 2 %).
    let sys = System::default();
    for road in ["asphalt", "paved"] {
        let mut s = short(road);
        s.duration_s = 400.0;
        let mut ms = 0.0;
        for seed in 1..=4 {
            s.seed = seed;
            ms += run_kind(&sys, &s, ControllerKind::Passive).unwrap().summary.cushion.rms_m_s2.powi(2) / 4.0;
        }
        let predicted = passive_cushion_rms_prediction(&sys, &s).unwrap().unwrap();
        let sim = ms.sqrt();
        assert!((sim / predicted - 1.0).abs() < 0.03, "{road}: {sim} vs {predicted}");
    }
}

#[test]
fn a_pipelined_ride_gives_the_serial_loops_numbers() {
    // Outside a pool a long ride uses a second thread: the truck ahead of the seat (one-way), the
    // metrics beside the stepping (two-way); inside one it runs serially. Both must give the
    // same bytes, history included.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    for coupling in ["one-way", "two-way"] {
        let sys =
            crate::scenario::Scenario::from_toml_str(&format!("[truck]\ncoupling = \"{coupling}\"\n"), "t")
                .unwrap()
                .system()
                .unwrap();
        for (road, kind, speed_m_s) in
            [("asphalt", ControllerKind::Smc, 0.0), ("iso8608:C", ControllerKind::Skyhook, 15.0)]
        {
            let cfg = RideConfig { duration_s: 70.0, history_decimation: 7, speed_m_s, ..short(road) };
            let (warm, n) = cfg.steps(sys.dt_s);
            assert!(pipelined(warm + n));
            let two = run_kind(&sys, &cfg, kind).unwrap();
            let serial = pool.install(|| run_kind(&sys, &cfg, kind)).unwrap();
            let json = |r: &RideResult| serde_json::to_string(&r.summary).unwrap();
            assert_eq!(json(&two), json(&serial), "{coupling} {road}");
            let (a, b) = (two.history.unwrap(), serial.history.unwrap());
            assert_eq!(
                (a.time_s, a.cushion_accel_m_s2, a.command),
                (b.time_s, b.cushion_accel_m_s2, b.command)
            );
            assert_eq!(two.cushion_psd.density, serial.cushion_psd.density, "{coupling} {road}");
        }
    }
}

/// The seat on a floor recorded from the truck integrated on its own against the seat block on
/// the truck, the coupled RK4 of both (the path every ride took before the floor was shared):
/// state, outputs and damper state equal bit for bit at every step, for the paper's seat and
/// for seats with the elements and models a ride can hold (an MR damper whose internal state
/// follows the stroke over the step, the field's lag with a slower controller, friction, an air
/// spring, end stops, an occupant with states of its own), on streamed and sampled roads and a
/// shock.
#[test]
fn a_seat_on_the_recorded_floor_is_the_seat_on_the_coupled_truck_bit_for_bit() {
    use crate::cosim::{HeldSeatBlock, SeatBlock};
    use crate::sim::{FloorTrack, TruckOnRoad};
    let seats = [
        "",
        "[damper]\nmodel = \"mr-spencer\"\n",
        "[control]\nfield_lag_s = 0.004\nsample_rate_hz = 250.0\n",
        "[seat]\noccupant = \"fairley-griffin\"\n[seat.spring]\nmodel = \"air\"\n[seat.end_stops]\nmodel = \"hunt-crossley\"\n[seat.friction]\nforce_n = 40.0\n",
    ];
    for (toml, road) in seats.iter().zip(["asphalt", "paved", "iso8608:D", "bump:0.08:0.5"]) {
        let sys = crate::scenario::Scenario::from_toml_str(toml, "t").unwrap().system().unwrap();
        let cfg = RideConfig { duration_s: 4.0, speed_m_s: 12.0, ..short(road) };
        let (_, planned) = RideRoad::plan(&sys, &cfg, None).unwrap();
        crate::with_seat!(sys, |seat| {
            let (dt, rate) = (sys.dt_s, sys.control.sample_rate_hz);
            let controller = || sys.controller(ControllerKind::Smc).unwrap();
            let base = TruckOnRoad { truck: sys.truck, road: planned.start() };
            let mut coupled = SeatBlock::new(seat, base, controller(), dt, rate).unwrap();
            let base = TruckOnRoad { truck: sys.truck, road: planned.start() };
            let Ok(mut track) = FloorTrack::new(base, dt) else { panic!("one-way") };
            let mut held = HeldSeatBlock::held(seat, controller(), dt, rate).unwrap();
            let (warm, n) = cfg.steps(dt);
            for i in 0..warm + n {
                let (a, floor) = (coupled.advance(), track.step());
                let b = held.advance_on(&floor);
                let (oa, ob) = (coupled.outputs_at(&a), held.outputs_at(&b));
                // Debug text: bit for bit, the head's NaN of a rigid occupant and signed zeros too.
                assert_eq!(format!("{oa:?}"), format!("{ob:?}"), "{toml} step {i}");
                assert_eq!(a.state.seat, b.state.seat, "{toml} step {i}");
                assert_eq!(format!("{:?}", a.damper), format!("{:?}", b.damper), "{toml} step {i}");
                assert_eq!(a.input.front_m, floor.road_front_m);
            }
            assert_eq!(coupled.lp.state().seat, held.lp.state().seat);
            assert!(held.current_outputs().travel_m != 0.0, "{toml}: the seat moved");
        });
    }
    let two = crate::scenario::Scenario::from_toml_str("[truck]\ncoupling = \"two-way\"\n", "t").unwrap();
    let road = crate::road::RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
    assert!(FloorTrack::new(TruckOnRoad { truck: two.system().unwrap().truck, road: &road }, 1e-3).is_err());
}

/// Rides of other seats (the MR damper; an air spring, friction, end stops and another
/// occupant), controllers, driver masses and lengths on one floor are each the ride alone, to
/// the byte (summary and cushion PSD), on a random road and on a shock road (whose spine dose
/// keeps the record); a two-way truck has no floor to share.
#[test]
fn rides_on_one_floor_are_each_the_ride_alone() {
    let seats = [
        "",
        "[damper]\nmodel = \"mr-spencer\"\n",
        "[seat]\noccupant = \"fairley-griffin\"\n[seat.spring]\nmodel = \"air\"\n[seat.end_stops]\nmodel = \"hunt-crossley\"\n[seat.friction]\nforce_n = 40.0\n",
    ];
    let mut systems = Vec::new();
    for toml in seats {
        let sys = crate::scenario::Scenario::from_toml_str(toml, "t").unwrap().system().unwrap();
        systems.push(sys.with_driver_mass(80.0).unwrap());
        systems.push(sys);
    }
    let kinds = [ControllerKind::Passive, ControllerKind::Smc, ControllerKind::Skyhook];
    for road in ["paved", "bump:0.08:0.5"] {
        let cfgs: Vec<RideConfig> = [4.0, 2.5]
            .map(|duration_s| RideConfig { duration_s, warmup_s: 0.2, speed_m_s: 12.0, ..short(road) })
            .into();
        // The road of the longest ride covers the others.
        let (spec, planned) = RideRoad::plan(&systems[0], &cfgs[0], None).unwrap();
        let mut rides = Vec::new();
        let mut alone = Vec::new();
        for sys in &systems {
            for cfg in &cfgs {
                for kind in kinds {
                    rides.push(floor_ride(sys, cfg, sys.controller(kind).unwrap(), &spec).unwrap());
                    alone.push(run_kind(sys, cfg, kind).unwrap());
                }
            }
        }
        let s = &systems[0];
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let count = || {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        let finite = ride_floor(s.truck, planned.start(), s.dt_s, &mut rides, &count).unwrap();
        assert!(finite);
        assert_eq!(calls.into_inner(), rides.len(), "progress once per ride");
        for (shared, alone) in rides.into_iter().zip(alone) {
            let shared = shared.finish(finite).unwrap();
            let json = |r: &RideResult| serde_json::to_string(&r.summary).unwrap();
            assert_eq!(json(&shared), json(&alone), "{road}");
            let psd = |r: &RideResult| format!("{:?}", r.cushion_psd);
            assert!(psd(&shared) == psd(&alone), "{road}: the cushion PSD differs");
        }
    }
    let two = crate::scenario::Scenario::from_toml_str("[truck]\ncoupling = \"two-way\"\n", "t").unwrap();
    let two = two.system().unwrap();
    let (cfg, sys) = (short("paved"), &two);
    let (spec, planned) = RideRoad::plan(sys, &cfg, None).unwrap();
    let mut rides = vec![floor_ride(sys, &cfg, sys.controller(ControllerKind::Smc).unwrap(), &spec).unwrap()];
    assert_eq!(ride_floor(sys.truck, planned.start(), sys.dt_s, &mut rides, &|| {}), None);
}

#[test]
fn the_same_seed_gives_identical_results_and_another_seed_does_not() {
    let (sys, s) = (System::default(), short("asphalt"));
    let a = run_kind(&sys, &s, ControllerKind::Smc).unwrap().summary;
    let b = run_kind(&sys, &s, ControllerKind::Smc).unwrap().summary;
    assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
    let mut s2 = s.clone();
    s2.seed = 2;
    let c = run_kind(&sys, &s2, ControllerKind::Smc).unwrap().summary;
    assert_ne!(a.cushion.rms_m_s2, c.cushion.rms_m_s2);
}

#[test]
fn a_bump_response_is_causal_and_decays() {
    let mut s = short("bump:0.05:0.5");
    s.speed_m_s = 10.0;
    s.warmup_s = 0.0;
    s.duration_s = 15.0;
    s.history_decimation = 1;
    let r = run_kind(&System::default(), &s, ControllerKind::Passive).unwrap();
    let h = r.history.unwrap();
    // The bump starts at 5 m: t = 0.5 s at 10 m/s. Nothing moves before.
    for (i, &t) in h.time_s.iter().enumerate() {
        if t < 0.5 {
            assert_eq!(h.cushion_accel_m_s2[i], 0.0, "t = {t}");
        }
    }
    let peak = h.cushion_accel_m_s2.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tail = h
        .cushion_accel_m_s2
        .iter()
        .zip(&h.time_s)
        .filter(|(_, &t)| t > 12.0)
        .fold(0.0f64, |m, (v, _)| m.max(v.abs()));
    assert!(peak > 0.1 && tail < 1e-3 * peak, "peak {peak}, tail {tail}");
}

#[test]
fn a_rides_histories_are_reserved_whole_before_it_runs() {
    // 15 s at 1 ms without run-in: 15 000 steps; every 7th kept is steps 0, 7, …, 14 994, i.e.
    // 2 143 rows. Growing a Vec by doubling would leave its capacity above its length.
    for (decimation, rows) in [(1, 15_000), (7, 2_143)] {
        let cfg = RideConfig {
            warmup_s: 0.0,
            duration_s: 15.0,
            history_decimation: decimation,
            ..short("asphalt")
        };
        let h = run_kind(&System::default(), &cfg, ControllerKind::Passive).unwrap().history.unwrap();
        let columns = [
            &h.time_s,
            &h.road_front_m,
            &h.floor_m,
            &h.q2_m,
            &h.travel_m,
            &h.cushion_accel_m_s2,
            &h.floor_accel_m_s2,
            &h.command,
        ];
        for (i, col) in columns.into_iter().enumerate() {
            assert_eq!((col.len(), col.capacity()), (rows, rows), "decimation {decimation}, column {i}");
        }
    }
}

#[test]
fn road_variance_is_reported() {
    let mut s = short("paved");
    s.duration_s = 200.0;
    let r = run_kind(&System::default(), &s, ControllerKind::Passive).unwrap().summary;
    let v = r.road.sample_variance_m2 / 300e-6;
    // Correlation time 1/(αV) = 0.32 s: 200 s gives ±7 % at 3 standard errors.
    assert!((v - 1.0).abs() < 0.15, "{v}");
    assert_eq!(r.road.speed_m_s, 7.0);
}
