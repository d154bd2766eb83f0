//! The seat's own elements against references independent of the code: Den Hartog's (1931)
//! closed form for Coulomb friction, the energy and the restitution of a Hunt–Crossley impact,
//! the air spring's small-amplitude stiffness in the linear analyses, the step-size check with
//! the friction's slope, and convergence with the step with friction and buffers on.

use ridelab::damper::{Damper, LinearCoefficients, LinearDamper, Stroke};
use ridelab::occupant::RigidOccupant;
use ridelab::scenario::Scenario;
use ridelab::seat::{
    AnyEndStops, AnySpring, CountedStops, Friction, HuntCrossley, LinearSpring, Seat, SeatConfig, SeatState,
    SuspensionElements,
};
use ridelab::signals;
use ridelab::sim::rk4_step;
use std::f64::consts::PI;

/// A frame of 20 kg on the elements with no damper and a 1 g occupant on a soft cushion: a
/// single degree of freedom in the travel.
fn single_mass(elements: SuspensionElements) -> Seat<LinearDamper, RigidOccupant> {
    let cfg = SeatConfig { m1_kg: 20.0, k2_n_m: 100.0, c2_ns_m: 0.01, ..Default::default() };
    let none = LinearCoefficients { stiffness_n_m: 0.0, damping_ns_m: 0.0 };
    let damper = LinearDamper { coefficients: none, command: &signals::FIELD_KV_MM };
    Seat::new(&cfg, &elements, damper, RigidOccupant::new(1e-3))
}

fn counted() -> AnyEndStops {
    AnyEndStops::Counted(CountedStops)
}

#[test]
fn coulomb_friction_gives_den_hartogs_amplitude_in_continuous_motion() {
    // Base excitation y = Y·sin(ωt): in the travel z = q1 − y it is Den Hartog's forced
    // oscillator m·z̈ + k·z ± F_f = m·ω²·Y·sin(ωt), whose amplitude without stops is
    // z0 = √(X² − (F_f/k · U)²), X = (F0/k)/(1 − β²), U = tan(π/(2β))/β.
    let (m, k, f_c) = (20.0, 6300.0, 12.0);
    let friction = Friction { force_n: f_c, velocity_m_s: 1e-4 };
    let elements = SuspensionElements {
        spring: AnySpring::Linear(LinearSpring { stiffness_n_m: k }),
        friction,
        end_stops: counted(),
    };
    let seat = single_mass(elements);
    let wn = (k / m).sqrt();
    for beta in [0.8, 0.9] {
        let (w, y_amp) = (beta * wn, 0.004);
        let f0 = m * w * w * y_amp;
        let x = (f0 / k) / (1.0 - beta * beta);
        let u = (PI / (2.0 * beta)).tan() / beta;
        let expected = (x * x - (f_c / k * u).powi(2)).sqrt();
        // Friction matters here: the amplitude is well below the frictionless one.
        assert!(expected < 0.95 * x, "{expected} vs {x}");
        let (dt, period) = (5e-5, 2.0 * PI / w);
        let (n, last) = ((60.0 * period / dt) as usize, (5.0 * period / dt) as usize);
        let mut s = seat.rest();
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for i in 0..n {
            let t = i as f64 * dt;
            s = rk4_step(&s, t, dt, |t, s| {
                seat.derivative(s, y_amp * (w * t).sin(), y_amp * w * (w * t).cos(), &()).0
            });
            if i >= n - last {
                let z = s.q1_m - y_amp * (w * (t + dt)).sin();
                (lo, hi) = (lo.min(z), hi.max(z));
            }
        }
        let amplitude = (hi - lo) / 2.0;
        assert!(
            (amplitude / expected - 1.0).abs() < 0.01,
            "β = {beta}: {amplitude} m, Den Hartog {expected} m"
        );
    }
}

#[test]
fn a_buffer_impact_returns_the_energy_its_damping_leaves_and_restitutes_as_hunt_crossley() {
    // A free frame (no spring) meets the buffer at v_in: the kinetic energy lost is the work of
    // the buffer, and e = v_out/v_in ≈ 1 − (2/3)·λ·v_in (Hunt & Crossley 1975) for λ·v_in ≪ 1.
    let stops = HuntCrossley { gap_m: 0.05, stiffness_n_m: 2.0e5, exponent: 1.5, damping_s_m: 0.5 };
    let elements = SuspensionElements {
        spring: AnySpring::Linear(LinearSpring { stiffness_n_m: 0.0 }),
        friction: Friction::none(),
        end_stops: AnyEndStops::HuntCrossley(stops),
    };
    let seat = single_mass(elements);
    for v_in in [0.05, 0.1] {
        let dt = 1e-5;
        let mut s = SeatState { q1_m: 0.05, v1_m_s: v_in, occupant: nalgebra::Vector2::new(0.05, v_in) };
        let (mut work, mut steps) = (0.0, 0);
        while s.q1_m >= 0.05 || steps == 0 {
            let next = rk4_step(&s, 0.0, dt, |_, s| seat.derivative(s, 0.0, 0.0, &()).0);
            // The buffer's power on the frame, −F·q̇1, by the trapezoid over the step.
            let p = |s: &SeatState<_>| -stops_force(&stops, s) * s.v1_m_s;
            work += 0.5 * (p(&s) + p(&next)) * dt;
            s = next;
            steps += 1;
            assert!(steps < 1_000_000, "never left the buffer");
        }
        let kinetic = |v: f64| 0.5 * 20.0 * v * v;
        assert!(s.v1_m_s < 0.0, "rebounds");
        let lost = kinetic(v_in) - kinetic(s.v1_m_s);
        assert!(lost > 0.0 && ((lost + work) / lost).abs() < 1e-3, "lost {lost} J, buffer work {work} J");
        let e = -s.v1_m_s / v_in;
        let hunt_crossley = 1.0 - 2.0 / 3.0 * 0.5 * v_in;
        assert!(
            ((1.0 - e) / (1.0 - hunt_crossley) - 1.0).abs() < 0.05,
            "v_in {v_in}: e = {e}, {hunt_crossley}"
        );
    }
}

fn stops_force(stops: &HuntCrossley, s: &SeatState<nalgebra::Vector2<f64>>) -> f64 {
    use ridelab::seat::EndStops;
    stops.force_n(Stroke { x_m: s.q1_m, v_m_s: s.v1_m_s })
}

fn scenario(keys: &[(&str, &str)]) -> Scenario {
    let mut s = Scenario::default();
    s.set_many(keys).unwrap();
    s
}

#[test]
fn the_air_spring_enters_the_linear_analyses_by_its_small_amplitude_stiffness() {
    let air = scenario(&[("seat.spring.model", "air")]);
    let system = air.system().unwrap();
    let cfg = &air.seat.spring;
    let n_ps_a2_v0 = |carried_kg: f64| {
        let p_s =
            cfg.atmospheric_pa + carried_kg * ridelab::seat::STANDARD_GRAVITY_M_S2 / cfg.effective_area_m2;
        cfg.polytropic_index * p_s * cfg.effective_area_m2.powi(2) / cfg.volume_m3
    };
    let ke = system.damper.linear().stiffness_n_m;
    assert!((system.linear_seat().k1 - ke - n_ps_a2_v0(70.0)).abs() < 1e-9);
    // The controller's model carries the nominal driver; a heavier plant stiffens the spring.
    let heavy = air.system().unwrap().with_driver_mass(100.0).unwrap();
    assert!((heavy.linear_seat().k1 - ke - n_ps_a2_v0(120.0)).abs() < 1e-9);
    assert!((heavy.nominal_seat().k1 - ke - n_ps_a2_v0(70.0)).abs() < 1e-9);
    assert!(!system.is_paper_seat());
}

#[test]
fn the_step_check_counts_the_frictions_slope_and_bad_elements_are_named() {
    // The friction's slope F_c/v_f = 1.5e7 N·s/m on the 20 kg frame is a real mode of about
    // −F_c/(v_f·m1), whose RK4 limit is 2.785/|λ| (the negative real axis' bound).
    let e =
        scenario(&[]).set_many(&[("seat.friction.force_n", "150"), ("seat.friction.velocity_m_s", "1e-5")]);
    let e = e.unwrap_err();
    assert!(e.to_string().contains("step size 0.001 s is unstable"), "{e}");
    let ridelab::Error::UnstableStep { max_dt_s, .. } = e else { panic!("{e}") };
    let expected = 2.7853 * 20.0 / (150.0 / 1e-5);
    assert!((max_dt_s / expected - 1.0).abs() < 0.02, "{max_dt_s} s vs {expected} s");
    for (key, value, named) in [
        (
            "seat.spring.polytropic_index",
            "1.6",
            "seat.spring.polytropic_index must be in [1.0, 1.4], got 1.6",
        ),
        ("seat.end_stops.exponent", "4", "seat.end_stops.exponent must be in [1, 3], got 4"),
        (
            "seat.end_stops.gap_m",
            "0.08",
            "seat.end_stops.gap_m must be <= ride.travel_limit_m (0.05), got 0.08",
        ),
        ("seat.friction.velocity_m_s", "0", "seat.friction.velocity_m_s must be > 0, got 0"),
    ] {
        let e = Scenario::default().set_many(&[(key, value)]).unwrap_err().to_string();
        assert!(e.contains(named), "{key}: {e}");
    }
    let mut air = Scenario::default();
    let e = air.set_many(&[("seat.spring.model", "air"), ("seat.spring.volume_m3", "1e-4")]).unwrap_err();
    assert!(e.to_string().contains("seat.spring.volume_m3"), "{e}");
}

#[test]
fn with_friction_and_buffers_the_ride_converges_with_the_step() {
    let s = scenario(&[
        ("seat.friction.force_n", "60"),
        ("seat.end_stops.model", "hunt-crossley"),
        ("ride.travel_limit_m", "0.008"),
    ]);
    let system = s.system().unwrap();
    let seat = system.er_seat();
    let rest = system.er_damper.initial_state();
    let (f, amp, duration) = (1.6, 0.02, 4.0);
    let w = 2.0 * PI * f;
    let final_state = |dt: f64| {
        let mut x = seat.rest();
        let mut deepest: f64 = 0.0;
        for i in 0..(duration / dt).round() as usize {
            let t = i as f64 * dt;
            x = rk4_step(&x, t, dt, |t, x| {
                seat.derivative(x, amp * (w * t).sin(), amp * w * (w * t).cos(), &rest).0
            });
            deepest = deepest.max((x.q1_m - amp * (w * (t + dt)).sin()).abs());
        }
        (x.q1_m, x.v1_m_s, deepest)
    };
    let runs: Vec<_> = [1e-3, 5e-4, 2.5e-4, 1.25e-4].into_iter().map(final_state).collect();
    assert!(runs[3].2 > 0.008, "the run meets the buffers: {} m", runs[3].2);
    let error = |r: &(f64, f64, f64)| (r.0 - runs[3].0).abs() + (r.1 - runs[3].1).abs() / w;
    let errors: Vec<f64> = runs[..3].iter().map(error).collect();
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "{errors:?}");
    assert!(errors[2] < 1e-5, "{errors:?}");
}

#[test]
fn the_end_stop_guard_slows_the_seat_before_it_meets_its_buffers() {
    // A rough road drives the passive seat deep into buffers at 20 mm; with a 10 mm guard the
    // damper is at its largest field near them, moving outward, and the impacts are softer.
    let ride = |margin: &str| {
        let s = scenario(&[
            ("seat.end_stops.model", "hunt-crossley"),
            ("seat.end_stops.gap_m", "0.02"),
            ("control.end_stop_guard.margin_m", margin),
            ("ride.road", "iso8608:E"),
            ("ride.speed_m_s", "15"),
            ("ride.duration_s", "20"),
        ]);
        let system = s.system().unwrap();
        let (spec, road) = ridelab::ride::RideRoad::plan(&system, &s.ride, None).unwrap();
        let c = system.controller(ridelab::control::ControllerKind::Passive).unwrap();
        let r = ridelab::ride::run(&system, &s.ride, c, &spec, &road).unwrap();
        (r.summary.travel.end_stops.unwrap(), r.summary.command.rms)
    };
    let ((bare, no_field), (guarded, field)) = (ride("0"), ride("0.01"));
    assert!(bare.max_penetration_m > 0.02, "the ride meets the buffers: {bare:?}");
    assert_eq!(no_field, 0.0);
    assert!(field > 0.0, "the guard commands the field of a passive seat near the stops");
    assert!(guarded.max_penetration_m < bare.max_penetration_m && guarded.peak_force_n < bare.peak_force_n);
    let e = scenario(&[]).set_many(&[("control.end_stop_guard.margin_m", "0.06")]).unwrap_err().to_string();
    assert_eq!(e, "control.end_stop_guard.margin_m must be <= the end stops' gap (0.05 m), got 0.06");
}
