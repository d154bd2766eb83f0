//! Dampers of the seat suspension behind one trait ([`Damper`]): the paper's ER damper
//! (Section 2.2, Eqs. 2–8 and the inverse of Eq. 19) and the passive linear damper.

mod config;
mod er;
mod interface;
pub mod thermal;

pub use config::{DamperConfig, DamperGeometry, GasState, ParameterMode};
pub use er::{ErDamper, ErState, FieldCommand};
pub use interface::{opposing, Damper, LinearCoefficients, LinearDamper, PassiveDamper, Stroke};
