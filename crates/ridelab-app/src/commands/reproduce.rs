//! `reproduce`: every experiment of the paper, an audit of its statements and the design study.

use crate::error::Result;
use crate::input::Input;
use crate::progress::progress_bar;
use ridelab::experiments::reproduce::{self, ReproduceConfig, Reproduction};
use ridelab::optimize::study::{self, Study, StudyConfig};
use ridelab::scenario::Scenario;

/// The whole paper on a scenario.
#[derive(Debug, Clone, Copy, Default)]
pub struct Reproduce {
    /// Shorter runs and a smaller design study, for a first look.
    pub quick: bool,
}

/// Every experiment's result, the audit and the study, with the scenario they ran on.
pub struct ReproduceReport {
    /// The scenario.
    pub scenario: Scenario,
    /// The experiments and the audit.
    pub reproduction: Reproduction,
    /// The design study.
    pub study: Study,
}

impl Reproduce {
    /// Runs the request on `input`, with a progress bar on stderr.
    pub fn run(&self, input: &Input) -> Result<ReproduceReport> {
        let p = input.prepare(|_| {})?;
        let bar = progress_bar(reproduce::STEPS + study::STUDY_STEPS, "reproduce");
        let (cfg, differs) = plan(&p.scenario, self.quick);
        let step = |label: &str| {
            bar.set_message(label.to_string());
            bar.inc(1);
        };
        let reproduction = reproduce::run(&p.system, &cfg, differs, self.quick, &step)?;
        let full = StudyConfig::new(p.scenario.seat.driver_mass_kg);
        let study = study::run(&p.scenario, &if self.quick { full.quick() } else { full }, 0, &step)?;
        bar.finish_and_clear();
        Ok(ReproduceReport { scenario: p.scenario, reproduction, study })
    }
}

/// The scenario's experiment sections as `reproduce` takes them (shortened when `quick`), with
/// the keys whose values then differ from the paper's print.
fn plan(scenario: &Scenario, quick: bool) -> (ReproduceConfig, Vec<String>) {
    let all = ReproduceConfig {
        damper_test: scenario.damper_test.clone(),
        transmissibility: scenario.transmissibility,
        sine: scenario.sine,
        durability: scenario.durability,
        ride: scenario.ride.clone(),
        seat_test: scenario.seat_test,
    };
    let cfg = if quick { all.quick() } else { all };
    let run = Scenario {
        damper_test: cfg.damper_test.clone(),
        transmissibility: cfg.transmissibility,
        sine: cfg.sine,
        durability: cfg.durability,
        ride: cfg.ride.clone(),
        seat_test: cfg.seat_test,
        ..scenario.clone()
    };
    (cfg, run.differs_from_print())
}
