//! The built-in dampers by name (`damper.model`, `--damper`) and one enum of them, dispatched
//! once per run: [`with_damper!`](crate::with_damper) hands the concrete damper to generic code,
//! so that no step matches on the model.

use super::{Damper, ErDamper, LinearCoefficients, LinearDamper, SpencerDamper, TanhDamper};
use crate::signals::Signal;
use serde::{Deserialize, Serialize};

/// The dampers by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum DamperModel {
    /// The paper's ER damper (Eqs. 2–8), the default.
    #[default]
    Er,
    /// Spencer et al.'s modified Bouc–Wen MR damper.
    MrSpencer,
    /// The hyperbolic-tangent MR damper.
    MrTanh,
    /// A passive linear damper: the ER damper with the field off (k_e, c_e).
    Linear,
}

impl DamperModel {
    /// Every model.
    pub const ALL: [DamperModel; 4] =
        [DamperModel::Er, DamperModel::MrSpencer, DamperModel::MrTanh, DamperModel::Linear];

    /// The name on the command line and in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            DamperModel::Er => "er",
            DamperModel::MrSpencer => "mr-spencer",
            DamperModel::MrTanh => "mr-tanh",
            DamperModel::Linear => "linear",
        }
    }
}

crate::names::named_choice!(DamperModel, "damper");

/// A built damper of any model. It is not itself a [`Damper`]: generic code receives the
/// concrete one through [`with_damper!`](crate::with_damper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyDamper {
    /// The ER damper.
    Er(ErDamper),
    /// The Spencer MR damper.
    MrSpencer(SpencerDamper),
    /// The tanh MR damper.
    MrTanh(TanhDamper),
    /// The passive linear damper.
    Linear(LinearDamper),
}

/// Evaluates `$body` with `$d` bound to the concrete damper inside an [`AnyDamper`]: one match
/// per run, the body monomorphised for each model.
#[macro_export]
macro_rules! with_damper {
    ($damper:expr, |$d:ident| $body:expr) => {
        match $damper {
            $crate::damper::AnyDamper::Er($d) => $body,
            $crate::damper::AnyDamper::MrSpencer($d) => $body,
            $crate::damper::AnyDamper::MrTanh($d) => $body,
            $crate::damper::AnyDamper::Linear($d) => $body,
        }
    };
}

impl AnyDamper {
    /// Which model this is.
    pub fn model(&self) -> DamperModel {
        match self {
            AnyDamper::Er(_) => DamperModel::Er,
            AnyDamper::MrSpencer(_) => DamperModel::MrSpencer,
            AnyDamper::MrTanh(_) => DamperModel::MrTanh,
            AnyDamper::Linear(_) => DamperModel::Linear,
        }
    }
    /// The command signal.
    pub fn command_signal(&self) -> &'static Signal {
        crate::with_damper!(self, |d| d.command_signal())
    }
    /// The admissible commands.
    pub fn command_range(&self) -> (f64, f64) {
        crate::with_damper!(self, |d| d.command_range())
    }
    /// The passive linear part.
    pub fn linear(&self) -> LinearCoefficients {
        crate::with_damper!(self, |d| d.linear())
    }
}
