//! The co-simulation block: the seat with its damper, occupant, controller and semi-active stage
//! as a system with named inputs and outputs, advanced by `step(dt)`. The ride, the rig
//! experiments and the hardware-in-the-loop rig drive it with their inputs evaluated at the RK4
//! stage times; an external driver (another simulator, Python, the FMU) holds its inputs over
//! each step through the [`Block`] trait.

mod block;
mod outputs;
mod seat_block;

pub use block::{Block, BoxedBlock, MAX_STEPS_PER_CALL};
pub use outputs::SeatOutputs;
pub use seat_block::{HeldSeatBlock, SeatBlock};
