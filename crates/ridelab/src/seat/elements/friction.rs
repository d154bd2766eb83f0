//! Friction in the seat's linkage (`[seat.friction]`): Coulomb friction smoothed over a small
//! velocity, F = −F_c·tanh(v/v_f) on the frame (v = q̇1 − q̇0). Below F_c the seat sticks and
//! passes the floor's motion on; the smoothing makes that a stiff viscous band |v| ≲ v_f of slope
//! F_c/v_f, which the step-size check takes into account.

use crate::error::{require_non_negative, require_positive, Result};
use serde::{Deserialize, Serialize};

/// Scenario section `seat.friction`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FrictionConfig {
    /// F_c, the Coulomb force, N (0 = none, the paper's).
    pub force_n: f64,
    /// v_f, the velocity over which it is smoothed, m/s.
    pub velocity_m_s: f64,
}

impl Default for FrictionConfig {
    fn default() -> Self {
        Self { force_n: 0.0, velocity_m_s: 0.01 }
    }
}

impl FrictionConfig {
    /// Checks the section; `p` is its scenario name (`seat.friction`).
    pub fn validate(&self, p: &str) -> Result<()> {
        require_non_negative(&format!("{p}.force_n"), self.force_n)?;
        require_positive(&format!("{p}.velocity_m_s"), self.velocity_m_s)
    }
}

/// The linkage friction of a seat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// F_c, N.
    pub force_n: f64,
    /// v_f, m/s.
    pub velocity_m_s: f64,
}

impl Friction {
    /// The friction of `cfg`.
    pub fn new(cfg: &FrictionConfig) -> Self {
        Self { force_n: cfg.force_n, velocity_m_s: cfg.velocity_m_s }
    }

    /// None.
    pub fn none() -> Self {
        Self::new(&FrictionConfig::default())
    }

    /// Whether there is any.
    #[inline(always)]
    pub fn is_on(&self) -> bool {
        self.force_n > 0.0
    }

    /// Its force on the floor at the travel rate `v_m_s` (m/s), N: F_c·tanh(v/v_f).
    #[inline(always)]
    pub fn force_n(&self, v_m_s: f64) -> f64 {
        self.force_n * (v_m_s / self.velocity_m_s).tanh()
    }

    /// Its largest slope dF/dv, N·s/m: F_c/v_f at v = 0.
    pub fn max_slope_ns_m(&self) -> f64 {
        self.force_n / self.velocity_m_s
    }
}
