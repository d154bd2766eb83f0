//! The `ridelab` command-line tool over the ridelab library and its application layer
//! (`ridelab_app`): arguments, files, plots and reports live here; the physics lives in the
//! library. The binary is `src/main.rs`. The Python package fills in the same requests and writes
//! its files with the writers made public here ([`table_out`], [`sweep_output`], [`optimize_out`],
//! [`reproduce_files`]).

mod comfort_cmd;
mod common;
mod compare_cmd;
mod config_cmd;
mod cosim_cmd;
mod damper_cmd;
mod durability_cmd;
mod fit_cmd;
mod fmu_cmd;
#[doc(hidden)]
pub mod fuzz_checks;
mod hil_cmd;
mod hil_plots;
mod html;
mod identify_cmd;
mod merge_cmd;
mod modes_cmd;
mod occupant_cmd;
mod optimize_cmd;
pub mod optimize_out;
mod plot;
mod reproduce_cmd;
mod ride_cmd;
mod rig_cmd;
mod rig_link;
mod seat_test_cmd;
mod sine_cmd;
mod spectrum_cmd;
mod study_out;
mod surface_cmd;
mod sweep_cmd;
pub mod sweep_output;
pub mod table_out;
mod transmissibility_cmd;
mod validate_cmd;

pub use reproduce_cmd::files as reproduce_files;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Simulate, control and test semi-active ER seat suspensions (Choi & Han, ASME JDSMC 2003).
///
/// Every parameter has the paper's value as its default; print them with `ridelab config`,
/// edit a copy and pass it with `--config FILE`. Units are SI (m, s, kg, N) except the
/// electric field, in kV/mm.
#[derive(Parser)]
#[command(
    name = "ridelab",
    version,
    about,
    long_about,
    after_help = "Examples:\n  ridelab reproduce                                   # the whole paper into results/, report.html\n  \
ridelab config > results/my.toml                    # every parameter with its unit and source\n  \
ridelab ride --road paved --controller smc --compare passive --out results/fig11\n  \
ridelab compare --controllers passive,skyhook,smc --roads paved --seeds 4 --json\n  \
ridelab sweep --set damper.ce_ns_m=400:1600:7 --controllers passive,skyhook --roads paved --out results/sweep\n  \
ridelab transmissibility --controller smc --driver-mass 65 --out results/fig6\n  \
ridelab fmu results/seat.fmu --controller smc        # the seat for your own vehicle model\n\n\
Every command that computes takes --out DIR (CSV with units in the column names, SVG/PNG plots) and --json (one \
JSON object on stdout); progress goes to stderr. `ridelab COMMAND --help` explains each."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Redo the whole paper from its models: every figure, an audit of its statements, report.html.
    Reproduce(reproduce_cmd::Args),
    /// Compare controllers over a grid of roads, speeds, driver masses and seeds, in parallel.
    Compare(compare_cmd::Args),
    /// Sweep any scenario keys (--set KEY=A,B,C or LO:HI:N) over the compare grid; CSV, Parquet, shards.
    Sweep(sweep_cmd::Args),
    /// Search damper and controller parameters (--vary KEY=LO:HI) for the lowest a_w; Pareto front.
    Optimize(optimize_cmd::Args),
    /// Join the --out directories of `sweep --shard I/N` into the files of one run.
    Merge(merge_cmd::Args),
    /// Print the complete default scenario as commented TOML (units and sources on every key).
    Config(config_cmd::Args),
    /// Natural frequencies, damping ratios and the passive transmissibility peak of the seat and
    /// the truck.
    Modes(modes_cmd::Args),
    /// An occupant model alone on a rigid seat: apparent mass and seat-to-head transmissibility.
    Occupant(occupant_cmd::Args),
    /// Design the sliding surface from desired poles and analyse any C (Eqs. 14-17).
    Surface(surface_cmd::Args),
    /// Damper characterisation: force loops and peak force against velocity per field (Fig. 2b).
    Damper(damper_cmd::Args),
    /// Stepped-sine transmissibility of the seat, passive against a controller (Fig. 6).
    Transmissibility(transmissibility_cmd::Args),
    /// Response to a platform sine, e.g. at resonance, with time histories (Fig. 7).
    Sine(sine_cmd::Args),
    /// Long resonance excitation while the ER fluid heats (Fig. 8).
    Durability(durability_cmd::Args),
    /// Drive the truck with the seat over a road; cushion PSD against the ISO 2631 FDP limit (Fig. 11).
    Ride(ride_cmd::Args),
    /// Model parameters from measured data: fluid, spring, cushion or damper (Sections 2.1, 4.1).
    Identify(identify_cmd::Args),
    /// The model against a measured seat test: transmissibility and coherence, SEAT, PSDs, error in time.
    Validate(validate_cmd::Args),
    /// Fit scenario keys to a measured seat test (bounded Levenberg-Marquardt), with standard errors.
    Fit(fit_cmd::Args),
    /// Hardware-in-the-loop: the truck in real time against a seat rig, simulated or over UDP.
    Hil(hil_cmd::HilArgs),
    /// Drive the seat block with a floor motion from a CSV, held over each step (as an FMI importer).
    Cosim(cosim_cmd::Args),
    /// Write the seat as an FMI 2.0 Co-Simulation FMU for another simulator's vehicle model.
    Fmu(fmu_cmd::Args),
    /// A rig emulator serving the rig protocol over UDP (docs/rig-protocol.md).
    Rig(rig_cmd::RigArgs),
    /// An input class of the seat-test standards (ISO 7096, EN 13490, ISO 5007): PSD and a drive signal.
    Spectrum(spectrum_cmd::Args),
    /// The laboratory seat tests of the standards: SEAT for two test persons and the damping test.
    SeatTest(seat_test_cmd::Args),
    /// ISO 2631-1 evaluation of an acceleration CSV: a_w, MTVV, VDV, comfort, A(8), FDP boundary.
    Comfort(comfort_cmd::ComfortArgs),
    /// An ISO 2631-1 frequency weighting at the one-third-octave frequencies, with a plot.
    Weighting(comfort_cmd::WeightingArgs),
}

pub use common::{OutLock, LOCK_FILE};

/// Runs the process's command line, its `--out` directory locked for the run ([`OutLock`]: a
/// second run into the same directory is refused before it computes anything).
pub fn main() -> ExitCode {
    let matches = Cli::command().get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    let out = matches.subcommand().and_then(|(_, m)| m.try_get_one::<PathBuf>("out").ok().flatten());
    let _lock = match out.map(|dir| OutLock::take(dir)).transpose() {
        Ok(lock) => lock,
        Err(e) => return finish(Err(e)),
    };
    main_with(cli)
}

/// Runs the command line `cli`; errors are printed on stderr.
pub fn main_with(cli: Cli) -> ExitCode {
    finish(execute(cli))
}

fn execute(cli: Cli) -> anyhow::Result<ExitCode> {
    let result = match cli.command {
        Command::Hil(a) => return hil_cmd::run_hil(a),
        Command::Rig(a) => rig_cmd::run_rig(a),
        Command::Fmu(a) => fmu_cmd::run(a),
        Command::Cosim(a) => cosim_cmd::run(a),
        Command::Validate(a) => validate_cmd::run(a),
        Command::Fit(a) => fit_cmd::run(a),
        Command::Reproduce(a) => reproduce_cmd::run(a),
        Command::Compare(a) => compare_cmd::run(a),
        Command::Sweep(a) => sweep_cmd::run(a),
        Command::Merge(a) => merge_cmd::run(a),
        Command::Optimize(a) => optimize_cmd::run(a),
        Command::Config(a) => config_cmd::run(a),
        Command::Modes(a) => modes_cmd::run(a),
        Command::Occupant(a) => occupant_cmd::run(a),
        Command::Surface(a) => surface_cmd::run(a),
        Command::Damper(a) => damper_cmd::run(a),
        Command::Transmissibility(a) => transmissibility_cmd::run(a),
        Command::Sine(a) => sine_cmd::run(a),
        Command::Durability(a) => durability_cmd::run(a),
        Command::Ride(a) => ride_cmd::run(a),
        Command::Identify(a) => identify_cmd::run(a),
        Command::Spectrum(a) => spectrum_cmd::run(a),
        Command::SeatTest(a) => seat_test_cmd::run(a),
        Command::Comfort(a) => comfort_cmd::run_comfort(a),
        Command::Weighting(a) => comfort_cmd::run_weighting(a),
    };
    result.map(|()| ExitCode::SUCCESS)
}

fn finish(result: anyhow::Result<ExitCode>) -> ExitCode {
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// Every flag of the application layer's declared table is a flag of a command (a renamed
    /// flag would leave its table entry naming nothing in errors).
    #[test]
    fn the_declared_inputs_are_flags_of_the_commands() {
        let cli = super::Cli::command();
        let flags: Vec<String> = cli
            .get_subcommands()
            .flat_map(|c| {
                c.get_arguments().map(|a| a.get_long().map(|l| format!("--{l}")).unwrap_or_default())
            })
            .collect();
        let table = ridelab_app::params::PARAMS
            .iter()
            .map(|p| &p.arg)
            .chain(ridelab_app::params::ARGS.iter().copied());
        for arg in table {
            assert!(flags.iter().any(|f| f == arg.flag), "{} names no flag", arg.flag);
        }
    }
}
