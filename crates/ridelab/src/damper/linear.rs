//! The built-in `linear` damper: the ER damper of the damper section with the field off, its
//! passive linear part k_e·x + c_e·ẋ.

use super::er::ErDamper;
use super::interface::LinearDamper;
use super::models::DamperInputs;
use crate::error::Result;

impl LinearDamper {
    /// The built-in `linear` damper of the damper section.
    pub fn build(inputs: &DamperInputs) -> Result<Self> {
        ErDamper::build(inputs).map(|er| Self::of(&er))
    }
}
