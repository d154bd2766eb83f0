//! `ridelab identify`: model parameters from rig measurements (Sections 2.1 and 4.1).

use crate::common::{OutputArgs, ScenarioArgs};
use crate::plot::{Figure, Series};
use anyhow::{bail, Result};
use ridelab::identify::{examples, Identification};
use ridelab::table_file::Table;
use ridelab_app::commands::identify::Identify;
use std::fmt::Write;
use std::path::PathBuf;

/// Identify model parameters from a CSV of measurements.
#[derive(clap::Args, Debug)]
#[command(after_help = "Kinds and their columns:\n  \
fluid    field_kv_mm,shear_rate_1_s,shear_stress_pa   → fluid.alpha_pa, fluid.chi, fluid.viscosity_pa_s\n  \
spring   deflection_m,force_n                         → seat.ks_n_m\n  \
cushion  time_s,displacement_m,force_n                → seat.k2_n_m, seat.c2_ns_m (Eq. 20, X = amplitude)\n  \
damper   time_s,field_kv_mm,displacement_m,force_n    → damper.ke_n_m, damper.ce_ns_m, effective α and χ\n  \
damper --damper mr-spencer   time_s,coil_voltage_v,displacement_m,force_n → [damper.mr_spencer] (starting from the scenario's set)\n  \
damper --damper mr-tanh      time_s,coil_voltage_v,displacement_m,force_n → [damper.mr_tanh]\n\
MR loops are sines at held voltages (3 cycles or more each); the fit is bounded nonlinear least squares (argmin's Nelder-Mead).\n\n\
Examples:\n  ridelab identify --example cushion > cushion.csv\n  ridelab identify cushion cushion.csv\n  \
ridelab identify damper examples/data/damper.csv --emit-toml > damper.toml\n  \
ridelab identify --example mr-spencer > mr.csv; ridelab identify damper --damper mr-spencer mr.csv --emit-toml\n  ridelab identify fluid examples/data/fluid.csv --out results/fluid --json")]
pub struct Args {
    /// fluid, spring, cushion or damper.
    #[arg(value_name = "KIND", required_unless_present = "example")]
    kind: Option<String>,
    /// The measurement CSV.
    #[arg(value_name = "FILE", required_unless_present = "example")]
    file: Option<PathBuf>,
    /// Write a synthetic measurement of KIND (the paper's parameters with noise) to stdout, or to
    /// DIR/KIND.csv with --out.
    #[arg(long, value_name = "KIND", conflicts_with_all = ["kind", "file"])]
    example: Option<String>,
    /// Seed of --example's noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Excitation frequency of a cushion test, Hz (found from the data if not given).
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    freq: Option<f64>,
    /// Print the identified values as a scenario fragment to paste into a config.
    #[arg(long)]
    emit_toml: bool,
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    if args.example.is_some() && args.output.json {
        bail!("--example writes a measurement as CSV (on stdout, or KIND.csv with --out DIR); --json is for an identification's summary");
    }
    if let Some(kind) = &args.example {
        let d = examples::make(kind, &crate::common::built(&args.scenario.load()?)?, args.seed)?;
        let mut text = format!(
            "# synthetic {kind} measurement made by ridelab: {}; seed {}\n",
            d.description, args.seed
        );
        text.push_str(&d.headers.join(","));
        text.push('\n');
        for r in &d.rows {
            let cells: Vec<String> = r.iter().map(|v| format!("{v}")).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        return match args.output.dir()? {
            Some(dir) => crate::common::write_file(&dir.join(format!("{kind}.csv")), text.as_bytes()),
            None => crate::common::print_stdout(&text),
        };
    }
    let (Some(kind), Some(file)) = (&args.kind, &args.file) else {
        bail!("give KIND and FILE, or --example KIND")
    };
    let t = Table::read(file)?;
    let id = Identify { kind: kind.clone(), freq_hz: args.freq }.run(&args.scenario.input()?, &t)?;
    if let Some(dir) = args.output.dir()? {
        write(dir, &id, &t.path)?;
    }
    if args.emit_toml && !args.output.json {
        return crate::common::print_stdout(&id.to_toml());
    }
    let mut summary = serde_json::to_value(&id)?;
    for p in &id.params {
        let short = p.key.rsplit_once('.').map(|(_, k)| k).unwrap_or(&p.key);
        summary[short] = serde_json::json!(p.value);
        summary[format!("{short}_stderr")] = serde_json::json!(p.stderr);
    }
    args.output.finish(&summary, || text(&id))
}

/// Writes the data-against-fit figure and the scenario fragment of an identification into `dir`.
pub fn write(dir: &std::path::Path, id: &Identification, source: &str) -> Result<()> {
    let mut fig = Figure::new(
        format!("Identification: {} ({source})", id.kind),
        id.x_label.clone(),
        id.y_label.clone(),
    );
    for c in &id.curves {
        fig = fig.with(Series::markers(
            format!("{} measured", c.label),
            c.x.iter().copied().zip(c.measured.iter().copied()).collect(),
        ));
        let fitted: Vec<(f64, f64)> = c.x.iter().copied().zip(c.fitted.iter().copied()).collect();
        fig = fig.with(Series::line(format!("{} fit", c.label), fitted));
    }
    fig.save(dir, &format!("identify_{}", id.kind))?;
    crate::common::write_file(&dir.join(format!("identify_{}.toml", id.kind)), id.to_toml().as_bytes())?;
    Ok(())
}

fn text(id: &Identification) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "Identification: {}", id.kind);
    for p in &id.params {
        let _ = writeln!(o, "  {:<24} {:>14.6} ± {:.3e}", p.key, p.value, p.stderr);
    }
    let _ = writeln!(o, "  R² = {:.6}", id.r2);
    for n in &id.notes {
        let _ = writeln!(o, "  note: {n}");
    }
    for row in &id.table {
        let cells: Vec<String> = match row.as_object() {
            Some(m) => m.iter().map(|(k, v)| format!("{k} {v}")).collect(),
            None => vec![row.to_string()],
        };
        let _ = writeln!(o, "  {}", cells.join(", "));
    }
    o
}
