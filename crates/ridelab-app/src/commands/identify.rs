//! `identify`: model parameters from measured data (Sections 2.1 and 4.1).

use crate::error::{Error, Result};
use crate::input::{Input, Prepared};
use ridelab::damper::DamperModel;
use ridelab::identify::{self, examples, Identification};

/// Named columns of measured data: a CSV read by the command line, Python's arrays.
pub trait Columns {
    /// The column `name`; the error names the data and the column.
    fn column(&self, name: &str) -> Result<&[f64]>;
    /// Checks that the column `name` (time, s) is uniformly sampled.
    fn uniform_rate(&self, name: &str) -> Result<()>;
    /// Where the data came from, for errors (`cushion.csv`).
    fn source(&self) -> &str;
}

/// The identification `kind` of measured data.
#[derive(Debug, Clone)]
pub struct Identify {
    /// `fluid`, `spring`, `cushion` or `damper` (the scenario's `damper.model` says which damper).
    pub kind: String,
    /// The excitation frequency of a cushion test, Hz (found from the data if not given).
    pub freq_hz: Option<f64>,
}

impl Identify {
    /// Identifies the parameters of `data` on `input`'s scenario.
    pub fn run(&self, input: &Input, data: &dyn Columns) -> Result<Identification> {
        let (scenario, col) = (input.scenario(|_| {})?, |n: &str| data.column(n));
        let id = match self.kind.as_str() {
            "fluid" => identify::fluid(col("field_kv_mm")?, col("shear_rate_1_s")?, col("shear_stress_pa")?),
            "spring" => identify::spring(col("deflection_m")?, col("force_n")?),
            "cushion" => {
                data.uniform_rate("time_s")?;
                identify::cushion(col("time_s")?, col("displacement_m")?, col("force_n")?, self.freq_hz)
            }
            "damper" => match scenario.damper.model {
                DamperModel::Er | DamperModel::Linear => identify::damper(
                    col("time_s")?,
                    col("field_kv_mm")?,
                    col("displacement_m")?,
                    col("force_n")?,
                    &Prepared::build(scenario.clone())?.system.er_damper,
                ),
                DamperModel::MrSpencer => identify::mr_spencer(
                    col("time_s")?,
                    col("coil_voltage_v")?,
                    col("displacement_m")?,
                    col("force_n")?,
                    &scenario.damper.mr_spencer,
                ),
                DamperModel::MrTanh => identify::mr_tanh(
                    col("time_s")?,
                    col("coil_voltage_v")?,
                    col("displacement_m")?,
                    col("force_n")?,
                    scenario.damper.mr_tanh.as_ref(),
                ),
                DamperModel::Table => return Err(Error::Input(
                    "identify damper: a table damper is its measurements already (damper.model = \"table\" \
                         reads them from damper.table.file); identify fits a model's parameters"
                        .into(),
                )),
            },
            other => {
                return Err(Error::Input(format!(
                    "unknown kind \"{other}\": one of {}",
                    examples::KINDS.join(", ")
                )))
            }
        };
        id.map_err(|error| Error::By { by: data.source().to_string(), error })
    }
}

impl Columns for ridelab::table_file::Table {
    fn column(&self, name: &str) -> Result<&[f64]> {
        ridelab::table_file::Table::column(self, name).map_err(|e| Error::Input(e.to_string()))
    }

    fn uniform_rate(&self, name: &str) -> Result<()> {
        let rate = ridelab::table_file::Table::uniform_rate(self, name);
        rate.map(|_| ()).map_err(|e| Error::Input(e.to_string()))
    }

    fn source(&self) -> &str {
        &self.path
    }
}
