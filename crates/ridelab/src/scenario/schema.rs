//! The scenario schema: every section of a run, parsed and checked, and the [`System`] it builds.

use super::sections::{
    DamperTestConfig, DurabilityConfig, SeatTestConfig, SineTestConfig, TransmissibilityConfig,
    ValidationConfig,
};
use crate::control::ControlConfig;
use crate::damper::DamperConfig;
use crate::error::{excerpt, Error, Result};
use crate::fluid::BinghamFluid;
use crate::ride::RideConfig;
use crate::road::RoadConfig;
use crate::seat::{SeatConfig, SpringModel};
use crate::system::System;
use crate::truck::TruckConfig;
use serde::{Deserialize, Serialize};

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimConfig {
    /// Fixed RK4 step, s. Checked against the fastest mode of the model.
    pub dt_s: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self { dt_s: 1.0e-3 }
    }
}

/// Every parameter of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// The ER fluid (Eq. 1).
    pub fluid: BinghamFluid,
    /// The ER damper (Eqs. 2–8).
    pub damper: DamperConfig,
    /// The seat (Eqs. 9–13).
    pub seat: SeatConfig,
    /// The truck (Eqs. 21–22, Table 1).
    pub truck: TruckConfig,
    /// The controllers.
    pub control: ControlConfig,
    /// The damper test (Fig. 2b).
    pub damper_test: DamperTestConfig,
    /// The stepped-sine transmissibility (Fig. 6).
    pub transmissibility: TransmissibilityConfig,
    /// The resonance test (Fig. 7).
    pub sine: SineTestConfig,
    /// The durability test (Fig. 8).
    pub durability: DurabilityConfig,
    /// The seat tests of the standards (not in the paper).
    pub seat_test: SeatTestConfig,
    /// The comparison with a measured seat test (not in the paper).
    pub validate: ValidationConfig,
    /// The roads (Section 5.2).
    pub road: RoadConfig,
    /// The ride (Fig. 11).
    pub ride: RideConfig,
    /// Time integration.
    pub sim: SimConfig,
}

/// The largest scenario file read, bytes (the full default scenario with its comments is ≈ 20 kB).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

impl Scenario {
    /// The text of the scenario file `path`, read up to `MAX_FILE_BYTES` (1 MiB): a larger file, or a
    /// runaway input such as /dev/zero, is an error there instead of filling memory.
    pub fn read_file(path: &std::path::Path) -> std::io::Result<String> {
        use std::io::Read;
        let mut text = String::new();
        std::fs::File::open(path)?.take(MAX_FILE_BYTES + 1).read_to_string(&mut text)?;
        if text.len() as u64 > MAX_FILE_BYTES {
            return Err(std::io::Error::other(format!("larger than the {MAX_FILE_BYTES} bytes accepted")));
        }
        Ok(text)
    }

    /// Parses and validates a scenario; `source` names the file in errors. The files it names
    /// (`damper.table.file`) are found from the working directory when relative.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self> {
        let s: Scenario = toml::from_str(text).map_err(|e| parse_error(text, source, &e))?;
        s.validate()?;
        Ok(s)
    }

    /// Parses and validates the text of the scenario file `path`: the files it names are found
    /// beside it when relative.
    pub fn from_file_text(text: &str, path: &std::path::Path) -> Result<Self> {
        let source = path.display().to_string();
        let mut s: Scenario = toml::from_str(text).map_err(|e| parse_error(text, &source, &e))?;
        s.resolve_files(path.parent().unwrap_or(std::path::Path::new("")));
        s.validate()?;
        Ok(s)
    }

    /// Checks every parameter and the step size against the model.
    pub fn validate(&self) -> Result<()> {
        self.system().map(|_| ())
    }

    /// The models of the scenario, every section checked (the models' sections by
    /// [`System::new`], the experiments' here).
    pub fn system(&self) -> Result<System> {
        let system = System::new(
            &self.fluid,
            &self.damper_section()?,
            self.seat_section()?,
            self.truck,
            self.road.clone(),
            self.control.clone(),
            self.sim.dt_s,
        )?;
        let damper = system.damper;
        let (key, commands) = self.damper_test.commands(damper.command_signal().unit, damper.command_range());
        self.damper_test.validate("damper_test", key, &commands, damper.command_range())?;
        self.transmissibility.validate("transmissibility")?;
        self.sine.validate("sine")?;
        self.durability.validate("durability")?;
        self.seat_test.validate("seat_test")?;
        self.validate.validate("validate")?;
        self.ride.validate("ride", &self.road)?;
        Ok(system)
    }
}

impl Scenario {
    /// The seat section as the models take it: the end stops' gap given (`ride.travel_limit_m`
    /// where `seat.end_stops.gap_m` is not), checked against the ride's travel, and an air
    /// spring's volume against the stroke into the stops.
    fn seat_section(&self) -> Result<SeatConfig> {
        let mut seat = self.seat.clone();
        let limit = self.ride.travel_limit_m;
        crate::error::require_positive("ride.travel_limit_m", limit)?;
        seat.end_stops.validate("seat.end_stops", limit)?;
        let gap = seat.end_stops.gap_or(limit);
        seat.end_stops.gap_m = Some(gap);
        let spring = &seat.spring;
        if spring.model == SpringModel::Air && spring.volume_m3 <= spring.effective_area_m2 * gap {
            return Err(Error::invalid(
                "seat.spring.volume_m3",
                format!(
                    "> seat.spring.effective_area_m2 · the end stops' gap ({} m² · {gap} m): the stroke would empty it",
                    spring.effective_area_m2
                ),
                spring.volume_m3,
            ));
        }
        Ok(seat)
    }
}

/// A TOML error as `FILE:LINE:COLUMN: message (near "…")`, quoting an [`excerpt`] of the line
/// from 20 characters before the place: enough to find it, never whole lines of a file that was
/// not meant to be read (`--config /etc/shadow` must not print a password hash).
fn parse_error(text: &str, source: &str, e: &toml::de::Error) -> Error {
    let msg = e.message().trim_end();
    let Some(span) = e.span() else { return Error::Parse(format!("{source}: {msg}")) };
    let at = span.start.min(text.len());
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = text[line_start..at].chars().count() + 1;
    let line_text = text[line_start..].lines().next().unwrap_or("");
    let from = col.saturating_sub(21);
    let window: String = line_text.chars().skip(from).collect();
    let cut = if from > 0 { "…" } else { "" };
    Error::Parse(format!("{source}:{line}:{col}: {msg} (near {cut}{})", excerpt(&window)))
}
