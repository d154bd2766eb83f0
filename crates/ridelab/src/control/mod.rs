//! Control of the seat: controllers behind one trait ([`Controller`]) — the sliding-mode
//! controller of the paper (Section 3) and the semi-active family it is compared with — and one
//! semi-active stage ([`actuate`]) that works for every damper; the end-stop guard
//! ([`Guarded`]) around any of them.

#[macro_use]
mod models;
pub mod classic;
mod config;
mod controller;
mod family;
mod guard;
mod inputs;
mod kind;
pub mod lqr;
mod replay;
mod sampler;
mod semi_active;
pub mod smc;
pub mod surface;

pub use classic::{ConstantConfig, GroundhookConfig, HybridConfig, SkyhookConfig};
pub use config::ControlConfig;
pub use controller::{Controller, Demand, Observation};
pub use family::AnyController;
pub use guard::{EndStopGuard, EndStopGuardConfig, Guarded};
pub use inputs::{CommandLimits, ControllerInputs};
pub use kind::ControllerKind;
pub use replay::ReplayedCommand;
pub use sampler::Sampler;
pub use semi_active::{actuate, Actuation};
