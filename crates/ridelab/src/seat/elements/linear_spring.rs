//! The paper's linear suspension spring k_s (Eq. 9).

use super::spring::{Spring, SpringInputs};
use crate::error::Result;

/// A linear spring of stiffness k (N/m): F = k·x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSpring {
    /// k, N/m.
    pub stiffness_n_m: f64,
}

impl LinearSpring {
    /// The built-in `linear`: k_s of `seat.ks_n_m`.
    pub fn build(inputs: &SpringInputs) -> Result<Self> {
        Ok(Self { stiffness_n_m: inputs.ks_n_m })
    }
}

impl Spring for LinearSpring {
    #[inline(always)]
    fn force_n(&self, x_m: f64) -> f64 {
        self.stiffness_n_m * x_m
    }
    fn stiffness_n_m(&self) -> f64 {
        self.stiffness_n_m
    }
    fn carrying(&self, _: f64) -> Self {
        *self
    }
}
