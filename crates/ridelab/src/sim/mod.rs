//! Time integration and coupling: a fixed-step RK4 over fixed-size states, its stability limit,
//! the seat on its base (the truck, a platform, a held floor) as one plant, a base that the seat
//! does not load integrated on its own (`FloorTrack`), and the closed loop generic over plant
//! and controller.
//!
//! Commands that a controller computes are held over each step (zero-order hold); the integrator
//! never allocates.

mod bases;
mod beside;
mod closed_loop;
mod coupling;
mod floor_track;
mod plant;
mod platform;
mod rk4;
mod stability;

pub use crate::state::{to_vec, NoState, StateVector};
pub use bases::{Prescribed, TruckOnRoad};
pub use beside::{run_ahead, run_ahead_in_pool, run_beside, Ahead, Beside};
pub use closed_loop::{ClosedLoop, DamperStateOf, StepStart};
pub use coupling::{MountedState, MountedStateOf, SeatOn};
pub use floor_track::{FloorStep, FloorTrack};
pub use plant::{Base, Plant};
pub use platform::{Held, PlatformInput, PlatformMotion, SampledPlatform, SinePlatform, Trajectory};
pub use rk4::{rk4_step, rk4_step_of, rk4_step_with_inputs, rk4_step_with_slope, Slope, StageInputs, Stages};
pub use stability::{check_step, max_stable_step, rk4_amplification};
