//! Passive: the field off.

use crate::control::controller::{Controller, Demand, Observation};
use crate::control::inputs::ControllerInputs;
use crate::control::kind::ControllerKind;
use crate::error::Result;

/// E = 0: the damper's viscous and gas forces only.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Passive;

impl Passive {
    /// The built-in `passive`.
    pub fn build<C>(_: &ControllerInputs<C>) -> Result<Self> {
        Ok(Passive)
    }
}

impl Controller for Passive {
    #[inline(always)]
    fn demand(&mut self, _: &Observation) -> Demand {
        Demand::Command(0.0)
    }
    fn name(&self) -> &str {
        ControllerKind::Passive.name()
    }
}
