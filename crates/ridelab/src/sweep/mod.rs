//! Sweeps over any scenario keys: the cartesian product of `--set KEY=VALUES` axes over the
//! compare grid (controllers × roads × speeds × driver masses × seeds), each point a scenario of
//! its own, validated before anything runs; split into shards for job arrays.

mod axis;
mod plan;
mod row_key;
mod summary;

pub use axis::SweepAxis;
pub use plan::{PreparedSweep, SetValues, SweepPlan, SweepRow};
pub use row_key::RowKey;
pub use summary::{summarize, Grouping, Spread, SweepSummary};
