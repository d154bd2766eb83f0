//! `ridelab merge`: the shards of a `sweep` or `compare` run joined into the files of one run.

use crate::common::OutputArgs;
use anyhow::Result;
use std::path::PathBuf;

/// Join the --out directories of `sweep --shard I/N` (or `compare --shard`) into one run's files.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "The directories hold sweep.shard.json (or compare.shard.json) and sweep.csv; every shard \
1..N of one plan must be given once, in any order. The files written (sweep.csv, sweep_summary.csv, the plot, \
summary.json, --parquet) and --json are those of the run without --shard, byte for byte.\n\n\
Example:\n  for i in 1 2 3 4; do ridelab sweep --set control.smc.k=10:100:8 --shard $i/4 --out part$i & done; wait\n  \
ridelab merge part1 part2 part3 part4 --out results/sweep"
)]
pub struct Args {
    /// The shards' output directories.
    #[arg(required = true, value_name = "DIR")]
    shards: Vec<PathBuf>,
    /// Also write the rows as a Parquet file.
    #[arg(long, value_name = "FILE", value_parser = crate::common::writable_file)]
    parquet: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let result = crate::sweep_output::read_shards(&args.shards)?;
    result.finish(&args.output, args.parquet.as_deref(), None)
}
