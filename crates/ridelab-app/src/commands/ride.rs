//! `ride`: the truck with the seat over a road, judged by ISO 2631 (Fig. 11).

use crate::error::{Error, Result};
use crate::groups::{Control, Road};
use crate::input::Input;
use crate::params::HISTORY;
use ridelab::control::ControllerKind;
use ridelab::ride::{self, RideConfig, RideResult};
use ridelab::road::{MeasuredProfile, RoadSpec};
use serde::{Serialize, Serializer};

/// Where a `file:` road's profile comes from: the command line reads its CSV; a caller without
/// files refuses it. The error text names the file and the problem.
pub type Profiles<'a> = &'a dyn Fn(&RoadSpec) -> std::result::Result<Option<MeasuredProfile>, String>;

/// One ride, and optionally a second controller on the same road.
#[derive(Debug, Clone, Default)]
pub struct Ride {
    /// The controller and driver.
    pub control: Control,
    /// The road, speed, duration, seed and weighting method.
    pub road: Road,
    /// A second controller on the same road.
    pub compare: Option<ControllerKind>,
    /// Keep every N-th step of the time histories (0: none; `ride.history_decimation`).
    pub history_decimation: Option<usize>,
    /// Add the passive linear seat's cushion r.m.s. from the frequency domain.
    pub prediction: bool,
}

/// The ride (and the compared one) with the settings it ran with.
pub struct RideReport {
    /// The ride of the request's controller.
    pub main: RideResult,
    /// The ride of `compare`, on the same road.
    pub compare: Option<RideResult>,
    /// When asked for, the passive prediction, m/s² (`None` inside for a road it cannot predict).
    pub passive_prediction_rms_m_s2: Option<Option<f64>>,
    /// The ride's settings as run.
    pub config: RideConfig,
}

impl Ride {
    /// Runs the request on `input`; `profiles` reads a `file:` road.
    pub fn run(&self, input: &Input, profiles: Profiles) -> Result<RideReport> {
        let p = input.prepare(|s| {
            s.with(&self.road).param(&HISTORY, self.history_decimation).with(&self.control);
        })?;
        let (system, cfg) = (&p.system, &p.scenario.ride);
        let (spec, _) = cfg.road_and_speed(&system.roads)?;
        let profile = profiles(&spec).map_err(Error::Input)?;
        let (spec, road) = ride::RideRoad::plan(system, cfg, profile.as_ref())?;
        let run = |kind| ride::run(system, cfg, system.controller(kind)?, &spec, &road);
        let main = run(p.scenario.control.controller)?;
        let compare = self.compare.map(run).transpose()?;
        let passive_prediction_rms_m_s2 =
            if self.prediction { Some(ride::passive_cushion_rms_prediction(system, cfg)?) } else { None };
        Ok(RideReport { main, compare, passive_prediction_rms_m_s2, config: cfg.clone() })
    }
}

impl Serialize for RideReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let mut summary = serde_json::to_value(&self.main.summary).map_err(S::Error::custom)?;
        if let Some(o) = &self.compare {
            summary["compare"] = serde_json::to_value(&o.summary).map_err(S::Error::custom)?;
        }
        if let Some(p) = self.passive_prediction_rms_m_s2 {
            summary["passive_prediction_rms_m_s2"] = serde_json::json!(p);
        }
        summary.serialize(s)
    }
}
