//! `ridelab`: the command-line tool over the ridelab library. Arguments, files, plots and
//! reports live here; the physics lives in the library.

mod common;
mod config_cmd;
mod modes_cmd;
mod surface_cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Simulate, control and test semi-active ER seat suspensions (Choi & Han, ASME JDSMC 2003).
///
/// Every parameter has the paper's value as its default; print them with `ridelab config`,
/// edit a copy and pass it with `--config FILE`. Units are SI (m, s, kg, N) except the
/// electric field, in kV/mm.
#[derive(Parser)]
#[command(name = "ridelab", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the complete default scenario as commented TOML (units and sources on every key).
    Config(config_cmd::Args),
    /// Natural frequencies, damping ratios and the passive transmissibility peak of the seat and
    /// the truck.
    Modes(modes_cmd::Args),
    /// Design the sliding surface from desired poles and analyse any C (Eqs. 14-17).
    Surface(surface_cmd::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Config(a) => config_cmd::run(a),
        Command::Modes(a) => modes_cmd::run(a),
        Command::Surface(a) => surface_cmd::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
