//! `validate`: the scenario's seat against a measured seat test (floor and cushion
//! accelerations), by [`ridelab::experiments::validation`].

use crate::columns::Columns;
use crate::error::{Error, Result};
use crate::groups::Control;
use crate::input::Input;
use crate::params::{HIGHPASS, MIN_COHERENCE, SEGMENT};
use ridelab::control::ControllerKind;
use ridelab::experiments::validation::{self, Comparison, DrivenFloor, MeasuredTest, Prediction};
use ridelab::scenario::sections::ValidationConfig;
use serde::{Serialize, Serializer};

/// The column of the floor (platform) acceleration, m/s².
pub const FLOOR_ACCEL: &str = "floor_accel_m_s2";
/// The column of the seat (cushion) acceleration, m/s² (the signal table's name).
pub const CUSHION_ACCEL: &str = "cushion_accel_m_s2";
/// The optional column of a measured floor displacement, m.
pub const FLOOR_M: &str = "floor_m";
/// The optional column of a measured suspension travel, m.
pub const TRAVEL_M: &str = "travel_m";

/// The comparison of the scenario's seat with a measured test.
#[derive(Debug, Clone, Default)]
pub struct Validate {
    /// The controller (a logged command column replaces it) and the driver.
    pub control: Control,
    /// `validate.highpass_hz`.
    pub highpass_hz: Option<f64>,
    /// `validate.segment_s`.
    pub segment_s: Option<f64>,
    /// `validate.min_coherence`.
    pub min_coherence: Option<f64>,
}

/// What `validate` found, with the signals behind it.
pub struct ValidateReport {
    /// The scenario's controller (not run where the measurement's command is replayed).
    pub kind: ControllerKind,
    /// Where the model's floor came from.
    pub floor: &'static str,
    /// The section used.
    pub cfg: ValidationConfig,
    /// The measurement.
    pub measured: MeasuredTest,
    /// The floor the model was driven with and the measured signals in its band.
    pub driven: DrivenFloor,
    /// The prediction.
    pub prediction: Prediction,
    /// The comparison.
    pub comparison: Comparison,
}

/// The measured test in `data`: `time_s`, [`FLOOR_ACCEL`], [`CUSHION_ACCEL`], and where present
/// [`FLOOR_M`], [`TRAVEL_M`] and the column of the damper's command signal `command`.
pub fn measured_test(data: &dyn Columns, command: &str) -> Result<MeasuredTest> {
    let rate = data.uniform_rate("time_s")?;
    let optional = |name: &str| -> Result<Option<Vec<f64>>> {
        if data.has(name) {
            Ok(Some(data.column(name)?.to_vec()))
        } else {
            Ok(None)
        }
    };
    Ok(MeasuredTest {
        dt_s: 1.0 / rate,
        floor_accel_m_s2: data.column(FLOOR_ACCEL)?.to_vec(),
        cushion_accel_m_s2: data.column(CUSHION_ACCEL)?.to_vec(),
        floor_m: optional(FLOOR_M)?,
        travel_m: optional(TRAVEL_M)?,
        command: optional(command)?.map(|c| (command.to_string(), c)),
    })
}

impl Validate {
    /// The settings of the request.
    pub(crate) fn settings(&self, s: &mut crate::Settings) {
        s.with(&self.control)
            .param(&HIGHPASS, self.highpass_hz)
            .param(&SEGMENT, self.segment_s)
            .param(&MIN_COHERENCE, self.min_coherence);
    }

    /// Compares the scenario of `input` with the measured test in `data`.
    pub fn run(&self, input: &Input, data: &dyn Columns) -> Result<ValidateReport> {
        let p = input.prepare(|s| self.settings(s))?;
        let (system, cfg) = (&p.system, p.scenario.validate);
        let by = |error| Error::By { by: data.source().to_string(), error };
        let measured = measured_test(data, system.damper.command_signal().name)?;
        let driven = validation::driven_floor(&measured, &cfg).map_err(by)?;
        let kind = p.scenario.control.controller;
        let prediction =
            validation::predict(system, system.controller(kind)?, &measured, &driven).map_err(by)?;
        let comparison = validation::compare(&measured, &driven, &prediction, &cfg).map_err(by)?;
        Ok(ValidateReport {
            kind,
            floor: if measured.floor_m.is_some() { FLOOR_M } else { FLOOR_ACCEL },
            cfg,
            measured,
            driven,
            prediction,
            comparison,
        })
    }
}

/// What drove the damper in a replay of `measured`: the controller `kind`, or the measured
/// command where it has one.
pub fn driven_by(measured: &MeasuredTest, kind: ControllerKind) -> String {
    match &measured.command {
        Some((c, _)) => format!("the measured {c}, replayed"),
        None => kind.name().to_string(),
    }
}

impl ValidateReport {
    /// What drove the damper: the controller's name, or the logged command's column.
    pub fn controller(&self) -> String {
        driven_by(&self.measured, self.kind)
    }

    /// The summary (`--json`).
    pub fn summary(&self) -> serde_json::Value {
        let mut v = serde_json::to_value(&self.comparison).unwrap_or_default();
        v["controller"] = self.controller().into();
        v["command_replayed"] = self.measured.command.as_ref().map(|(c, _)| c.clone()).into();
        v["floor_from"] = self.floor.into();
        v["sample_rate_hz"] = self.measured.fs_hz().into();
        v["duration_s"] = (self.measured.len() as f64 * self.measured.dt_s).into();
        v["model_step_s"] = self.prediction.model_step_s.into();
        v["highpass_hz"] = self.cfg.highpass_hz.into();
        v["segment_s"] = self.cfg.segment_s.into();
        v["min_coherence"] = self.cfg.min_coherence.into();
        v["settle_s"] = self.cfg.settle_s.into();
        v["method"] = METHOD.into();
        v
    }
}

/// How the comparison is made, in one sentence for the summary.
pub const METHOD: &str = "floor from the measured acceleration integrated in the frequency domain through a zero-phase \
high-pass (|2nd-order Butterworth|², as filtfilt) at highpass_hz, or from floor_m through the same high-pass; the model \
driven with it interpolated at its RK4 stage times; the measured and predicted cushion through the same high-pass; \
H1 = G_xy/G_xx and coherence by Welch (Hann, 50 % overlap, segment_s), both referenced to the floor the model was driven \
with; SEAT = a_w(cushion)/a_w(floor), Wk; the first settle_s left out";

impl Serialize for ValidateReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.summary().serialize(s)
    }
}
