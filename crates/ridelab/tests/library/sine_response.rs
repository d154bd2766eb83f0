//! The simulated steady-state response of the passive seat to a sinusoidal floor equals the
//! analytic frequency response; constant floor and road offsets are static equilibria.

use approx::assert_relative_eq;
use nalgebra::Vector2;
use ridelab::damper::Damper;
use ridelab::road::{RoadInput, RoadSignal};
use ridelab::scenario::Scenario;
use ridelab::seat::SeatState;
use ridelab::signal::fit_sine;
use ridelab::sim::{rk4_step, Plant};
use ridelab::System;
use std::f64::consts::PI;

#[test]
fn simulated_sine_response_equals_the_frequency_response() {
    let system = System::default();
    let seat = system.er_seat();
    let rest = system.er_damper.initial_state();
    let lin = system.linear_seat();
    let (amp, dt) = (0.005, 1e-3);
    for f in [0.8, 1.3, 2.5, 6.0] {
        let w = 2.0 * PI * f;
        let periods = (20.0 * f).ceil();
        let n = (periods / f / dt).round() as usize;
        let mut x = seat.rest();
        let (mut t_fit, mut y_fit) = (Vec::new(), Vec::new());
        for i in 0..n {
            let t = i as f64 * dt;
            x = rk4_step(&x, t, dt, |t, x| {
                seat.derivative(x, amp * (w * t).sin(), amp * w * (w * t).cos(), &rest).0
            });
            let t1 = t + dt;
            if t1 > n as f64 * dt / 2.0 {
                t_fit.push(t1);
                y_fit.push(x.occupant[0]);
            }
        }
        let fit = fit_sine(&t_fit, &y_fit, f).unwrap();
        let h = lin.transmissibility(f);
        assert_relative_eq!(fit.amplitude / amp, h.norm(), max_relative = 2e-4);
        let phase = fit.phase_rad - h.arg();
        assert!(phase.sin().abs() < 1e-3, "phase error {phase} at {f} Hz");
    }
}

#[test]
fn a_constant_floor_offset_is_a_static_equilibrium() {
    let system = System::default();
    let (seat, rest) = (system.er_seat(), system.er_damper.initial_state());
    let q0 = 0.03;
    let eq = SeatState { q1_m: q0, v1_m_s: 0.0, occupant: Vector2::new(q0, 0.0) };
    let (d, _) = seat.derivative(&eq, q0, 0.0, &rest);
    assert!(seat.paper_state(&d).norm() < 1e-12);
    // Released from rest at zero, the seat settles there.
    let mut x = seat.rest();
    for i in 0..20_000 {
        x = rk4_step(&x, i as f64 * 1e-3, 1e-3, |_, x| seat.derivative(x, q0, 0.0, &rest).0);
    }
    assert!((seat.paper_state(&x) - seat.paper_state(&eq)).norm() < 1e-9, "{x:?}");
}

#[test]
fn the_coupled_ride_settles_on_a_constant_road_lift() {
    for coupling in ["one-way", "two-way"] {
        let text = format!("[truck]\ncoupling = \"{coupling}\"\n");
        let system = Scenario::from_toml_str(&text, "t").unwrap().system().unwrap();
        let still = RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
        let plant = system.ride_plant(&still);
        let rest = system.er_damper.initial_state();
        let lift = 0.02;
        let road = RoadInput { front_m: lift, rear_m: lift };
        let mut s = plant.rest();
        for i in 0..30_000 {
            s = rk4_step(&s, i as f64 * 1e-3, 1e-3, |_, s| plant.derivative(&road, s, &rest));
        }
        let (z, x) = (s.base, system.er_seat().paper_state(&s.seat));
        for (i, v) in [(0, z[0]), (2, z[2]), (4, z[4]), (8, z[8]), (12, x[0]), (13, x[1])] {
            assert!((v - lift).abs() < 1e-7, "{coupling}: state {i} = {v}");
        }
        for i in [6, 10] {
            assert!(z[i].abs() < 1e-7, "{coupling}: pitch {i} = {}", z[i]);
        }
    }
}
