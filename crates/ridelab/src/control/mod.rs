//! Control of the ER seat: the sliding-mode controller of the paper (Section 3) and the
//! semi-active family it is compared with, all behind one trait and one actuator stage.

mod actuator;
pub mod classic;
pub mod smc;
pub mod surface;

pub use actuator::{Actuation, SemiActiveActuator};

use crate::error::{require_non_negative, Error, Result};
use crate::seat::SeatState;
use classic::{ConstantField, Groundhook, Hybrid, Passive, SkyReference, Skyhook, SkyhookOnOff};
use serde::{Deserialize, Serialize};
use smc::{SlidingModeController, SmcConfig};

/// What a controller sees at a sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Observation {
    /// Seat state X = [q1, q2, q̇1, q̇2] (true or estimated), m and m/s.
    pub x: SeatState,
    /// Floor displacement q0, m.
    pub q0: f64,
    /// Floor velocity q̇0, m/s.
    pub v0: f64,
}

impl Observation {
    /// q̇1 − q̇0, the damper's relative velocity, m/s.
    #[inline(always)]
    pub fn relative_velocity(&self) -> f64 {
        self.x[2] - self.v0
    }
}

/// A seat controller: demands a controllable damper force u (N, Eq. 9 sign convention); the
/// [`SemiActiveActuator`] decides what the damper can do with it.
pub trait Controller {
    fn demand(&mut self, obs: &Observation) -> f64;
}

/// The controllers by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Field off (E = 0).
    Passive,
    /// Constant field E0.
    Constant,
    /// Continuous skyhook.
    Skyhook,
    /// On–off skyhook.
    SkyhookOnoff,
    /// Groundhook.
    Groundhook,
    /// Hybrid skyhook–groundhook.
    Hybrid,
    /// The paper's sliding-mode controller (default).
    #[default]
    Smc,
}

impl ControllerKind {
    /// Every controller, in the order of the comparison tables.
    pub const ALL: [ControllerKind; 7] = [
        ControllerKind::Passive,
        ControllerKind::Constant,
        ControllerKind::Skyhook,
        ControllerKind::SkyhookOnoff,
        ControllerKind::Groundhook,
        ControllerKind::Hybrid,
        ControllerKind::Smc,
    ];

    /// The name used on the command line and in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Passive => "passive",
            ControllerKind::Constant => "constant",
            ControllerKind::Skyhook => "skyhook",
            ControllerKind::SkyhookOnoff => "skyhook-onoff",
            ControllerKind::Groundhook => "groundhook",
            ControllerKind::Hybrid => "hybrid",
            ControllerKind::Smc => "smc",
        }
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ControllerKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s).ok_or_else(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|k| k.name()).collect();
            Error::invalid("controller", format!("one of {}", names.join(", ")), format!("\"{s}\""))
        })
    }
}

/// `control.constant`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConstantConfig {
    /// E0, kV/mm.
    pub field_kv_mm: f64,
}

impl Default for ConstantConfig {
    fn default() -> Self {
        Self { field_kv_mm: 2.5 }
    }
}

/// `control.skyhook` (continuous and on–off).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SkyhookConfig {
    /// c_sky of the continuous law, N·s/m. Default 1000: about 0.7 of the critical damping
    /// 2·√(k1·(m1 + m2)) of the seat as one mass.
    pub c_sky_ns_m: f64,
    /// Field of the on–off law when on, kV/mm (default: the amplifier's maximum).
    pub field_on_kv_mm: f64,
    /// `frame` (q̇1, default) or `driver` (q̇2).
    pub reference: SkyReference,
}

impl Default for SkyhookConfig {
    fn default() -> Self {
        Self { c_sky_ns_m: 1000.0, field_on_kv_mm: 5.0, reference: SkyReference::Frame }
    }
}

/// `control.groundhook`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GroundhookConfig {
    /// c_gnd, N·s/m.
    pub c_ground_ns_m: f64,
}

impl Default for GroundhookConfig {
    fn default() -> Self {
        Self { c_ground_ns_m: 1000.0 }
    }
}

/// `control.hybrid`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HybridConfig {
    /// G, N·s/m.
    pub gain_ns_m: f64,
    /// α: 1 = pure skyhook, 0 = pure groundhook.
    pub alpha: f64,
}

impl Default for HybridConfig {
    fn default() -> Self {
        Self { gain_ns_m: 1000.0, alpha: 0.5 }
    }
}

/// Scenario section `control`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControlConfig {
    /// The controller of a run.
    pub controller: ControllerKind,
    /// Controller sample rate, Hz (zero-order hold between samples).
    pub sample_rate_hz: f64,
    /// Time constant of the field's first-order lag, s (0 = instantaneous, as the paper).
    pub field_lag_s: f64,
    pub smc: SmcConfig,
    pub constant: ConstantConfig,
    pub skyhook: SkyhookConfig,
    pub groundhook: GroundhookConfig,
    pub hybrid: HybridConfig,
}

impl Default for ControlConfig {
    fn default() -> Self {
        Self {
            controller: ControllerKind::Smc,
            sample_rate_hz: 1000.0,
            field_lag_s: 0.0,
            smc: SmcConfig::default(),
            constant: ConstantConfig::default(),
            skyhook: SkyhookConfig::default(),
            groundhook: GroundhookConfig::default(),
            hybrid: HybridConfig::default(),
        }
    }
}

impl ControlConfig {
    /// Checks the section; `field_max` is the damper's maximum field.
    pub fn validate(&self, field_max_kv_mm: f64) -> Result<()> {
        crate::error::require_positive("control.sample_rate_hz", self.sample_rate_hz)?;
        require_non_negative("control.field_lag_s", self.field_lag_s)?;
        self.smc.validate("control.smc")?;
        let in_range = |key: &str, e: f64| {
            if e.is_finite() && (0.0..=field_max_kv_mm).contains(&e) {
                Ok(())
            } else {
                Err(Error::invalid(key, format!("in [0, damper.field_max_kv_mm = {field_max_kv_mm}]"), e))
            }
        };
        in_range("control.constant.field_kv_mm", self.constant.field_kv_mm)?;
        in_range("control.skyhook.field_on_kv_mm", self.skyhook.field_on_kv_mm)?;
        require_non_negative("control.skyhook.c_sky_ns_m", self.skyhook.c_sky_ns_m)?;
        require_non_negative("control.groundhook.c_ground_ns_m", self.groundhook.c_ground_ns_m)?;
        require_non_negative("control.hybrid.gain_ns_m", self.hybrid.gain_ns_m)?;
        if !(0.0..=1.0).contains(&self.hybrid.alpha) {
            return Err(Error::invalid("control.hybrid.alpha", "in [0, 1]", self.hybrid.alpha));
        }
        Ok(())
    }
}

/// Any controller of [`ControllerKind`], dispatched by `match` (no dynamic dispatch per step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyController {
    Passive(Passive),
    Constant(ConstantField),
    Skyhook(Skyhook),
    SkyhookOnOff(SkyhookOnOff),
    Groundhook(Groundhook),
    Hybrid(Hybrid),
    Smc(SlidingModeController),
}

impl AnyController {
    /// Builds the controller `kind` from the scenario: the SMC uses the nominal seat model.
    pub fn build(kind: ControllerKind, scenario: &crate::scenario::Scenario) -> Result<Self> {
        let cfg = &scenario.control;
        let damper = scenario.damper_model();
        Ok(match kind {
            ControllerKind::Passive => AnyController::Passive(Passive),
            ControllerKind::Constant => AnyController::Constant(ConstantField {
                force_n: damper.controllable_force_n(cfg.constant.field_kv_mm),
            }),
            ControllerKind::Skyhook => AnyController::Skyhook(Skyhook {
                c_sky_ns_m: cfg.skyhook.c_sky_ns_m,
                reference: cfg.skyhook.reference,
            }),
            ControllerKind::SkyhookOnoff => AnyController::SkyhookOnOff(SkyhookOnOff {
                force_on_n: damper.controllable_force_n(cfg.skyhook.field_on_kv_mm),
                reference: cfg.skyhook.reference,
            }),
            ControllerKind::Groundhook => {
                AnyController::Groundhook(Groundhook { c_ground_ns_m: cfg.groundhook.c_ground_ns_m })
            }
            ControllerKind::Hybrid => AnyController::Hybrid(Hybrid {
                gain_ns_m: cfg.hybrid.gain_ns_m,
                alpha: cfg.hybrid.alpha,
                reference: cfg.skyhook.reference,
            }),
            ControllerKind::Smc => {
                let nominal = scenario.seat_nominal();
                let design = cfg.smc.design(&nominal, &scenario.seat_actual(), None)?;
                AnyController::Smc(SlidingModeController::new(&design, &nominal, cfg.smc.epsilon))
            }
        })
    }
}

impl Controller for AnyController {
    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> f64 {
        match self {
            AnyController::Passive(c) => c.demand(obs),
            AnyController::Constant(c) => c.demand(obs),
            AnyController::Skyhook(c) => c.demand(obs),
            AnyController::SkyhookOnOff(c) => c.demand(obs),
            AnyController::Groundhook(c) => c.demand(obs),
            AnyController::Hybrid(c) => c.demand(obs),
            AnyController::Smc(c) => c.demand(obs),
        }
    }
}
