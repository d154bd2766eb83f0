//! `ridelab`: the command-line tool (its commands live in the crate's library).

use std::process::ExitCode;

fn main() -> ExitCode {
    ridelab_cli::main()
}
