//! The lumped occupants against their own time-domain model, on the published models: a test
//! above both `lumped.rs` and `models.rs`.

use super::fairley_griffin::FairleyGriffinConfig;
use super::interface::{Cushion, Occupant};
use super::lumped::*;
use super::published::{boileau_rakheja, wan_schimmels};
use nalgebra::{Complex, DMatrix, DVector, SVector};

/// The response to a harmonic frame motion under the cushion from the occupant's own
/// derivative (the time-domain model, linear in its state and the frame's motion):
/// X = (jω·I − A)⁻¹·(B_q + jω·B_v), with A and B probed column by column.
fn from_derivative<const S: usize>(
    o: &LumpedOccupant<S>,
    c: &Cushion,
    f: f64,
) -> (Complex<f64>, Option<Complex<f64>>) {
    let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * f);
    let unit = |j: usize| SVector::<f64, S>::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
    let zero = SVector::<f64, S>::zeros();
    let mut m = DMatrix::<Complex<f64>>::zeros(S, S);
    for j in 0..S {
        let (d, _) = o.derivative(&unit(j), 0.0, 0.0, c);
        for i in 0..S {
            m[(i, j)] = -Complex::new(d[i], 0.0);
        }
        m[(j, j)] += jw;
    }
    let (bq, _) = o.derivative(&zero, 1.0, 0.0, c);
    let (bv, _) = o.derivative(&zero, 0.0, 1.0, c);
    let rhs = DVector::from_fn(S, |i, _| Complex::new(bq[i], 0.0) + jw * bv[i]);
    let x = m.lu().solve(&rhs).unwrap();
    (x[0], o.head().map(|h| x[2 * h]))
}

#[test]
fn the_assembled_response_on_the_cushion_is_the_time_domain_models() {
    let c = Cushion { stiffness_n_m: 8228.78, damping_ns_m: 152.8 };
    let fg0 = FairleyGriffinConfig::default().build(50.0).unwrap();
    let fg2 = FairleyGriffinConfig { fixed_fraction: 0.2, ..Default::default() }.build(50.0).unwrap();
    let chain: LumpedOccupant<18> = LumpedOccupant::new(
        "custom",
        &[2.0, 20.0, 15.0, 10.0, 5.0],
        &[
            Link { a: 0, b: 1, k_n_m: 50000.0, c_ns_m: 1000.0 },
            Link { a: 1, b: 2, k_n_m: 30000.0, c_ns_m: 300.0 },
            Link { a: 1, b: 3, k_n_m: 20000.0, c_ns_m: 200.0 },
            Link { a: 3, b: 4, k_n_m: 60000.0, c_ns_m: 100.0 },
        ],
        Some(4),
    )
    .unwrap();
    for f in [0.5, 2.0, 4.5, 9.0, 18.0] {
        let check = |name: &str, (a, ah): (Complex<f64>, Option<Complex<f64>>), r: Response| {
            assert!(
                (a - r.contact).norm() < 1e-9 * r.contact.norm().max(1e-3),
                "{name} at {f} Hz: {a} vs {}",
                r.contact
            );
            if let (Some(h), Some(rh)) = (ah, r.head) {
                assert!((h - rh).norm() < 1e-9 * rh.norm().max(1e-3), "{name} head at {f} Hz: {h} vs {rh}");
            }
        };
        check("fairley-griffin", from_derivative(&fg0, &c, f), fg0.response(f, Support::Cushion(c)).unwrap());
        check(
            "fairley-griffin m0",
            from_derivative(&fg2, &c, f),
            fg2.response(f, Support::Cushion(c)).unwrap(),
        );
        let ws = wan_schimmels();
        check("wan-schimmels", from_derivative(&ws, &c, f), ws.response(f, Support::Cushion(c)).unwrap());
        let br = boileau_rakheja();
        check("boileau-rakheja", from_derivative(&br, &c, f), br.response(f, Support::Cushion(c)).unwrap());
        check("custom tree", from_derivative(&chain, &c, f), chain.response(f, Support::Cushion(c)).unwrap());
    }
}

#[test]
fn a_massless_contact_points_acceleration_is_the_rate_of_its_velocity() {
    let c = Cushion { stiffness_n_m: 8228.78, damping_ns_m: 152.8 };
    let ws = wan_schimmels();
    let s = SVector::<f64, 10>::from_fn(|i, _| 0.01 * ((i * 7 % 5) as f64 - 2.0));
    let (q1, v1, a1) = (0.004, -0.03, 0.8);
    let (ds, _) = ws.derivative(&s, q1, v1, &c);
    let h = 1e-7;
    let (_, va) = ws.contact(&s, q1, v1, &c);
    let (_, vb) = ws.contact(&(s + ds * h), q1 + v1 * h, v1 + a1 * h, &c);
    let fd = (vb - va) / h;
    let got = ws.contact_accel(&ds, v1, a1, &c);
    assert!((got - fd).abs() < 1e-5 * fd.abs().max(1.0), "{got} vs {fd}");
}

#[test]
fn scaling_keeps_the_frequencies_and_bad_models_name_their_key() {
    let ws = wan_schimmels();
    let half = ws.scaled(0.5);
    let (a, b) =
        (ws.response(4.0, Support::RigidSeat).unwrap(), half.response(4.0, Support::RigidSeat).unwrap());
    assert!(
        (a.apparent_mass_kg * 0.5 - b.apparent_mass_kg).norm() < 1e-9
            && (a.head.unwrap() - b.head.unwrap()).norm() < 1e-12
    );
    let e = LumpedOccupant::<18>::new(
        "seat.custom_occupant",
        &[0.0, 10.0, 5.0],
        &[Link { a: 0, b: 1, k_n_m: 1.0, c_ns_m: 1.0 }],
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("seat.custom_occupant.links must be a path from every mass"), "{e}");
    let e = LumpedOccupant::<18>::new(
        "seat.custom_occupant",
        &[0.0, -1.0],
        &[Link { a: 0, b: 1, k_n_m: 1.0, c_ns_m: 1.0 }],
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("seat.custom_occupant.masses_kg[1] must be > 0"), "{e}");
}
