//! The built-in dampers by name (`damper.model`, `--damper`) and one enum of them, dispatched
//! once per run: [`with_damper!`](crate::with_damper) hands the concrete damper to generic code,
//! so that no step matches on the model. Both come from the list in `models.rs` (the names from `kind.rs`).

use super::config::DamperInputs;
use super::interface::LinearCoefficients;
use super::kind::DamperModel;
use crate::signals::Signal;

damper_models!(__built!(
    /// A built damper of any model. It is not itself a [`Damper`](super::Damper): generic code
    /// receives the concrete one through [`with_damper!`](crate::with_damper).
    any AnyDamper of DamperModel: Debug, Clone, Copy, PartialEq;
    /// The damper `kind` from its section (errors name the key).
    build from DamperInputs<'_>;
));

impl AnyDamper {
    /// The command signal.
    pub fn command_signal(&self) -> &'static Signal {
        with_damper!(self, |d| super::interface::Damper::command_signal(d))
    }
    /// The admissible commands.
    pub fn command_range(&self) -> (f64, f64) {
        with_damper!(self, |d| super::interface::Damper::command_range(d))
    }
    /// The passive linear part.
    pub fn linear(&self) -> LinearCoefficients {
        with_damper!(self, |d| super::interface::Damper::linear(d))
    }
}
