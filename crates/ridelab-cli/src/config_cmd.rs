//! `ridelab config`.

use crate::common::ScenarioArgs;
use anyhow::Result;

/// Print the complete scenario as commented TOML.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  ridelab config > my.toml   # edit, then: ridelab modes --config my.toml")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
}

pub fn run(args: Args) -> Result<()> {
    crate::common::print_stdout(&args.scenario.load()?.to_commented_toml())
}
