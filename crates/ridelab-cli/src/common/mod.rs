//! What every command shares, one concern a file: the flag groups and how they become scenario
//! keys, the summary on stdout, safe file writing, CSV tables and progress bars.

mod files;
mod flags;
mod output;
mod progress;
mod settings;

pub use files::{commit, pending_file, read_own_output, writable_file, write_columns, write_csv, write_file};
pub use flags::{built, list, number, ControlArgs, ModelArgs, RoadArgs, ScenarioArgs, WeightingArgs};
pub use output::{capture, print_stdout, OutputArgs};
pub use progress::progress_bar;
pub use settings::{parse_set, Settings};
