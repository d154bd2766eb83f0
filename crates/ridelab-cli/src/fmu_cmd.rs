//! `ridelab fmu`: the seat as an FMI 2.0 Co-Simulation FMU for the user's own vehicle model.

use crate::common::{print_stdout, write_file, ControlArgs, ScenarioArgs, Settings};
use anyhow::{bail, Context, Result};
use ridelab_app::Caller;
use ridelab_fmu::vars::{guid, Causality, VARS};
use ridelab_fmu::{model_description_xml, MODEL_IDENTIFIER};
use std::io::Write;
use std::path::PathBuf;

/// Write an FMI 2.0 Co-Simulation FMU of the seat (damper, driver, controller, semi-active stage).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "The FMU steps the seat at the scenario's sim.dt_s and accepts any communication step that is a \
whole multiple of it; its inputs floor_m and floor_velocity_m_s are held over each step; its outputs are q1_m, q2_m, \
travel_m, cushion_accel_m_s2, damper_force_n, demand_n and field_kv_mm. The controller is chosen here; the driver mass, \
the damper's and the controllers' parameters, the field limit and the sample rate are parameters (scenario keys, fixed \
after initialisation). The binary is this machine's (binaries/linux64 here, needing this glibc or newer); build on \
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

/// FMI 2.0's name of this platform's binary folder and the library's file name and extension.
fn platform() -> Result<(&'static str, &'static str, &'static str)> {
    Ok(match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => ("linux64", "libridelab_fmu.so", "so"),
        ("macos", _) => ("darwin64", "libridelab_fmu.dylib", "dylib"),
        ("windows", "x86_64") => ("win64", "ridelab_fmu.dll", "dll"),
        (os, arch) => bail!("no FMI 2.0 platform folder for {os} on {arch}"),
    })
}

pub fn run(args: Args) -> Result<()> {
    let scenario = args.scenario.load_with(Settings::new(Caller::Cli).with(&args.control))?;
    let kind = scenario.control.controller;
    if args.file.extension().and_then(|e| e.to_str()) != Some("fmu") {
        bail!("the FMU's file name must end in .fmu, got {}", args.file.display());
    }
    let (dir, lib_name, ext) = platform()?;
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
    let xml = model_description_xml(&scenario);
    let bytes = pack(
        &xml,
        &binary,
        &format!("binaries/{dir}/{MODEL_IDENTIFIER}.{ext}"),
        &scenario.to_commented_toml(),
    )?;
    write_file(&args.file, &bytes)?;
    let names = |c: Causality| VARS.iter().filter(|v| v.causality == c).map(|v| v.name).collect::<Vec<_>>();
    let summary = serde_json::json!({
        "fmu": args.file.display().to_string(),
        "fmi_version": "2.0",
        "kind": "co-simulation",
        "model_identifier": MODEL_IDENTIFIER,
        "guid": guid(),
        "platform": dir,
        "controller": kind.name(),
        "step_s": scenario.sim.dt_s,
        "inputs": names(Causality::Input),
        "outputs": names(Causality::Output),
        "parameters": names(Causality::Parameter),
        "bytes": bytes.len(),
    });
    let text = if args.json {
        serde_json::to_string(&summary)? + "\n"
    } else {
        format!(
            "FMU {} ({} bytes): FMI 2.0 co-simulation, {} controller, step {} s, binary {dir}\n\
             inputs: {}\noutputs: {}\nparameters: {} scenario keys (fixed after initialisation)\n",
            args.file.display(),
            bytes.len(),
            kind.name(),
            scenario.sim.dt_s,
            names(Causality::Input).join(", "),
            names(Causality::Output).join(", "),
            names(Causality::Parameter).len()
        )
    };
    print_stdout(&text)
}

/// The zip of an FMU: modelDescription.xml, the binary, the scenario in resources/.
fn pack(xml: &str, binary: &[u8], binary_path: &str, scenario_toml: &str) -> Result<Vec<u8>> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut z = zip::ZipWriter::new(&mut buf);
        let opts =
            zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let exe = opts.unix_permissions(0o755);
        z.start_file("modelDescription.xml", opts)?;
        z.write_all(xml.as_bytes())?;
        z.start_file(binary_path, exe)?;
        z.write_all(binary)?;
        z.start_file("resources/scenario.toml", opts)?;
        z.write_all(scenario_toml.as_bytes())?;
        z.finish()?;
    }
    Ok(buf.into_inner())
}
