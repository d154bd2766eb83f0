//! The built-in dampers' builds from the damper section: kept apart from the dampers' own
//! files, so that a damper (and its section) imports nothing of the family that builds it.

use super::config::DamperConfig;
use super::er::ErDamper;
use super::interface::LinearDamper;
use super::spencer::SpencerDamper;
use super::tanh::TanhDamper;
use crate::error::{Error, Result};
use crate::fluid::BinghamFluid;

/// What a built-in damper is built from: the damper section, the fluid, and the field's lag of
/// the controllers' section.
#[derive(Debug, Clone, Copy)]
pub struct DamperInputs<'a> {
    /// The damper section.
    pub config: &'a DamperConfig,
    /// The ER fluid.
    pub fluid: &'a BinghamFluid,
    /// The field's first-order lag, s (`control.field_lag_s`).
    pub field_lag_s: f64,
}

/// The built-in `er` damper of the damper section, with the controllers' field lag.
pub fn er(inputs: &DamperInputs) -> Result<ErDamper> {
    Ok(ErDamper::new(inputs.config, inputs.fluid).with_field_lag(inputs.field_lag_s))
}

/// The built-in `mr-spencer` damper of `[damper.mr_spencer]`.
pub fn mr_spencer(inputs: &DamperInputs) -> Result<SpencerDamper> {
    Ok(SpencerDamper::new(&inputs.config.mr_spencer))
}

/// The built-in `mr-tanh` damper of `[damper.mr_tanh]`, which must be given.
pub fn mr_tanh(inputs: &DamperInputs) -> Result<TanhDamper> {
    let params = inputs.config.mr_tanh.as_ref().ok_or_else(|| {
        Error::invalid("damper.mr_tanh", "given for damper.model = \"mr-tanh\"", "no section")
    })?;
    Ok(TanhDamper::new(params))
}

/// The built-in `linear` damper: the ER damper of the damper section with the field off, its
/// passive linear part k_e·x + c_e·ẋ.
pub fn linear(inputs: &DamperInputs) -> Result<LinearDamper> {
    er(inputs).map(|d| LinearDamper::of(&d))
}
