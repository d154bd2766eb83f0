//! The built-in controllers by name: their scenario section and one enum that dispatches to
//! them by `match` (no dynamic dispatch per step). A user's own controller does not need them.

use super::classic::{ConstantField, Groundhook, Hybrid, Passive, SkyReference, Skyhook, SkyhookOnOff};
use super::controller::{Controller, Demand, Observation};
use super::lqr::{ClippedLqr, LqrConfig};
use super::smc::{SlidingModeController, SmcConfig};
use crate::error::{require_non_negative, Error, Result};
use crate::seat::LinearSeat;
use crate::signals::{self, Signal};
use serde::{Deserialize, Serialize};

/// The controllers by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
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
    /// The sliding-mode controller designed rather than printed: the surface from the poles, K at
    /// the Eq. 16 bound, the boundary layer from the loop's delay.
    SmcDesigned,
    /// Clipped-optimal control: the LQR of the nominal linear seat, clipped by Eq. 18.
    Lqr,
}

impl ControllerKind {
    /// Every controller, in the order of the comparison tables.
    pub const ALL: [ControllerKind; 9] = [
        ControllerKind::Passive,
        ControllerKind::Constant,
        ControllerKind::Skyhook,
        ControllerKind::SkyhookOnoff,
        ControllerKind::Groundhook,
        ControllerKind::Hybrid,
        ControllerKind::Smc,
        ControllerKind::SmcDesigned,
        ControllerKind::Lqr,
    ];

    /// The family the paper's controller is compared with in `reproduce`'s tables and by
    /// `compare`'s default: the paper's and the classic laws (the designed SMC and the LQR are
    /// chosen by name).
    pub const TABLE: &'static [ControllerKind] = Self::ALL.as_slice().split_at(7).0;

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
            ControllerKind::SmcDesigned => "smc-designed",
            ControllerKind::Lqr => "lqr",
        }
    }
}

crate::names::named_choice!(ControllerKind, "controller");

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

/// `control.skyhook` (continuous and on–off).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SkyhookConfig {
    /// c_sky of the continuous law, N·s/m. Default 1000: about 0.7 of the critical damping
    /// 2·√(k1·(m1 + m2)) of the seat as one mass.
    pub c_sky_ns_m: f64,
    /// Field of the on–off law when on, kV/mm (an ER damper; default: the amplifier's maximum).
    pub field_on_kv_mm: f64,
    /// Coil voltage of the on–off law when on, V (an MR damper; default 2: the default Spencer
    /// set's maximum).
    pub voltage_on_v: f64,
    /// `frame` (q̇1, default) or `driver` (q̇2).
    pub reference: SkyReference,
}

impl Default for SkyhookConfig {
    fn default() -> Self {
        Self { c_sky_ns_m: 1000.0, field_on_kv_mm: 5.0, voltage_on_v: 2.0, reference: SkyReference::Frame }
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
    /// The sliding-mode controller (also the designed one's poles, Ā, φ and ψ).
    pub smc: SmcConfig,
    /// Clipped-optimal control.
    pub lqr: LqrConfig,
    /// The constant field.
    pub constant: ConstantConfig,
    /// Skyhook, continuous and on–off.
    pub skyhook: SkyhookConfig,
    /// Groundhook.
    pub groundhook: GroundhookConfig,
    /// Hybrid skyhook–groundhook.
    pub hybrid: HybridConfig,
}

impl Default for ControlConfig {
    fn default() -> Self {
        Self {
            controller: ControllerKind::Smc,
            sample_rate_hz: 1000.0,
            field_lag_s: 0.0,
            smc: SmcConfig::default(),
            lqr: LqrConfig::default(),
            constant: ConstantConfig::default(),
            skyhook: SkyhookConfig::default(),
            groundhook: GroundhookConfig::default(),
            hybrid: HybridConfig::default(),
        }
    }
}

impl ControlConfig {
    /// Checks the section; `field_max` is the ER damper's maximum field, `command` and
    /// `command_range` the seat's damper's command and its range (the voltage keys are checked
    /// against an MR damper's range).
    pub fn validate(&self, field_max_kv_mm: f64, command: &Signal, command_range: (f64, f64)) -> Result<()> {
        crate::error::require_positive("control.sample_rate_hz", self.sample_rate_hz)?;
        require_non_negative("control.field_lag_s", self.field_lag_s)?;
        self.smc.validate("control.smc")?;
        self.lqr.validate("control.lqr")?;
        let in_range = |key: &str, e: f64| {
            if e.is_finite() && (0.0..=field_max_kv_mm).contains(&e) {
                Ok(())
            } else {
                Err(Error::invalid(key, format!("in [0, damper.field_max_kv_mm = {field_max_kv_mm}]"), e))
            }
        };
        in_range("control.constant.field_kv_mm", self.constant.field_kv_mm)?;
        in_range("control.skyhook.field_on_kv_mm", self.skyhook.field_on_kv_mm)?;
        if command.unit == signals::COIL_VOLTAGE_V.unit {
            let (lo, hi) = command_range;
            for (key, v) in [
                ("control.constant.voltage_v", self.constant.voltage_v),
                ("control.skyhook.voltage_on_v", self.skyhook.voltage_on_v),
            ] {
                if !(v.is_finite() && (lo..=hi).contains(&v)) {
                    return Err(Error::invalid(key, format!("in the MR damper's range [{lo}, {hi}] V"), v));
                }
            }
        }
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
    /// Field off.
    Passive(Passive),
    /// A constant field.
    Constant(ConstantField),
    /// Continuous skyhook.
    Skyhook(Skyhook),
    /// On–off skyhook.
    SkyhookOnOff(SkyhookOnOff),
    /// Groundhook.
    Groundhook(Groundhook),
    /// Hybrid skyhook–groundhook.
    Hybrid(Hybrid),
    /// The paper's sliding-mode controller.
    Smc(SlidingModeController),
    /// The designed sliding-mode controller.
    SmcDesigned(SlidingModeController),
    /// Clipped-optimal control.
    Lqr(ClippedLqr),
}

impl AnyController {
    /// Builds the controller `kind` from its parameters; the sliding-mode controller's model is
    /// the `nominal` seat (driver mass m20), `actual` is the plant it reports its poles for. The
    /// laws that give a command take it in the unit of `command` (the field keys for kV/mm, the
    /// voltage keys for V; zero for a damper with nothing to command).
    pub fn build(
        kind: ControllerKind,
        cfg: &ControlConfig,
        command: &Signal,
        nominal: &LinearSeat,
        actual: &LinearSeat,
    ) -> Result<Self> {
        let (constant, on) = match command.unit {
            u if u == signals::FIELD_KV_MM.unit => (cfg.constant.field_kv_mm, cfg.skyhook.field_on_kv_mm),
            u if u == signals::COIL_VOLTAGE_V.unit => (cfg.constant.voltage_v, cfg.skyhook.voltage_on_v),
            _ => (0.0, 0.0),
        };
        Ok(match kind {
            ControllerKind::Passive => AnyController::Passive(Passive),
            ControllerKind::Constant => AnyController::Constant(ConstantField { command: constant }),
            ControllerKind::Skyhook => AnyController::Skyhook(Skyhook {
                c_sky_ns_m: cfg.skyhook.c_sky_ns_m,
                reference: cfg.skyhook.reference,
            }),
            ControllerKind::SkyhookOnoff => {
                AnyController::SkyhookOnOff(SkyhookOnOff { command_on: on, reference: cfg.skyhook.reference })
            }
            ControllerKind::Groundhook => {
                AnyController::Groundhook(Groundhook { c_ground_ns_m: cfg.groundhook.c_ground_ns_m })
            }
            ControllerKind::Hybrid => AnyController::Hybrid(Hybrid {
                gain_ns_m: cfg.hybrid.gain_ns_m,
                alpha: cfg.hybrid.alpha,
                reference: cfg.skyhook.reference,
            }),
            ControllerKind::Smc => {
                let design = cfg.smc.design(nominal, actual, None)?;
                AnyController::Smc(SlidingModeController::new(&design, nominal, cfg.smc.epsilon))
            }
            ControllerKind::SmcDesigned => {
                let (design, epsilon) =
                    cfg.smc.designed(nominal, actual, cfg.field_lag_s, cfg.sample_rate_hz)?;
                AnyController::SmcDesigned(SlidingModeController::new(&design, nominal, epsilon))
            }
            ControllerKind::Lqr => AnyController::Lqr(ClippedLqr { gain: cfg.lqr.gain(nominal)? }),
        })
    }
}

impl AnyController {
    /// Which of the family this is.
    pub fn kind(&self) -> ControllerKind {
        match self {
            AnyController::Passive(_) => ControllerKind::Passive,
            AnyController::Constant(_) => ControllerKind::Constant,
            AnyController::Skyhook(_) => ControllerKind::Skyhook,
            AnyController::SkyhookOnOff(_) => ControllerKind::SkyhookOnoff,
            AnyController::Groundhook(_) => ControllerKind::Groundhook,
            AnyController::Hybrid(_) => ControllerKind::Hybrid,
            AnyController::Smc(_) => ControllerKind::Smc,
            AnyController::SmcDesigned(_) => ControllerKind::SmcDesigned,
            AnyController::Lqr(_) => ControllerKind::Lqr,
        }
    }
}

impl Controller for AnyController {
    fn name(&self) -> &str {
        self.kind().name()
    }

    #[inline(always)]
    fn demand(&mut self, obs: &Observation) -> Demand {
        match self {
            AnyController::Passive(c) => c.demand(obs),
            AnyController::Constant(c) => c.demand(obs),
            AnyController::Skyhook(c) => c.demand(obs),
            AnyController::SkyhookOnOff(c) => c.demand(obs),
            AnyController::Groundhook(c) => c.demand(obs),
            AnyController::Hybrid(c) => c.demand(obs),
            AnyController::Smc(c) | AnyController::SmcDesigned(c) => c.demand(obs),
            AnyController::Lqr(c) => c.demand(obs),
        }
    }
}
