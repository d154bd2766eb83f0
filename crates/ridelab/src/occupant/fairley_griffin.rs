//! Fairley & Griffin (1989), the one-DOF apparent-mass model: natural frequency 5 Hz, damping
//! ratio 0.475, a fraction of the mass fixed to the seat (0 by default); `[seat.fairley_griffin]`.

use super::lumped::{Link, LumpedOccupant};
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::registry::{HasSection, ModelSection};
use serde::{Deserialize, Serialize};

/// `seat.fairley_griffin`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FairleyGriffinConfig {
    /// Natural frequency of the moving mass on the seat, Hz (Fairley & Griffin 1989: 5).
    pub natural_freq_hz: f64,
    /// Its damping ratio, dimensionless (0.475).
    pub damping_ratio: f64,
    /// The fraction of the mass fixed to the seat (m0), dimensionless, in [0, 1) (default 0).
    pub fixed_fraction: f64,
}

impl Default for FairleyGriffinConfig {
    fn default() -> Self {
        Self { natural_freq_hz: 5.0, damping_ratio: 0.475, fixed_fraction: 0.0 }
    }
}

impl ModelSection for FairleyGriffinConfig {
    type Context = ();
    const DOC: &'static str =
        "Fairley & Griffin 1989 apparent-mass model (seat.occupant \"fairley-griffin\")";
    const KEYS: &'static [(&'static str, &'static str)] = &[
        ("natural_freq_hz", "Hz; Fairley & Griffin 1989 one-DOF model (5)"),
        ("damping_ratio", "1; its damping ratio (0.475)"),
        ("fixed_fraction", "1; the fraction of the mass fixed to the seat, m0/M (0)"),
    ];

    /// Checks the section; `p` is its scenario name.
    fn validate(&self, p: &str, _: &()) -> Result<()> {
        require_positive(&format!("{p}.natural_freq_hz"), self.natural_freq_hz)?;
        require_non_negative(&format!("{p}.damping_ratio"), self.damping_ratio)?;
        if !(0.0..1.0).contains(&self.fixed_fraction) {
            return Err(Error::invalid(format!("{p}.fixed_fraction"), "in [0, 1)", self.fixed_fraction));
        }
        Ok(())
    }
}

impl FairleyGriffinConfig {
    /// The built-in `fairley-griffin` of `[seat.fairley_griffin]` at 1 kg.
    pub fn build_from(inputs: &impl HasSection<FairleyGriffinConfig>) -> Result<LumpedOccupant<4>> {
        inputs.section().build(1.0)
    }

    /// The model of total mass `mass_kg`: m0 = f·M fixed to the seat, m1 = (1 − f)·M on k = m1·ω²
    /// and c = 2ζ·m1·ω.
    pub fn build(&self, mass_kg: f64) -> Result<LumpedOccupant<4>> {
        let w = 2.0 * std::f64::consts::PI * self.natural_freq_hz;
        let (m0, m1) = (self.fixed_fraction * mass_kg, (1.0 - self.fixed_fraction) * mass_kg);
        LumpedOccupant::new(
            "seat.fairley_griffin",
            &[m0, m1],
            &[Link::new(0, 1, m1 * w * w, 2.0 * self.damping_ratio * m1 * w)],
            None,
        )
    }
}
