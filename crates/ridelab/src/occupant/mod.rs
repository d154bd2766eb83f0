//! The occupant on the seat cushion behind one trait ([`Occupant`]): the paper's rigid driver and
//! lumped biodynamic models (Fairley–Griffin, Wan–Schimmels, Boileau–Rakheja, a user's own chain
//! or tree), selected by name through [`OccupantModel`].

mod interface;
mod lumped;
mod models;
mod rigid;

pub use interface::{Cushion, Occupant};
pub use lumped::{Link, LumpedOccupant, Response, Support, MAX_LINKS, MAX_MASSES};
pub use models::{
    boileau_rakheja, boileau_rakheja_from, build, rigid_from, wan_schimmels, wan_schimmels_from, AnyOccupant,
    CustomOccupantConfig, FairleyGriffinConfig, LinkConfig, OccupantInputs, OccupantMass, OccupantModel,
};
pub use rigid::RigidOccupant;

#[cfg(test)]
mod tests;
