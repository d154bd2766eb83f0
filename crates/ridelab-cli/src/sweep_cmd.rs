//! `ridelab sweep`: the compare grid over every combination of any scenario keys' values.

use crate::common::{ModelArgs, OutputArgs};
use crate::compare_cmd::GridArgs;
use anyhow::Result;
use ridelab::sweep::SweepAxis;
use ridelab_app::commands::merge::GridCommand;
use ridelab_app::{Caller, Input};

/// Sweep any scenario keys over the compare grid: the cartesian product, run in parallel.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Each --set KEY=VALUES is one axis: `A,B,C` a list, `LO:HI:N` N points from LO to HI \
inclusive; KEY is any numeric key of `ridelab config`. Every combination of the axes' values is a scenario of its own, \
run over the whole grid (controllers × roads × speeds × driver masses × seeds), passive included as the reference; \
every point is checked before the first ride. Files: sweep.csv (a row per ride, the swept keys first), \
sweep_summary.csv (mean, sd, min, max over the seeds of each set value, controller, road, speed and mass), \
sweep_aw.svg/png (mean a_w against the first key).\n\n\
Examples:\n  ridelab sweep --set control.smc.k=10,35,100 --set damper.ce_ns_m=400:1600:7 --controllers smc,skyhook \
--roads paved --speeds 7 --driver-masses 50,65 --seeds 4 --duration 100 --out results/sweep --parquet results/sweep.parquet\n  \
sbatch --array=1-16 --wrap 'ridelab sweep … --shard $SLURM_ARRAY_TASK_ID/16 --out part$SLURM_ARRAY_TASK_ID'\n  \
ridelab merge part* --out results/sweep      # the files of one run, byte for byte"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ModelArgs,
    /// An axis: KEY=A,B,C or KEY=LO:HI:N (repeat for more axes; the first is outermost).
    #[arg(long = "set", value_name = "KEY=VALUES", value_parser = axis)]
    set: Vec<SweepAxis>,
    #[command(flatten)]
    grid: GridArgs,
    #[command(flatten)]
    output: OutputArgs,
}

fn axis(s: &str) -> Result<SweepAxis, String> {
    SweepAxis::parse(s).map_err(|e| e.to_string())
}

pub fn run(args: Args) -> Result<()> {
    let input = Input::new(args.scenario.file()?, Caller::Cli).with(&args.scenario.models());
    args.grid.run(GridCommand::Sweep, &input, args.set, &args.output)
}
