//! The model against a measured seat test: a synthetic test of a known seat, validated with
//! that seat and with another, through the whole pipeline (integration of the floor, the
//! interpolated platform, H1 and coherence, SEAT, nrmse).

use ridelab::control::ControllerKind;
use ridelab::experiments::validation::{
    compare, driven_floor, predict, synthetic_test, Comparison, MeasuredTest, SyntheticTest,
};
use ridelab::scenario::sections::ValidationConfig;
use ridelab::scenario::Scenario;
use ridelab::test_input::SpectralClass;

/// 40 s of EM3 at 500 Hz on the seat of `s` under `kind`, with `noise_m_s2` on each acceleration.
pub fn em3_test(s: &Scenario, kind: ControllerKind, seed: u64, noise_m_s2: f64) -> MeasuredTest {
    let system = s.system().unwrap();
    let t = SyntheticTest {
        class: SpectralClass::by_name("EM3").unwrap(),
        duration_s: 40.0,
        sample_interval_s: 2e-3,
        noise_m_s2,
        seed,
    };
    synthetic_test(&system, system.controller(kind).unwrap(), &t).unwrap()
}

fn measured(keys: &[(&str, &str)], kind: ControllerKind, noise_m_s2: f64) -> MeasuredTest {
    let mut s = Scenario::default();
    s.set_many(keys).unwrap();
    em3_test(&s, kind, 11, noise_m_s2)
}

fn validated(m: &MeasuredTest, keys: &[(&str, &str)], kind: ControllerKind) -> Comparison {
    let mut s = Scenario::default();
    s.set_many(keys).unwrap();
    let system = s.system().unwrap();
    let cfg = ValidationConfig::default();
    let floor = driven_floor(m, &cfg).unwrap();
    let p = predict(&system, system.controller(kind).unwrap(), m, &floor).unwrap();
    compare(m, &floor, &p, &cfg).unwrap()
}

const FRICTION: &[(&str, &str)] = &[("seat.friction.force_n", "60"), ("damper.ce_ns_m", "1100")];

#[test]
fn the_model_that_made_a_test_predicts_it_and_another_does_not() {
    let mut m = measured(FRICTION, ControllerKind::Passive, 0.0);
    m.command = None;
    let same = validated(&m, FRICTION, ControllerKind::Passive);
    // What differs is the band (the high-pass at 0.3 Hz of the floor the model is driven with)
    // and the floor's interpolation between 2 ms samples.
    assert!(same.nrmse < 0.03, "nrmse {}", same.nrmse);
    assert!(same.correlation > 0.999, "correlation {}", same.correlation);
    assert!(
        (same.seat_value.predicted / same.seat_value.measured - 1.0).abs() < 0.01,
        "{:?}",
        same.seat_value
    );
    assert!(same.transmissibility.relative_error_rms < 0.03, "{}", same.transmissibility.relative_error_rms);
    // Friction's output that is not linear in the floor lowers the coherence above ≈ 4 Hz,
    // where the seat isolates: about 30 coherent bins of 0.125 Hz below.
    assert!(same.transmissibility.scored.iter().filter(|s| **s).count() > 25);
    assert!(same.travel_nrmse.unwrap() < 0.05, "travel {:?}", same.travel_nrmse);
    let paper = validated(&m, &[], ControllerKind::Passive);
    assert!(paper.nrmse > 5.0 * same.nrmse, "the paper's ideal seat: {} against {}", paper.nrmse, same.nrmse);
    assert!(paper.transmissibility.relative_error_rms > 5.0 * same.transmissibility.relative_error_rms);
}

#[test]
fn sensor_noise_lowers_the_coherence_and_is_not_scored_where_it_dominates() {
    let m = measured(&[], ControllerKind::Passive, 0.3);
    let c = validated(&MeasuredTest { command: None, ..m }, &[], ControllerKind::Passive);
    let t = &c.transmissibility;
    let low = t.coherence.iter().zip(&t.scored).filter(|(g, s)| **g < 0.8 && !**s).count();
    assert!(low > 0, "0.3 m/s² of noise leaves some bins incoherent");
    assert!(t.coherence.iter().zip(&t.scored).all(|(g, s)| *s == (*g >= 0.8) || t.freq_hz.is_empty()));
    // The noise is in the measured cushion, not in the prediction: nrmse ≈ noise / signal.
    assert!(c.nrmse > 0.05 && c.nrmse < 1.0, "nrmse {}", c.nrmse);
    assert!(
        c.transmissibility.relative_error_rms < 0.1,
        "the coherent bins still agree: {}",
        t.relative_error_rms
    );
}

#[test]
fn a_logged_command_replayed_predicts_a_controlled_seat_without_its_controller() {
    let m = measured(&[], ControllerKind::Skyhook, 0.0);
    let replayed = validated(&m, &[], ControllerKind::Passive);
    let passive = validated(&MeasuredTest { command: None, ..m.clone() }, &[], ControllerKind::Passive);
    assert!(replayed.nrmse < 0.1, "replayed skyhook field: {}", replayed.nrmse);
    assert!(
        passive.nrmse > 2.0 * replayed.nrmse,
        "passive {} against replayed {}",
        passive.nrmse,
        replayed.nrmse
    );
}

#[test]
fn a_short_record_and_an_interval_that_is_not_whole_steps_are_refused_naming_them() {
    let m = measured(&[], ControllerKind::Passive, 0.0);
    let cfg = ValidationConfig { segment_s: 12.0, ..Default::default() };
    let floor = driven_floor(&m, &cfg).unwrap();
    let system = ridelab::System::default();
    let p = predict(&system, system.controller(ControllerKind::Passive).unwrap(), &m, &floor).unwrap();
    let e = compare(&m, &floor, &p, &cfg).unwrap_err().to_string();
    assert!(e.contains("four segments") && e.contains("validate.segment_s = 12"), "{e}");
    let odd = MeasuredTest { dt_s: 1.5e-3, ..m };
    let floor = driven_floor(&odd, &ValidationConfig::default()).unwrap();
    let e = predict(&system, system.controller(ControllerKind::Passive).unwrap(), &odd, &floor)
        .unwrap_err()
        .to_string();
    assert!(e.contains("time_s") && e.contains("sim.dt_s=0.00075"), "{e}");
}

#[test]
fn the_repositorys_example_test_is_what_its_script_makes() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/data/seat_test_measured.csv");
    let file = ridelab::table_file::Table::read(std::path::Path::new(path)).unwrap();
    let m = ridelab::experiments::validation::example_seat_test().unwrap();
    let travel = m.travel_m.as_deref().unwrap();
    assert_eq!(file.column("time_s").unwrap().len(), m.len());
    for (name, made, printed) in [
        ("floor_accel_m_s2", &m.floor_accel_m_s2[..], 5e-6),
        ("cushion_accel_m_s2", &m.cushion_accel_m_s2[..], 5e-6),
        ("travel_m", travel, 5e-8),
    ] {
        let read = file.column(name).unwrap();
        let worst = read.iter().zip(made).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(worst <= printed * 1.0001, "{name}: {worst} beyond the printed precision {printed}");
    }
}
