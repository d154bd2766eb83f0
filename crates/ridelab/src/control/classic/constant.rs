//! A constant command: the field E0 of an ER damper, the coil voltage of an MR damper.

use crate::control::controller::{Controller, Demand, Observation};
use crate::control::inputs::{CommandLimits, ControllerInputs};
use crate::control::kind::ControllerKind;
use crate::error::Result;
use crate::registry::{HasSection, ModelSection};
use serde::{Deserialize, Serialize};

/// `control.constant`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConstantConfig {
    /// E0, kV/mm (an ER damper).
    pub field_kv_mm: f64,
    /// The constant coil voltage, V (an MR damper).
    pub voltage_v: f64,
}

impl Default for ConstantConfig {
    fn default() -> Self {
        Self { field_kv_mm: 2.5, voltage_v: 1.0 }
    }
}

impl ModelSection for ConstantConfig {
    type Context = CommandLimits;
    const DOC: &'static str = "constant field";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("field_kv_mm", "kV/mm; E0 of the constant-field controller"),
        ("voltage_v", "V; the constant coil voltage (MR dampers)"),
    ];
    fn validate(&self, p: &str, limits: &CommandLimits) -> Result<()> {
        limits.field(&format!("{p}.field_kv_mm"), self.field_kv_mm)?;
        limits.voltage(&format!("{p}.voltage_v"), self.voltage_v)
    }
}

/// A constant command (a field E0 for the ER damper), or a command set from outside the loop
/// (a rig's amplifier driven by a host, a damper commanded by another simulator): whatever it
/// holds, limited by the stage to the damper's range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantField {
    /// The command, in the damper's unit (kV/mm for ER).
    pub command: f64,
}

impl ConstantField {
    /// The built-in `constant`: `control.constant`'s key in the damper's unit.
    pub fn build(inputs: &ControllerInputs<impl HasSection<ConstantConfig>>) -> Result<Self> {
        let c = inputs.section();
        Ok(Self { command: inputs.in_command_unit(c.field_kv_mm, c.voltage_v) })
    }
}

impl Controller for ConstantField {
    #[inline(always)]
    fn demand(&mut self, _: &Observation) -> Demand {
        Demand::Command(self.command)
    }
    fn name(&self) -> &str {
        ControllerKind::Constant.name()
    }
}
