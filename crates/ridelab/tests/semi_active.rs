//! Every controller, over a random platform excitation: the damper never puts energy in and the
//! field never leaves the amplifier's range.

use rand::{RngExt, SeedableRng};
use ridelab::control::{AnyController, ControllerKind, SemiActiveActuator};
use ridelab::scenario::Scenario;
use ridelab::seat::SeatState;
use ridelab::sim::{er_force, ClosedLoop, PlatformMotion, SeatOnPlatform};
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
    let scenario = Scenario::default();
    let damper = scenario.damper_model();
    for kind in ControllerKind::ALL {
        for seed in [1, 2] {
            let floor = random_floor(seed);
            let plant = SeatOnPlatform { seat: scenario.seat_actual(), damper, platform: floor };
            let ctl = AnyController::build(kind, &scenario).unwrap();
            let mut lp =
                ClosedLoop::new(plant, ctl, SemiActiveActuator::new(damper, 0.0), 1e-3, 1000.0).unwrap();
            let mut x = SeatState::zeros();
            let (mut dissipated, mut active_steps) = (0.0, 0usize);
            for i in 0..20_000 {
                let t = i as f64 * 1e-3;
                let v_rel = x[2] - floor(t).v0_m_s;
                x = lp.step(t, &x);
                let a = *lp.actuation();
                assert!(
                    (0.0..=damper.field_max_kv_mm).contains(&a.field_kv_mm),
                    "{kind}: field {}",
                    a.field_kv_mm
                );
                assert!(
                    a.force_n * v_rel >= 0.0,
                    "{kind}: commanded force {} against v_rel {v_rel}",
                    a.force_n
                );
                // The force the damper produced at the sample: F_ER(E)·sgn(v_rel).
                let p = er_force(&damper, a.field_kv_mm, v_rel) * v_rel;
                assert!(p >= 0.0);
                dissipated += p * 1e-3;
                if a.field_kv_mm > 0.0 {
                    active_steps += 1;
                }
            }
            assert!(x.iter().all(|v| v.is_finite()));
            if kind != ControllerKind::Passive {
                assert!(active_steps > 100 && dissipated > 0.0, "{kind} never acted");
            }
        }
    }
}
