//! `fit` on synthetic seat tests whose true parameters are known: it finds them within its own
//! standard errors, its 95 % intervals cover the truth about 95 % of the time, it flags two keys
//! that act only as their sum, and it refuses what cannot be fitted.

use ridelab::control::ControllerKind;
use ridelab::experiments::validation::{fit, FitConfig, FitKey, FitResult, MeasuredTest, Objective};
use ridelab::scenario::Scenario;

const TRUTH: &[(&str, f64)] = &[("seat.friction.force_n", 45.0), ("damper.ce_ns_m", 1100.0)];

fn test_of(truth: &[(&str, f64)], seed: u64, noise_m_s2: f64) -> MeasuredTest {
    let mut s = Scenario::default();
    s.set_many(truth).unwrap();
    MeasuredTest {
        command: None,
        ..crate::validation::em3_test(&s, ControllerKind::Passive, seed, noise_m_s2)
    }
}

fn fitted(m: &MeasuredTest, keys: &[(&str, f64, f64)], objective: Objective) -> FitResult {
    let keys: Vec<FitKey> = keys.iter().map(|&(k, lo, hi)| FitKey { key: k.into(), lo, hi }).collect();
    let cfg = FitConfig { objective, starts: 0, seed: 1 };
    fit(&Scenario::default(), ControllerKind::Passive, m, &keys, &cfg).unwrap()
}

const KEYS: &[(&str, f64, f64)] = &[("seat.friction.force_n", 0.0, 150.0), ("damper.ce_ns_m", 500.0, 2500.0)];

#[test]
fn two_keys_are_found_within_their_standard_errors_by_either_objective() {
    let m = test_of(TRUTH, 5, 0.05);
    for objective in [Objective::Transmissibility, Objective::Time] {
        let r = fitted(&m, KEYS, objective);
        assert!(r.residual_after < r.residual_before, "{objective:?}: {r:?}");
        for (p, (_, truth)) in r.params.iter().zip(TRUTH) {
            assert!(p.identifiable && !p.at_bound, "{p:?}");
            assert!(
                (p.value - truth).abs() < 3.0 * p.stderr,
                "{objective:?} {}: {} ± {} (truth {truth})",
                p.key,
                p.value,
                p.stderr
            );
            assert!(p.stderr < 0.1 * truth, "{objective:?} {}: ± {} is no fit", p.key, p.stderr);
        }
    }
}

#[test]
fn four_keys_with_noise_are_found_within_their_standard_errors() {
    let truth = [
        ("seat.friction.force_n", 45.0),
        ("damper.ce_ns_m", 1100.0),
        ("seat.k2_n_m", 9000.0),
        ("seat.c2_ns_m", 200.0),
    ];
    let m = test_of(&truth, 9, 0.05);
    let keys = [KEYS[0], KEYS[1], ("seat.k2_n_m", 4000.0, 16000.0), ("seat.c2_ns_m", 50.0, 500.0)];
    let r = fitted(&m, &keys, Objective::Transmissibility);
    for (p, (_, t)) in r.params.iter().zip(truth) {
        assert!(
            p.identifiable && (p.value - t).abs() < 3.0 * p.stderr,
            "{}: {} ± {} (truth {t})",
            p.key,
            p.value,
            p.stderr
        );
    }
    assert_eq!(r.correlation.len(), 4);
    assert!(r
        .correlation
        .iter()
        .enumerate()
        .all(|(i, row)| (row[i] - 1.0).abs() < 1e-9 && row.iter().all(|c| c.abs() <= 1.0 + 1e-9)));
}

#[test]
fn the_95_percent_intervals_cover_the_truth_about_95_percent_of_the_time() {
    let (mut covered, mut total) = (0, 0);
    for seed in 100..140 {
        let r = fitted(&test_of(TRUTH, seed, 0.05), KEYS, Objective::Transmissibility);
        for (p, (_, t)) in r.params.iter().zip(TRUTH) {
            covered += ((p.value - t).abs() <= 1.96 * p.stderr) as usize;
            total += 1;
        }
    }
    let share = covered as f64 / total as f64;
    eprintln!("{covered} of {total} intervals cover the truth");
    assert!((0.85..=0.99).contains(&share), "{covered} of {total} intervals cover the truth");
}

#[test]
fn two_keys_that_act_only_as_their_sum_are_flagged() {
    // k1 = k_s + k_e (Eq. 10): the seat's spring and the damper's gas spring act only as their sum.
    let m = test_of(TRUTH, 5, 0.05);
    let keys = [("seat.ks_n_m", 3000.0, 9000.0), ("damper.ke_n_m", 500.0, 3000.0)];
    let r = fitted(&m, &keys, Objective::Transmissibility);
    assert!(r.params.iter().all(|p| !p.identifiable && p.stderr.is_infinite()), "{:?}", r.params);
    assert!(r.singular_values[1] < 1e-3 * r.singular_values[0], "{:?}", r.singular_values);
}

#[test]
fn what_cannot_be_fitted_is_refused_naming_it() {
    let m = test_of(TRUTH, 5, 0.05);
    let cfg = FitConfig { objective: Objective::Transmissibility, starts: 0, seed: 1 };
    let run = |key: &str, lo: f64, hi: f64| {
        fit(&Scenario::default(), ControllerKind::Passive, &m, &[FitKey { key: key.into(), lo, hi }], &cfg)
            .unwrap_err()
            .to_string()
    };
    let e = run("control.controller", 0.0, 1.0);
    assert!(e.contains("control.controller") && e.contains("numeric"), "{e}");
    let e = run("seat.k2_n_m", 9000.0, 4000.0);
    assert!(e.contains("seat.k2_n_m") && e.contains("LO < HI"), "{e}");
    let e = run("seat.k2_n_m", 10000.0, 16000.0);
    assert!(e.contains("seat.k2_n_m") && e.contains("8228.78"), "the start outside the bounds: {e}");
    assert!(run("seat.nope", 0.0, 1.0).contains("seat.nope"));
}
