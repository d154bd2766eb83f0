//! `comfort`: ISO 2631-1 of measured accelerations over a working day (A(8), daily VDV, EU
//! 2002/44/EC), the withdrawn ISO 2631 boundaries, and ISO 2631-5:2018's spine dose.

use crate::error::{Error, Result};
use ridelab::comfort::assess::{assess, AssessOptions, Assessment, Axis};
use ridelab::comfort::fdp::Boundary;
use ridelab::comfort::{EuExposure, Sex, SpineDose, SpinePerson, Weighting};
use serde::{Serialize, Serializer};
use serde_json::json;

/// One record of the day: its axes, sampled uniformly, and its daily exposure.
pub struct ComfortRecord<'a> {
    /// Where it came from (a file's path), for errors and the summary.
    pub source: String,
    /// Its daily exposure, h.
    pub exposure_h: f64,
    /// Its sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Its axes: the axis, the acceleration (m/s²) and the weighting.
    pub axes: Vec<(Axis, &'a [f64], Weighting)>,
}

/// ISO 2631-1 of a day's records (the first one's tables and plots), and optionally ISO 2631-5.
pub struct Comfort<'a> {
    /// The records.
    pub records: Vec<ComfortRecord<'a>>,
    /// The exposure time of the withdrawn ISO 2631 boundary, h.
    pub fdp_exposure_h: f64,
    /// Which withdrawn boundary.
    pub fdp_boundary: Boundary,
    /// ISO 2631-5:2018's spine dose (of the vertical axes), with its person.
    pub spine: Option<(Sex, Option<SpinePerson>)>,
}

/// One record assessed.
pub struct Assessed {
    /// Where it came from.
    pub source: String,
    /// Its sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Its assessment.
    pub assessment: Assessment,
}

/// Every record assessed, the day's exposure and the spine dose.
pub struct ComfortReport {
    /// The records, in the request's order.
    pub records: Vec<Assessed>,
    /// A(8) and the daily VDV.
    pub day: EuExposure,
    /// The spine dose, when asked for.
    pub spine: Option<SpineDose>,
}

impl Comfort<'_> {
    /// Assesses the records.
    pub fn run(&self) -> Result<ComfortReport> {
        let mut records = Vec::with_capacity(self.records.len());
        for r in &self.records {
            let duration = r.axes.first().map_or(0, |a| a.1.len()) as f64 / r.sample_rate_hz;
            if duration < 1.0 {
                return Err(Error::Input(format!(
                    "{}: {duration:.3} s of data is too short: the running r.m.s. needs at least τ = 1 s",
                    r.source
                )));
            }
            let opts = AssessOptions {
                exposure_h: r.exposure_h,
                fdp_exposure_h: self.fdp_exposure_h,
                fdp_boundary: self.fdp_boundary,
            };
            let assessment = assess(&r.axes, r.sample_rate_hz, &opts)?;
            records.push(Assessed { source: r.source.clone(), sample_rate_hz: r.sample_rate_hz, assessment });
        }
        let day = EuExposure::of(&records.iter().map(|r| r.assessment.exposure_part).collect::<Vec<_>>())?;
        let spine = match &self.spine {
            None => None,
            Some((sex, person)) => Some(self.spine_dose(&records, *sex, person.as_ref())?),
        };
        Ok(ComfortReport { records, day, spine })
    }

    /// The spine dose of the day's records (their vertical axes).
    fn spine_dose(&self, records: &[Assessed], sex: Sex, person: Option<&SpinePerson>) -> Result<SpineDose> {
        let mut parts = Vec::with_capacity(records.len());
        for (r, a) in self.records.iter().zip(records) {
            let vertical = r.axes.iter().find(|a| a.0 == Axis::Z).ok_or_else(|| {
                Error::Input(format!(
                    "{}: --iso2631-5 needs the vertical axis (accel_z_m_s2 or --column)",
                    r.source
                ))
            })?;
            let dose = ridelab::comfort::spine::record_dose(vertical.1, r.sample_rate_hz)?;
            parts.push((dose, a.assessment.exposure_part.exposure_h));
        }
        Ok(SpineDose::of_day(&parts, sex, person)?)
    }
}

impl Serialize for ComfortReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let first = self.records.first().ok_or_else(|| S::Error::custom("no record"))?;
        let (a, fs, day) = (&first.assessment, first.sample_rate_hz, &self.day);
        let main = a.axes.iter().find(|r| r.axis == Axis::Z).unwrap_or(&a.axes[0]);
        let r = &main.report;
        let mut summary = json!({
            "sample_rate_hz": fs,
            "axis": main.axis,
            "weighting": r.weighting,
            "method": r.method,
            "aw_m_s2": r.aw_m_s2,
            "rms_m_s2": r.rms_m_s2,
            "mtvv_m_s2": r.mtvv_m_s2,
            "vdv_m_s175": r.vdv_m_s175,
            "crest_factor": r.crest_factor,
            "comfort": a.comfort.join(" / "),
            "warnings": r.warnings,
            "a8": day,
            "vibration_total_value_comfort_m_s2": a.vibration_total_value_comfort_m_s2,
            "vibration_total_value_health_m_s2": a.vibration_total_value_health_m_s2,
            "fdp": a.fdp.as_ref().map(|f| json!({
                "source": f.source, "exposure_h": f.exposure_h, "boundary": f.boundary,
                "max_ratio": f.max_ratio, "max_ratio_freq_hz": f.max_ratio_freq_hz, "exceeded_bands_hz": f.exceeded_bands_hz,
            })),
            "axes": a.axes,
        });
        if self.records.len() > 1 {
            summary["exposures"] = json!(self
                .records
                .iter()
                .map(|r| {
                    let p = &r.assessment.exposure_part;
                    json!({
                        "file": r.source, "exposure_h": p.exposure_h, "aw_m_s2": p.aw_m_s2,
                        "vdv_m_s175": p.vdv_m_s175, "measured_s": p.measured_s,
                    })
                })
                .collect::<Vec<_>>());
        }
        if let Some(d) = &self.spine {
            summary["iso2631_5"] = serde_json::to_value(d).map_err(S::Error::custom)?;
        }
        summary.serialize(s)
    }
}
