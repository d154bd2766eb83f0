//! The semi-active controllers the paper leaves for comparison, a file each with its scenario
//! section and its build: passive (field off), constant field, skyhook (continuous and on–off,
//! Karnopp et al.), groundhook and hybrid skyhook–groundhook. Each returns a force demand in the
//! sign convention of u (Eq. 9) or a command; the shared [semi-active stage](super::actuate)
//! applies Eq. 18 and Eq. 19 to all.
//!
//! "Sky" is the absolute velocity of the reference mass (the seat frame q̇1, or the driver q̇2);
//! "ground" is the cabin floor q̇0, the other end of the damper. The damper's force on the frame
//! is −u, on the floor +u.

mod constant;
mod groundhook;
mod hybrid;
mod passive;
mod skyhook;

pub use constant::{ConstantConfig, ConstantField};
pub use groundhook::{Groundhook, GroundhookConfig};
pub use hybrid::{Hybrid, HybridConfig};
pub use passive::Passive;
pub use skyhook::{SkyReference, Skyhook, SkyhookConfig, SkyhookOnOff};
