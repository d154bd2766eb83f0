//! Every damper model on the seat: net work absorbed over every closed cycle at every admissible
//! constant command, convergence of the seat with the stiff MR damper as the step shrinks, and
//! every controller running through the semi-active stage on every damper.

use ridelab::control::ControllerKind;
use ridelab::damper::{DamperModel, TableConfig, TanhConfig};
use ridelab::experiments::damper_test;
use ridelab::scenario::sections::DamperTestConfig;
use ridelab::scenario::Scenario;

/// A made-up tanh set for the tests only (not a calibration).
fn tanh_set() -> TanhConfig {
    toml::from_str(include_str!("../data/mr_tanh_test.toml")).unwrap()
}

/// The made-up MR damper's dyno table of tests/data (currents 0, 0.5 and 1 A).
pub fn table_set() -> TableConfig {
    TableConfig {
        file: concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/damper_table_mr.csv").into(),
        command_signal: Some("current_a".into()),
        command_unit: Some("A".into()),
        table: None,
    }
}

fn scenario(model: DamperModel) -> Scenario {
    let mut s = Scenario::default();
    s.damper.model = model;
    s.damper.mr_tanh = Some(tanh_set());
    s.damper.table = Some(table_set());
    s
}

#[test]
fn every_model_absorbs_net_work_over_every_cycle_at_every_constant_command() {
    let cfg = DamperTestConfig {
        amplitude_m: 0.01,
        freqs_hz: vec![0.5, 2.0, 6.0],
        fields_kv_mm: vec![0.0, 1.0, 2.5, 5.0],
        voltages_v: vec![0.0, 0.5, 1.0, 2.0],
        currents_a: vec![0.0, 0.25, 0.5, 1.0],
        samples_per_cycle: 1000,
        cycles: 3,
    };
    for model in DamperModel::ALL {
        let system = scenario(model).system().unwrap();
        let r = ridelab::with_damper!(system.damper, |d| damper_test::run(&d, &cfg)).unwrap();
        assert!(!r.peaks.is_empty());
        for p in &r.peaks {
            assert!(
                p.loop_energy_j > 0.0,
                "{model} at {} {}, {} Hz: {} J",
                p.command,
                r.command_unit,
                p.freq_hz,
                p.loop_energy_j
            );
        }
    }
}

/// The cushion acceleration of the seat with `model` under `kind` on a 2 Hz, 10 mm floor sine,
/// sampled every 1 ms from 2 s to 4 s, at the integration step `dt_s`.
fn cushion_history(model: DamperModel, kind: ControllerKind, dt_s: f64) -> Vec<f64> {
    let mut s = scenario(model);
    s.sim.dt_s = dt_s;
    s.control.sample_rate_hz = 500.0;
    let system = s.system().unwrap();
    let mut block = system.seat_block(kind).unwrap();
    let w = 2.0 * std::f64::consts::PI * 2.0;
    let mut out = Vec::new();
    for k in 0..4000 {
        let t = k as f64 * 1e-3;
        block.set("floor_m", 0.01 * (w * t).sin()).unwrap();
        block.set("floor_velocity_m_s", 0.01 * w * (w * t).cos()).unwrap();
        block.step(1e-3).unwrap();
        if k >= 2000 {
            out.push(block.get("cushion_accel_m_s2").unwrap());
        }
    }
    out
}

#[test]
fn the_seat_with_the_spencer_damper_converges_as_the_step_shrinks() {
    // The reference at 0.05 ms; the cushion acceleration at 1 ms within 1 % (r.m.s. of the
    // difference over the reference's r.m.s.), and closer at 0.5 ms.
    let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
    for kind in [ControllerKind::Passive, ControllerKind::Constant, ControllerKind::Skyhook] {
        let fine = cushion_history(DamperModel::MrSpencer, kind, 5e-5);
        let err = |dt: f64| {
            let h = cushion_history(DamperModel::MrSpencer, kind, dt);
            let d: Vec<f64> = h.iter().zip(&fine).map(|(a, b)| a - b).collect();
            rms(&d) / rms(&fine)
        };
        let (e1, e05) = (err(1e-3), err(5e-4));
        assert!(e1 < 0.01, "{kind}: relative error {e1} at 1 ms");
        assert!(e05 < e1, "{kind}: {e05} at 0.5 ms is not below {e1} at 1 ms");
    }
}

#[test]
fn every_controller_runs_on_every_damper_and_stays_finite() {
    for model in DamperModel::ALL {
        for kind in ControllerKind::ALL {
            let h = cushion_history(model, kind, 1e-3);
            assert!(h.iter().all(|v| v.is_finite()), "{model} {kind}");
            let peak = h.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            // A 2 Hz, 10 mm floor is 1.6 m/s² peak: no seat amplifies it tenfold.
            assert!(peak < 16.0, "{model} {kind}: {peak} m/s²");
        }
    }
}

#[test]
fn a_tanh_damper_without_parameters_is_an_error_naming_the_section() {
    let mut s = Scenario::default();
    s.damper.model = DamperModel::MrTanh;
    let e = s.system().unwrap_err().to_string();
    assert!(e.starts_with("damper.mr_tanh must be given"), "{e}");
    let e = Scenario::from_toml_str("[damper]\nmodel = \"mr-x\"\n", "s.toml").unwrap_err().to_string();
    assert!(e.contains("mr-x"), "{e}");
}
