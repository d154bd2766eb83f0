//! `damper`: the damper characterisation of Fig. 2b, for any damper.

use crate::error::{Error, Result};
use crate::input::Input;
use crate::params::{DAMPER_CURRENTS, DAMPER_FIELDS, DAMPER_VOLTAGES};
use ridelab::damper::DamperModel;
use ridelab::experiments::damper_test::{self, DamperTestResult};
use ridelab::signals::{COIL_CURRENT_A, COIL_VOLTAGE_V, FIELD_KV_MM};
use serde::Serialize;

/// Sinusoidal piston displacement at several frequencies and command levels; `None` keeps the
/// scenario's `[damper_test]`.
#[derive(Debug, Clone, Default)]
pub struct DamperTest {
    /// The levels' fields for an ER damper, kV/mm.
    pub fields_kv_mm: Option<Vec<f64>>,
    /// The levels' coil voltages for an MR damper, V.
    pub voltages_v: Option<Vec<f64>>,
    /// The levels' coil currents for a damper commanded in A (a dyno table's), A.
    pub currents_a: Option<Vec<f64>>,
    /// The excitation frequencies, Hz.
    pub freqs_hz: Option<Vec<f64>>,
    /// The piston displacement amplitude, m.
    pub amplitude_m: Option<f64>,
}

/// The loops and force ranges, serialised as they are, and the damper they are of.
#[derive(Serialize)]
#[serde(transparent)]
pub struct DamperReport {
    /// The experiment's result.
    pub result: DamperTestResult,
    /// The damper tested.
    #[serde(skip)]
    pub damper: DamperModel,
}

impl DamperTest {
    /// Runs the request on `input`.
    pub fn run(&self, input: &Input) -> Result<DamperReport> {
        let p = input.prepare(|_| {})?;
        let damper = p.system.damper;
        let mut cfg = p.scenario.damper_test.clone();
        let unit = damper.command_signal().unit;
        let flags = [
            (&DAMPER_FIELDS, FIELD_KV_MM.unit),
            (&DAMPER_VOLTAGES, COIL_VOLTAGE_V.unit),
            (&DAMPER_CURRENTS, COIL_CURRENT_A.unit),
        ];
        let given = [&self.fields_kv_mm, &self.voltages_v, &self.currents_a];
        let levels = [&mut cfg.fields_kv_mm, &mut cfg.voltages_v, &mut cfg.currents_a];
        for (((arg, wants), given), levels) in flags.iter().zip(given).zip(levels) {
            let Some(given) = given else { continue };
            if unit != *wants {
                let other = flags.iter().find(|(_, u)| *u == unit).map_or_else(
                    || "no levels: it has one command".to_string(),
                    |(a, _)| format!("use {}", a.name(input.caller())),
                );
                return Err(Error::Input(format!(
                    "{} is for a damper commanded in {wants}; the {} damper is commanded in {unit} ({other})",
                    arg.name(input.caller()),
                    damper.kind()
                )));
            }
            levels.clone_from(given);
        }
        if let Some(f) = &self.freqs_hz {
            cfg.freqs_hz.clone_from(f);
        }
        if let Some(a) = self.amplitude_m {
            cfg.amplitude_m = a;
        }
        let result = ridelab::with_damper!(damper, |d| damper_test::run(&d, &cfg))?;
        Ok(DamperReport { result, damper: damper.kind() })
    }
}
