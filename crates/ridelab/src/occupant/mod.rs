//! The occupant on the seat cushion behind one trait ([`Occupant`]): the paper's rigid driver
//! today; multi-body biodynamic models plug in the same way.

mod interface;
mod rigid;

pub use interface::{Cushion, Occupant};
pub use rigid::RigidOccupant;
