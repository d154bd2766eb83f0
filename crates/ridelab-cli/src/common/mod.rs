//! What every command shares, one concern a file: the flag groups and how they become scenario
//! keys (through the application layer, `ridelab_app`), the summary on stdout, safe file writing
//! and CSV tables.

mod files;
mod flags;
mod out_lock;
mod output;

pub use files::{
    commit, pending_file, read_own_output, writable_file, write_columns, write_csv, write_file, Pending,
};
pub use flags::{
    built, list, number, ControlArgs, ModelArgs, RoadArgs, ScenarioArgs, WeightingArgs, WorkArgs,
};
pub use out_lock::{OutLock, LOCK_FILE};
pub use output::{print_stdout, OutputArgs};
pub use ridelab_app::{parse_set, progress_bar};
