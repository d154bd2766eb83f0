//! Every controller, over a random platform excitation: the damper never puts energy in and the
//! field never leaves the amplifier's range.

use rand::{RngExt, SeedableRng};
use ridelab::control::ControllerKind;
use ridelab::damper::{Damper, Stroke};
use ridelab::sim::{ClosedLoop, PlatformMotion, Prescribed, SeatOn};
use ridelab::System;
use std::f64::consts::PI;

/// A random multisine floor: 12 components between 0.5 and 8 Hz, random phases.
fn random_floor(seed: u64) -> impl Fn(f64) -> PlatformMotion + Copy {
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(seed);
    let mut comps = [(0.0, 0.0, 0.0); 12];
    for c in comps.iter_mut() {
        *c = (
            rng.random_range(0.002..0.008),
            2.0 * PI * rng.random_range(0.5..8.0),
            rng.random_range(0.0..2.0 * PI),
        );
    }
    move |t: f64| {
        let mut m = PlatformMotion::default();
        for &(a, w, p) in &comps {
            let (s, c) = (w * t + p).sin_cos();
            m.q0_m += a * s;
            m.v0_m_s += a * w * c;
            m.a0_m_s2 -= a * w * w * s;
        }
        m
    }
}

#[test]
fn no_controller_puts_energy_in_and_fields_stay_in_range() {
    let system = System::default();
    let damper = system.er_damper;
    for kind in ControllerKind::ALL {
        for seed in [1, 2] {
            let floor = random_floor(seed);
            let plant = SeatOn { base: Prescribed { motion: floor }, seat: system.er_seat() };
            let ctl = system.controller(kind).unwrap();
            let mut lp = ClosedLoop::new(plant, ctl, 1e-3, 1000.0).unwrap();
            let (mut dissipated, mut active_steps) = (0.0, 0usize);
            for i in 0..20_000 {
                let t = i as f64 * 1e-3;
                let x = lp.plant.seat.paper_state(&lp.state().seat);
                let v_rel = x[2] - floor(t).v0_m_s;
                lp.step();
                let a = *lp.actuation();
                assert!((0.0..=damper.field_max_kv_mm).contains(&a.applied), "{kind}: field {}", a.applied);
                assert!(
                    a.force_n * v_rel >= 0.0,
                    "{kind}: commanded force {} against v_rel {v_rel}",
                    a.force_n
                );
                // The force the held field adds in the damper at the sample's velocity.
                let held = damper.controllable_force_n(
                    lp.damper_state(),
                    Stroke { x_m: 0.0, v_m_s: v_rel },
                    a.applied,
                );
                let p = held * v_rel;
                assert!(p >= 0.0, "{kind}: the held field adds {held} N against {v_rel} m/s");
                dissipated += p * 1e-3;
                if a.applied > 0.0 {
                    active_steps += 1;
                }
            }
            assert!(lp.is_finite());
            if kind != ControllerKind::Passive {
                assert!(active_steps > 100 && dissipated > 0.0, "{kind} never acted");
            }
        }
    }
}
