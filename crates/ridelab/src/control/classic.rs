//! The semi-active controllers the paper leaves for comparison: passive (field off), constant
//! field, skyhook (continuous and on–off, Karnopp et al.), groundhook and hybrid
//! skyhook–groundhook. Each returns a force demand in the sign convention of u (Eq. 9); the shared
//! [`SemiActiveActuator`](super::SemiActiveActuator) applies Eq. 18 and Eq. 19 to all of them.
//!
//! "Sky" is the absolute velocity of the reference mass (the seat frame q̇1, or the driver q̇2);
//! "ground" is the cabin floor q̇0, the other end of the damper. The damper's force on the frame
//! is −u, on the floor +u.

use super::{Controller, Observation};
use serde::{Deserialize, Serialize};

/// Which absolute velocity the skyhook term uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum SkyReference {
    /// The seat frame m1, the mass the damper acts on (Karnopp's original).
    #[default]
    Frame,
    /// The driver m2.
    Driver,
}

impl SkyReference {
    #[inline(always)]
    fn velocity(self, obs: &Observation) -> f64 {
        match self {
            SkyReference::Frame => obs.x[2],
            SkyReference::Driver => obs.x[3],
        }
    }
}

/// E = 0: the damper's viscous and gas forces only.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Passive;

impl Controller for Passive {
    #[inline(always)]
    fn demand(&mut self, _: &Observation) -> f64 {
        0.0
    }
}

/// A constant field E0: demands F_ER(E0) in the direction of the relative velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantField {
    /// F_ER(E0), N.
    pub force_n: f64,
}

impl Controller for ConstantField {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> f64 {
        self.force_n * obs.relative_velocity().signum()
    }
}

/// Continuous skyhook: u = c_sky·v_sky (the actuator clips it to what the damper can do).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    pub c_sky_ns_m: f64,
    pub reference: SkyReference,
}

impl Controller for Skyhook {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> f64 {
        self.c_sky_ns_m * self.reference.velocity(obs)
    }
}

/// On–off skyhook: the maximum force when v_sky·(q̇1 − q̇0) > 0, else nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkyhookOnOff {
    /// The force demanded when on, N (default: the damper's maximum).
    pub force_on_n: f64,
    pub reference: SkyReference,
}

impl Controller for SkyhookOnOff {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> f64 {
        let v_rel = obs.relative_velocity();
        if self.reference.velocity(obs) * v_rel > 0.0 {
            self.force_on_n * v_rel.signum()
        } else {
            0.0
        }
    }
}

/// Groundhook: a damper from the floor to the ground, u = −c_gnd·q̇0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    pub c_ground_ns_m: f64,
}

impl Controller for Groundhook {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> f64 {
        -self.c_ground_ns_m * obs.v0
    }
}

/// Hybrid: u = G·(α·σ_sky + (1 − α)·σ_gnd), each term kept only where it is dissipative
/// (σ_sky = v_sky when v_sky·v_rel > 0, σ_gnd = −q̇0 when −q̇0·v_rel > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hybrid {
    pub gain_ns_m: f64,
    pub alpha: f64,
    pub reference: SkyReference,
}

impl Controller for Hybrid {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> f64 {
        let v_rel = obs.relative_velocity();
        let sky = self.reference.velocity(obs);
        let sigma_sky = if sky * v_rel > 0.0 { sky } else { 0.0 };
        let sigma_gnd = if -obs.v0 * v_rel > 0.0 { -obs.v0 } else { 0.0 };
        self.gain_ns_m * (self.alpha * sigma_sky + (1.0 - self.alpha) * sigma_gnd)
    }
}
