//! `ridelab compare`: a grid of rides over controllers, roads, speeds, masses and seeds.

use crate::common::{list, number, OutputArgs, ScenarioArgs, WeightingArgs};
use crate::sweep_output::GridResult;
use anyhow::Result;
use ridelab::control::ControllerKind;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare::CompareGrid;
use ridelab::grid::Shard;
use ridelab::sweep::SweepAxis;
use ridelab_app::commands::grid::{self, Grid};
use ridelab_app::commands::merge::{manifest, GridCommand};
use ridelab_app::Input;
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
    #[arg(long, default_value_t = names(&grid::default_grid().controllers))]
    controllers: String,
    /// Roads, comma-separated (as `ride --road`).
    #[arg(long, default_value_t = grid::DEFAULT_ROADS.join(","))]
    roads: String,
    /// Speeds, m/s, comma-separated; 0 = each preset's own speed.
    #[arg(long, default_value_t = joined(&grid::DEFAULT_SPEEDS_M_S))]
    speeds: String,
    /// Driver masses, kg, comma-separated (the controllers keep the nominal mass).
    #[arg(long, default_value_t = joined(&grid::DEFAULT_DRIVER_MASSES_KG))]
    driver_masses: String,
    /// Seeds per cell: 1..=N.
    #[arg(long, default_value_t = grid::DEFAULT_SEEDS)]
    seeds: u64,
    /// Evaluated time of each ride, s.
    #[arg(long, default_value_t = grid::DEFAULT_DURATION_S, allow_hyphen_values = true)]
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
    #[command(flatten)]
    work: crate::common::WorkArgs,
}

/// `--kernel NAME` (also `optimize`'s).
pub fn kernel(s: &str) -> Result<Kernel, String> {
    s.parse::<Kernel>().map_err(|e| e.to_string())
}

/// Numbers as a comma-separated list.
pub fn joined(values: &[f64]) -> String {
    values.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
}

fn shard(s: &str) -> Result<Shard, String> {
    Shard::parse(s).map_err(|e| e.to_string())
}

impl GridArgs {
    /// The grid request at every point of `axes`.
    pub fn request(&self, axes: Vec<SweepAxis>) -> Result<Grid> {
        let lists = [&self.controllers, &self.roads, &self.speeds, &self.driver_masses];
        Ok(Grid {
            axes,
            grid: compare_grid(lists.map(String::as_str), self.seeds, self.duration)?,
            weighting_method: self.weighting.weighting_method,
            threads: self.threads,
            shard: self.shard.unwrap_or_default(),
            kernel: self.kernel,
            max_ride_steps: self.work.max_ride_steps,
        })
    }

    /// Runs the plan of `axes` over this grid on `input` and writes what `output` asks for.
    pub fn run(
        &self,
        command: GridCommand,
        input: &Input,
        axes: Vec<SweepAxis>,
        output: &OutputArgs,
    ) -> Result<()> {
        let report = self.request(axes)?.run(input)?;
        let manifest = manifest(command, report.shard, report.cells, &report.plan);
        let result = GridResult { command, keys: report.keys, rows: report.rows, plan: report.plan };
        result.finish(output, self.parquet.as_deref(), manifest.as_ref())
    }
}

/// Controllers as `--controllers` takes them.
pub fn names(controllers: &[ControllerKind]) -> String {
    controllers.iter().map(|k| k.name()).collect::<Vec<_>>().join(",")
}

/// The grid of the comma-separated `--controllers`, `--roads`, `--speeds` and `--driver-masses`
/// (also `optimize`'s).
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

pub fn run(args: Args) -> Result<()> {
    args.grid.run(GridCommand::Compare, &args.scenario.input()?, Vec::new(), &args.output)
}
