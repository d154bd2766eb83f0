//! The grid engine: many rides at once. The compare grid (controllers × roads × speeds ×
//! driver masses × seeds) and its cells, the rides of equal inputs stepped once (twins), the
//! batched kernel that steps 8 rides of the paper's seat in SIMD lanes, rows kept by command,
//! and shards of a grid for job arrays. `sweep` and `optimize` run their points on it; the
//! experiments (`reproduce`, the seat tests) call it like any user.

pub mod batched;
pub mod by_command;
mod cells;
pub mod compare;
mod kernel;
mod shard;
pub(crate) mod twins;

pub use cells::CompareGrid;
pub(crate) use cells::{Cell, Job};
pub use kernel::{
    BatchedRides, FloorLanes, FloorLanesTrack, FloorPointLanes, LaneOutputs, LaneState, RoadLanes,
    SeatLaneRides, SeatLaneState, TruckLanes,
};
pub use shard::Shard;
