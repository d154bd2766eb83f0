//! `ridelab config`.

use crate::common::ScenarioArgs;
use anyhow::Result;
use ridelab_app::commands::config::Config;

/// Print the complete scenario as commented TOML.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:\n  ridelab config > my.toml   # edit, then: ridelab modes --config my.toml")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
}

pub fn run(args: Args) -> Result<()> {
    crate::common::print_stdout(&Config.run(&args.scenario.input()?)?.to_commented_toml())
}
