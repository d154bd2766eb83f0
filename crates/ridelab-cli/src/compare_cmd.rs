//! `ridelab compare`: a grid of rides over controllers, roads, speeds, masses and seeds.

use crate::common::{list, number, progress_bar, OutputArgs, ScenarioArgs, Settings, WeightingArgs};
use crate::sweep_output::{manifest, GridCommand, GridResult};
use anyhow::Result;
use ridelab::control::ControllerKind;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare::CompareGrid;
use ridelab::grid::Shard;
use ridelab::scenario::Scenario;
use ridelab::sweep::{SweepAxis, SweepPlan};
use ridelab_app::Caller;
use std::path::PathBuf;

/// Compare controllers over a grid of roads, speeds, driver masses and seeds, in parallel.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Each cell is one ride; every metric is also given relative to passive on the same road, \
speed, mass and seed. Runs on all cores; only the metrics of each ride are kept. Files: compare.csv (a row per ride), \
compare_summary.csv (per controller, road and speed over seeds and masses), compare_aw.svg/png.\n\n\
Examples:\n  ridelab compare\n  ridelab compare --controllers passive,skyhook,smc --roads asphalt,paved,iso8608:C \
--speeds 10,20 --driver-masses 50,65,80 --seeds 3 --duration 60 --out results/compare\n  \
ridelab compare --seeds 100 --shard 2/8 --out results/part2   # one of 8 jobs; join with `ridelab merge`"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    grid: GridArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// The grid of `compare` and `sweep`, how it runs and where its rows go besides `--out`.
#[derive(clap::Args, Debug)]
pub struct GridArgs {
    /// Controllers, comma-separated (default: the paper's and the classic laws; any of
    /// `ridelab config`'s control.controller).
    #[arg(long, default_value_t = table_controllers())]
    controllers: String,
    /// Roads, comma-separated (as `ride --road`).
    #[arg(long, default_value = "asphalt,paved")]
    roads: String,
    /// Speeds, m/s, comma-separated; 0 = each preset's own speed.
    #[arg(long, default_value = "0")]
    speeds: String,
    /// Driver masses, kg, comma-separated (the controllers keep the nominal mass).
    #[arg(long, default_value = "50,65")]
    driver_masses: String,
    /// Seeds per cell: 1..=N.
    #[arg(long, default_value_t = 2)]
    seeds: u64,
    /// Evaluated time of each ride, s.
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true)]
    duration: f64,
    /// Threads (0 = all cores); the numbers are the same for any count.
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Run only part I of N of the grid's cells (1 <= I <= N), e.g. `$SLURM_ARRAY_TASK_ID/N`;
    /// `ridelab merge` joins the parts' --out directories into the files of one run.
    #[arg(long, value_name = "I/N", value_parser = shard)]
    shard: Option<Shard>,
    #[command(flatten)]
    pub weighting: WeightingArgs,
    /// Also write the rows as a Parquet file (units in each field's metadata).
    #[arg(long, value_name = "FILE", value_parser = crate::common::writable_file)]
    parquet: Option<PathBuf>,
    /// `auto`: the paper's seat (ER damper, rigid driver, time-domain weighting) on the batched
    /// SIMD kernel, 8 rides at once, on the widest instructions of this CPU (`avx512`, `avx2`, or
    /// the build's baseline, `portable`: each can be asked for), other cells one ride at a time;
    /// `scalar`: every ride one at a time. The rows are the same bytes on every path; which ran
    /// is said on stderr.
    #[arg(long, default_value = "auto", value_parser = kernel)]
    kernel: Kernel,
}

/// `--kernel NAME` (also `optimize`'s).
pub fn kernel(s: &str) -> Result<Kernel, String> {
    s.parse::<Kernel>().map_err(|e| e.to_string())
}

fn shard(s: &str) -> Result<Shard, String> {
    Shard::parse(s).map_err(|e| e.to_string())
}

impl GridArgs {
    /// Runs the plan of `axes` over this grid on `scenario` and writes what `output` asks for.
    pub fn run(
        &self,
        command: GridCommand,
        scenario: &Scenario,
        axes: Vec<SweepAxis>,
        output: &OutputArgs,
    ) -> Result<()> {
        let lists = [&self.controllers, &self.roads, &self.speeds, &self.driver_masses];
        let grid = compare_grid(lists.map(String::as_str), self.seeds, self.duration)?;
        crate::common::built(scenario)?;
        let plan = SweepPlan { axes, grid };
        let shard = self.shard.unwrap_or_default();
        let prepared = plan.prepare(scenario, shard)?.with_kernel(self.kernel)?;
        eprintln!("{}", prepared.kernel_use());
        let described = describe(&plan, scenario)?;
        let bar = progress_bar(prepared.rides() as u64, "rides");
        let rows = prepared.run(self.threads, &|| bar.inc(1))?;
        bar.finish_and_clear();
        let manifest = manifest(command, shard, plan.cells(), &described);
        let result = GridResult { command, keys: plan.keys(), rows, plan: described };
        result.finish(output, self.parquet.as_deref(), manifest.as_ref())
    }
}

/// The grid of the comma-separated `--controllers`, `--roads`, `--speeds` and `--driver-masses`
/// (also `optimize`'s).
/// The controllers of the comparison tables, as `--controllers` takes them.
fn table_controllers() -> String {
    ControllerKind::TABLE.iter().map(|k| k.name()).collect::<Vec<_>>().join(",")
}

pub fn compare_grid(
    [controllers, roads, speeds, masses]: [&str; 4],
    seeds: u64,
    duration_s: f64,
) -> Result<CompareGrid> {
    Ok(CompareGrid {
        controllers: list(controllers, "controllers", |x| x.parse::<ControllerKind>().map_err(Into::into))?,
        roads: list(roads, "roads", |x| Ok(x.to_string()))?,
        speeds_m_s: list(speeds, "speeds", number)?,
        driver_masses_kg: list(masses, "driver-masses", number)?,
        seeds,
        duration_s,
    })
}

/// The plan as JSON: axes, grid and the scenario's TOML (what makes two shards parts of one run).
fn describe(plan: &SweepPlan, scenario: &Scenario) -> Result<serde_json::Value> {
    let g = &plan.grid;
    let axes: Vec<serde_json::Value> =
        plan.axes.iter().map(|a| serde_json::json!({ "key": a.key, "values": a.values })).collect();
    Ok(serde_json::json!({
        "axes": axes,
        "controllers": g.controllers,
        "roads": g.roads,
        "speeds_m_s": g.speeds_m_s,
        "driver_masses_kg": g.driver_masses_kg,
        "seeds": g.seeds,
        "duration_s": g.duration_s,
        "scenario": toml::to_string(scenario)?,
    }))
}

pub fn run(args: Args) -> Result<()> {
    let scenario = args.scenario.load_with(Settings::new(Caller::Cli).with(&args.grid.weighting))?;
    args.grid.run(GridCommand::Compare, &scenario, Vec::new(), &args.output)
}
