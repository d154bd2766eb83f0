//! `ridelab cosim`: the seat block driven from a file of floor motion, one communication step
//! per row with the inputs held over it, as a co-simulation master (or the FMU's importer) would.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs, Settings};
use crate::table_input::Table;
use anyhow::{bail, Result};
use ridelab_app::Caller;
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
    let scenario = args.scenario.load_with(Settings::new(Caller::Cli).with(&args.control))?;
    let kind = scenario.control.controller;
    let system = crate::common::built(&scenario)?;
    let t = Table::read(&args.input)?;
    let (time, q0, v0) = (t.column("time_s")?, t.column("floor_m")?, t.column("floor_velocity_m_s")?);
    if time.len() < 2 {
        bail!("{}: at least 2 rows are needed, got {}", t.path, time.len());
    }
    let mut block = system.seat_block(kind)?;
    let names: Vec<&'static str> = block.outputs().iter().map(|s| s.name).collect();
    let mut cols: Vec<Vec<f64>> = vec![Vec::with_capacity(time.len()); names.len() + 1];
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let q2 = block.output_index("q2_m")?;
    for k in 0..time.len() - 1 {
        block.set_input(0, q0[k]);
        block.set_input(1, v0[k]);
        block
            .step(time[k + 1] - time[k])
            .map_err(|e| anyhow::anyhow!("{}:{}: {e}", t.path, t.line_of(k + 1)))?;
        cols[0].push(time[k + 1]);
        for (i, c) in cols[1..].iter_mut().enumerate() {
            c.push(block.output(i));
        }
        lo = lo.min(block.output(q2));
        hi = hi.max(block.output(q2));
    }
    if let Some(dir) = args.output.dir()? {
        let mut named: Vec<(&str, &[f64])> = vec![("time_s", &cols[0])];
        named.extend(names.iter().zip(&cols[1..]).map(|(n, c)| (*n, c.as_slice())));
        write_columns(&dir.join("cosim.csv"), &named)?;
    }
    let summary = serde_json::json!({
        "controller": kind.name(),
        "steps": time.len() - 1,
        "end_time_s": time[time.len() - 1],
        "q2_range_m": [lo, hi],
        "outputs": names,
    });
    args.output.finish(&summary, || {
        format!(
            "cosim: {} steps of the {} seat block to {} s; q2 from {lo:.5} to {hi:.5} m\n",
            time.len() - 1,
            kind.name(),
            time[time.len() - 1]
        )
    })
}
