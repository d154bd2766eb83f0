//! `ridelab fmu`: the seat as an FMI 2.0 Co-Simulation FMU for the user's own vehicle model.

use crate::common::{print_stdout, write_file, ControlArgs, ScenarioArgs};
use anyhow::{bail, Context, Result};
use ridelab_app::commands::fmu::{platform, Fmu};
use ridelab_fmu::vars::Causality;
use std::path::PathBuf;

/// Write an FMI 2.0 Co-Simulation FMU of the seat (damper, driver, controller, semi-active stage).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "The FMU steps the seat at the scenario's sim.dt_s and accepts any communication step that is a \
whole multiple of it; its inputs floor_m and floor_velocity_m_s are held over each step; its outputs are q1_m, q2_m, \
travel_m, cushion_accel_m_s2, damper_force_n, demand_n and the damper's command (field_kv_mm of the ER damper, \
coil_voltage_v or current_a of the others; head_accel_m_s2 too for an occupant with a head). The seat is the scenario's: \
its damper (a table damper's file goes into the FMU's resources), occupant, spring, friction and end stops. The \
controller is chosen here; the numeric keys its models read are parameters (the driver mass, the damper's, the \
elements', the controllers', the sample rate; scenario keys, fixed after initialisation; --json lists them). The binary is this machine's (binaries/linux64 here, needing this glibc or newer); build on \
Windows or macOS for those platforms.\n\nExamples:\n  ridelab fmu results/seat.fmu --controller smc\n  \
ridelab fmu results/seat_skyhook.fmu --controller skyhook --config my.toml --json"
)]
pub struct Args {
    /// Where to write the FMU.
    #[arg(value_name = "FILE.fmu")]
    file: PathBuf,
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// The FMU's shared library (default: libridelab_fmu beside this executable; `cargo build --release` makes it).
    #[arg(long, value_name = "PATH")]
    library: Option<PathBuf>,
    /// Print the summary as one JSON object on stdout.
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> Result<()> {
    let input = args.scenario.input()?;
    if args.file.extension().and_then(|e| e.to_str()) != Some("fmu") {
        bail!("the FMU's file name must end in .fmu, got {}", args.file.display());
    }
    let (_, lib_name, _) = platform()?;
    let library = match args.library {
        Some(p) => p,
        None => std::env::current_exe()?
            .parent()
            .map(|d| d.join(lib_name))
            .unwrap_or_else(|| PathBuf::from(lib_name)),
    };
    let binary = std::fs::read(&library).with_context(|| {
        format!("cannot read the FMU library {} (build it with `cargo build --release -p ridelab-fmu`, or give --library)", library.display())
    })?;
    let report = Fmu { control: args.control.request() }.run(&input, &binary)?;
    write_file(&args.file, &report.bytes)?;
    let summary = report.summary(&args.file.display().to_string());
    let text = if args.json {
        serde_json::to_string(&summary)? + "\n"
    } else {
        format!(
            "FMU {} ({} bytes): FMI 2.0 co-simulation, {} damper, {} controller, step {} s, binary {}\n\
             inputs: {}\noutputs: {}\nparameters: {} scenario keys (fixed after initialisation)\n",
            args.file.display(),
            report.bytes.len(),
            report.damper,
            report.controller.name(),
            report.step_s,
            report.platform,
            report.names(Causality::Input).join(", "),
            report.names(Causality::Output).join(", "),
            report.names(Causality::Parameter).len()
        )
    };
    print_stdout(&text)
}
