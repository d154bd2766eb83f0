//! `identify`: model parameters from measured data (Sections 2.1 and 4.1).

use crate::columns::Columns;
use crate::error::{Error, Result};
use crate::input::{Input, Prepared};
use ridelab::damper::DamperModel;
use ridelab::identify::{self, examples, Identification};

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
