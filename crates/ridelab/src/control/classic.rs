//! The semi-active controllers the paper leaves for comparison: passive (field off), constant
//! field, skyhook (continuous and on–off, Karnopp et al.), groundhook and hybrid
//! skyhook–groundhook. Each returns a force demand in the sign convention of u (Eq. 9) or a
//! command; the shared [semi-active stage](super::actuate) applies Eq. 18 and Eq. 19 to all.
//!
//! "Sky" is the absolute velocity of the reference mass (the seat frame q̇1, or the driver q̇2);
//! "ground" is the cabin floor q̇0, the other end of the damper. The damper's force on the frame
//! is −u, on the floor +u.

use super::controller::{Controller, Demand, Observation};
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
    fn demand(&mut self, _: &Observation) -> Demand {
        Demand::Command(0.0)
    }
    fn name(&self) -> &str {
        "passive"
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

impl Controller for ConstantField {
    #[inline(always)]
    fn demand(&mut self, _: &Observation) -> Demand {
        Demand::Command(self.command)
    }
    fn name(&self) -> &str {
        "constant"
    }
}

/// Continuous skyhook: u = c_sky·v_sky (the stage clips it to what the damper can do).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skyhook {
    /// c_sky, N·s/m.
    pub c_sky_ns_m: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
}

impl Controller for Skyhook {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        Demand::Force(self.c_sky_ns_m * self.reference.velocity(obs))
    }
    fn name(&self) -> &str {
        "skyhook"
    }
}

/// On–off skyhook: the "on" command when v_sky·(q̇1 − q̇0) > 0, else the passive one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkyhookOnOff {
    /// The command when on, in the damper's unit (default: the ER amplifier's maximum field).
    pub command_on: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
}

impl Controller for SkyhookOnOff {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        let on = self.reference.velocity(obs) * obs.relative_velocity() > 0.0;
        Demand::Command(if on { self.command_on } else { 0.0 })
    }
    fn name(&self) -> &str {
        "skyhook-onoff"
    }
}

/// Groundhook: a damper from the floor to the ground, u = −c_gnd·q̇0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Groundhook {
    /// c_gnd, N·s/m.
    pub c_ground_ns_m: f64,
}

impl Controller for Groundhook {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        Demand::Force(-self.c_ground_ns_m * obs.v0)
    }
    fn name(&self) -> &str {
        "groundhook"
    }
}

/// Hybrid: u = G·(α·σ_sky + (1 − α)·σ_gnd), each term kept only where it is dissipative
/// (σ_sky = v_sky when v_sky·v_rel > 0, σ_gnd = −q̇0 when −q̇0·v_rel > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hybrid {
    /// G, N·s/m.
    pub gain_ns_m: f64,
    /// α: 1 = pure skyhook, 0 = pure groundhook.
    pub alpha: f64,
    /// Whose absolute velocity is v_sky.
    pub reference: SkyReference,
}

impl Controller for Hybrid {
    fn name(&self) -> &str {
        "hybrid"
    }
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        let v_rel = obs.relative_velocity();
        let sky = self.reference.velocity(obs);
        let sigma_sky = if sky * v_rel > 0.0 { sky } else { 0.0 };
        let sigma_gnd = if -obs.v0 * v_rel > 0.0 { -obs.v0 } else { 0.0 };
        Demand::Force(self.gain_ns_m * (self.alpha * sigma_sky + (1.0 - self.alpha) * sigma_gnd))
    }
}
