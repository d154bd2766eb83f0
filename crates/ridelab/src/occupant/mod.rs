//! The occupant on the seat cushion behind one trait ([`Occupant`]): the paper's rigid driver and
//! lumped biodynamic models (Fairley–Griffin, Wan–Schimmels, Boileau–Rakheja, a user's own chain
//! or tree), selected by name through [`OccupantModel`].

mod custom;
mod fairley_griffin;
mod interface;
mod lumped;
#[macro_use]
mod models;
mod published;
mod rigid;

pub use custom::{CustomOccupantConfig, LinkConfig};
pub use fairley_griffin::FairleyGriffinConfig;
pub use interface::{Cushion, Occupant};
pub use lumped::{Link, LumpedOccupant, Response, Support, MAX_LINKS, MAX_MASSES};
pub use models::{AnyOccupant, OccupantInputs, OccupantMass, OccupantModel, OccupantSections};
pub use published::{boileau_rakheja, boileau_rakheja_from, wan_schimmels, wan_schimmels_from};
pub use rigid::RigidOccupant;

#[cfg(test)]
mod tests;
