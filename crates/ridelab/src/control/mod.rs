//! Control of the seat: controllers behind one trait ([`Controller`]) — the sliding-mode
//! controller of the paper (Section 3) and the semi-active family it is compared with — and one
//! semi-active stage ([`actuate`]) that works for every damper.

pub mod classic;
mod controller;
mod family;
mod kind;
pub mod lqr;
mod models;
mod sampler;
mod semi_active;
pub mod smc;
pub mod surface;

pub use classic::{ConstantConfig, GroundhookConfig, HybridConfig, SkyhookConfig};
pub use controller::{Controller, Demand, Observation};
pub use family::{AnyController, ControlConfig};
pub use kind::ControllerKind;
pub use models::ControllerInputs;
pub use sampler::Sampler;
pub use semi_active::{actuate, Actuation};
