//! `seat-test`: SEAT (ISO 10326-1) and the damping test (ISO 7096 5.5) of the seat-test standards.

use crate::error::Result;
use crate::groups::Control;
use crate::input::Input;
use crate::params::{DAMPING_LIMIT, SEAT_LIMIT, SEAT_TEST_DURATION, SEED};
use crate::progress::progress_bar;
use ridelab::control::ControllerKind;
use ridelab::experiments::seat_test::{self, Acceptance, SeatTestPlan, SeatTestResult};
use ridelab::test_input::SpectralClass;
use serde::{Serialize, Serializer};

/// SEAT on a class's test input for the light and heavy test persons (or one driver mass), and
/// the damping test at resonance.
#[derive(Debug, Clone)]
pub struct SeatTest {
    /// The input class.
    pub class: SpectralClass,
    /// The controller and, if given, the one test person's mass.
    pub control: Control,
    /// The length of each run, s (`seat_test.duration_s`).
    pub duration_s: Option<f64>,
    /// The seed of the first run (`ride.seed`).
    pub seed: Option<u64>,
    /// The acceptance value of SEAT.
    pub seat_limit: Option<f64>,
    /// The acceptance value of the damping test's peak transmissibility.
    pub damping_limit: Option<f64>,
}

/// The test's result and its pass/fail against the limits given.
pub struct SeatTestReport {
    /// The experiment's result.
    pub result: SeatTestResult,
    /// Pass or fail against the limits given.
    pub acceptance: Acceptance,
}

impl SeatTest {
    /// Runs the request on `input`, with a progress bar on stderr.
    pub fn run(&self, input: &Input) -> Result<SeatTestReport> {
        let p = input.prepare(|s| {
            s.param(&SEAT_TEST_DURATION, self.duration_s).param(&SEED, self.seed).with(&self.control);
        })?;
        for (arg, v) in [(&SEAT_LIMIT, self.seat_limit), (&DAMPING_LIMIT, self.damping_limit)] {
            if let Some(v) = v {
                ridelab::error::require_positive(arg.name(input.caller()), v)?;
            }
        }
        let (scenario, system) = (&p.scenario, &p.system);
        let kind = scenario.control.controller;
        let cfg = scenario.seat_test;
        let masses = match self.control.driver_mass_kg {
            Some(m) => vec![m],
            None => vec![cfg.light_mass_kg, cfg.heavy_mass_kg],
        };
        let controllers = if kind == ControllerKind::Passive { 1 } else { 2 };
        let bar =
            progress_bar((controllers * (masses.len() * cfg.runs + cfg.damping_points)) as u64, "seat test");
        let plan =
            SeatTestPlan { cfg, seed: scenario.ride.seed, travel_limit_m: scenario.ride.travel_limit_m };
        let (input_summary, results) =
            seat_test::seat_values(system, &self.class, kind, &masses, &plan, &|| bar.inc(1))?;
        let damping = seat_test::damping_test(system, kind, &plan, &|| bar.inc(1))?;
        bar.finish_and_clear();
        let result = SeatTestResult {
            controller: kind.name().to_string(),
            occupant: scenario.seat.occupant.to_string(),
            input: input_summary,
            masses: results,
            damping_test: damping,
        };
        let acceptance = result.acceptance(self.seat_limit, self.damping_limit);
        Ok(SeatTestReport { result, acceptance })
    }
}

impl Serialize for SeatTestReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let mut summary = serde_json::to_value(&self.result).map_err(S::Error::custom)?;
        summary["acceptance"] = serde_json::to_value(self.acceptance).map_err(S::Error::custom)?;
        summary.serialize(s)
    }
}
