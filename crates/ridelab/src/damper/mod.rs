//! Dampers of the seat suspension behind one trait ([`Damper`]): the paper's ER damper
//! (Section 2.2, Eqs. 2–8 and the inverse of Eq. 19), two MR dampers (Spencer's modified
//! Bouc–Wen model and the hyperbolic-tangent model), a damper from a dyno table and the passive
//! linear damper, selected by name through [`DamperModel`].

#[macro_use]
mod models;
mod any;
mod config;
mod cube_root;
mod er;
mod interface;
mod kind;
mod spencer;
mod table;
mod tanh;
pub mod thermal;

pub use any::AnyDamper;
pub use config::{DamperConfig, DamperGeometry, DamperInputs, GasState, ParameterMode};
pub use er::{ErDamper, ErState, FieldCommand};
pub use interface::{opposing, Damper, LinearCoefficients, LinearDamper, PassiveDamper, Stroke};
pub use kind::DamperModel;
pub use spencer::{SpencerConfig, SpencerDamper, SpencerState};
pub use table::{DamperTable, TableConfig, TableDamper, TablePoint, COMMAND_SIGNALS};
pub use tanh::{TanhConfig, TanhDamper, TanhState};
