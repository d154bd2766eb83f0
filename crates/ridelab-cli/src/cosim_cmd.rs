//! `ridelab cosim`: the seat block driven from a file of floor motion, one communication step
//! per row with the inputs held over it, as a co-simulation master (or the FMU's importer) would.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs};
use anyhow::Result;
use ridelab::table_file::Table;
use ridelab_app::commands::cosim::{Cosim, FloorMotion};
use std::path::PathBuf;

/// Drive the seat block with a floor motion held over each step, as an external simulator would.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "INPUT.csv has the columns time_s, floor_m and floor_velocity_m_s at a uniform step that is a whole \
multiple of sim.dt_s. Row k's inputs are held from time_s[k] to time_s[k+1]; the outputs at time_s[k+1] go to \
cosim.csv (with --out): time_s and every output of the block (q1_m, q2_m, travel_m, cushion_accel_m_s2, \
damper_force_n, demand_n, field_kv_mm). The same protocol as an FMI importer's with `ridelab fmu`.\n\n\
Example:\n  ridelab cosim floor.csv --controller smc --out results/cosim --json"
)]
pub struct Args {
    /// The floor motion (time_s, floor_m, floor_velocity_m_s).
    #[arg(value_name = "INPUT.csv")]
    input: PathBuf,
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let input = args.scenario.input()?;
    let t = Table::read(&args.input)?;
    let floor = FloorMotion {
        time_s: t.column("time_s")?,
        floor_m: t.column("floor_m")?,
        floor_velocity_m_s: t.column("floor_velocity_m_s")?,
        source: &t.path,
        line_of: &|k| t.line_of(k),
    };
    let report = Cosim { control: args.control.request() }.run(&input, &floor)?;
    if let Some(dir) = args.output.dir()? {
        let mut named: Vec<(&str, &[f64])> = vec![("time_s", &report.time_s)];
        named.extend(report.outputs.iter().zip(&report.columns).map(|(n, c)| (*n, c.as_slice())));
        write_columns(&dir.join("cosim.csv"), &named)?;
    }
    let (lo, hi) = report.q2_range_m;
    args.output.finish(&report, || {
        format!(
            "cosim: {} steps of the {} seat block to {} s; q2 from {lo:.5} to {hi:.5} m\n",
            report.time_s.len(),
            report.controller.name(),
            report.time_s.last().copied().unwrap_or_default()
        )
    })
}
