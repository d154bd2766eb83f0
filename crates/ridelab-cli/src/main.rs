//! `ridelab`: the command-line tool (its commands live in the crate's library).

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    ridelab_cli::main_with(ridelab_cli::Cli::parse())
}
