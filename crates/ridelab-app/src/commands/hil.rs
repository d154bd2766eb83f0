//! `hil`: hardware in the loop, the truck in real time against a seat rig (simulated or over the
//! rig protocol). In two steps, so that the caller can make the rig and the log from the built
//! models: [`Hil::prepare`], then [`HilSetup::run`].

use super::ride::Profiles;
use crate::error::{Error, Result};
use crate::groups::{Control, Road};
use crate::input::Input;
use crate::params::{Caller, HIL_PIN_CPU, HIL_RIG, HIL_RT_PRIORITY, HIL_WATCHDOG, RIG_RATE};
use ridelab::road::MeasuredProfile;
use ridelab::scenario::Scenario;
use ridelab::System;
use ridelab_hil::hil::{self, HilOptions, HilReport, RideInput, TickLog};
use ridelab_hil::rig::Rig;
use ridelab_hil::{error::HilOption, HilError};
use serde::{Serialize, Serializer};
use std::sync::atomic::AtomicBool;

/// A HIL run: the ride, the controller and the loop's options.
#[derive(Debug, Clone, Default)]
pub struct Hil {
    /// The controller and driver.
    pub control: Control,
    /// The road, speed, duration and seed.
    pub road: Road,
    /// The loop's rate, watchdog, state source, CPU and priority.
    pub options: HilOptions,
}

/// The run's models and options, checked, before the rig is made.
pub struct HilSetup {
    /// The scenario as run.
    pub scenario: Scenario,
    /// Its models (the rig's seat is made from them).
    pub system: System,
    /// The loop's options.
    pub options: HilOptions,
    caller: Caller,
    profile: Option<MeasuredProfile>,
}

/// The loop's report and the fault that ended it, if one did (its log is complete up to it).
pub struct HilOutcome {
    /// The report.
    pub report: HilReport,
    /// The fault, or the interrupt, that ended the run early.
    pub failure: Option<HilError>,
}

/// `e` with the loop's options named as `caller` names them.
pub fn named(e: HilError, caller: Caller) -> Error {
    match e {
        HilError::InvalidOption { option, problem } => {
            let name = match option {
                HilOption::RateHz => RIG_RATE.name(caller),
                HilOption::WatchdogPeriods => HIL_WATCHDOG.name(caller),
                HilOption::RtPriority => HIL_RT_PRIORITY.name(caller),
                HilOption::PinCpu => HIL_PIN_CPU.name(caller),
                HilOption::RigAddress => match caller {
                    Caller::Cli => "--rig udp://ADDRESS:",
                    Caller::Python => HIL_RIG.python,
                },
            };
            Error::Input(format!("{name} {problem}"))
        }
        e => Error::Input(e.to_string()),
    }
}

impl Hil {
    /// Applies the request to `input`, checks the options and reads a `file:` road (`profiles`).
    pub fn prepare(&self, input: &Input, profiles: Profiles) -> Result<HilSetup> {
        let p = input.prepare(|s| {
            s.with(&self.road).with(&self.control);
        })?;
        let caller = input.caller();
        self.options.validate().map_err(|e| named(e, caller))?;
        let profile = profiles(&p.scenario.ride.road_and_speed(&p.system.roads)?.0).map_err(Error::Input)?;
        Ok(HilSetup { scenario: p.scenario, system: p.system, options: self.options, caller, profile })
    }
}

impl HilSetup {
    /// The loop's ticks: the run-in, the evaluated ride and the fail-safe ramp.
    pub fn ticks(&self) -> usize {
        let ride = &self.scenario.ride;
        ((ride.warmup_s + ride.duration_s + self.options.ramp_s) * self.options.rate_hz).ceil() as usize + 1
    }

    /// Runs the loop against `rig` until the ride ends, a fault or `interrupt`; `on_tick` sees every
    /// tick (it must not block: it runs inside the real-time loop).
    pub fn run(
        &self,
        rig: &mut dyn Rig,
        interrupt: &AtomicBool,
        on_tick: &mut dyn FnMut(&TickLog),
    ) -> Result<HilOutcome> {
        let controller = self.system.controller(self.scenario.control.controller)?;
        let ride = RideInput { cfg: &self.scenario.ride, profile: self.profile.as_ref() };
        let (report, failure) =
            hil::run(&self.system, ride, controller, rig, &self.options, interrupt, on_tick)
                .map_err(|e| named(e, self.caller))?;
        Ok(HilOutcome { report, failure })
    }
}

impl Serialize for HilOutcome {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let mut summary = serde_json::to_value(&self.report).map_err(S::Error::custom)?;
        if let Some(r) = &self.report.ride {
            summary["cushion"] = serde_json::to_value(r.cushion).map_err(S::Error::custom)?;
        }
        summary.serialize(s)
    }
}
