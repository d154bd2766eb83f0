//! `ridelab optimize`: the damper and controller design that lowers a_w most over a compare grid,
//! found by a particle swarm, with the Pareto front of a_w against suspension travel.

use crate::common::{OutputArgs, ScenarioArgs, WeightingArgs};
use crate::compare_cmd::{joined, names};
use crate::optimize_out;
use anyhow::Result;
use ridelab::grid::batched::Kernel;
use ridelab::optimize::{DesignVar, Evaluation, SearchSettings};
use ridelab_app::commands::optimize::{default_grid, Optimize, Searched, DEFAULT_SEARCH};
use std::fmt::Write;
use std::path::PathBuf;

/// Search damper and controller parameters for the lowest cushion a_w over a grid of rides.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Each --vary KEY=LO:HI is a decision variable: any real-valued key of `ridelab config` \
between two bounds. Every design rides the same grid (roads × speeds × driver masses × seeds: the same \
random roads for every candidate, so that designs differ by design, not by noise), passive beside each \
controller as its reference. The objective is the cushion a_w (Wk) averaged over the grid; a design is \
feasible with no end-stop hit and, with --max-travel-rms-m, travel r.m.s. within it (the field stays within \
its limit by the semi-active stage). Each controller is searched on its own by a particle swarm (argmin), \
seeded by --search-seed. The damper's geometry keys change F_ER through Eq. 8; c_e is its own variable \
with damper.parameter_mode = \"identified\" (the default) and follows from Eqs. 2-6 in \"design\" mode. \
Files: optimize_evaluations.csv (every design), optimize_front.csv (the Pareto front of a_w against travel \
r.m.s. among the feasible designs evaluated; --front-points N adds N searches under travel limits to fill it \
in), optimize_front.svg/png; --json prints the summary with every evaluation under `rows`.\n\n\
Examples:\n  ridelab optimize --vary control.skyhook.c_sky_ns_m=0:5000 --vary damper.ce_ns_m=100:1600 \
--controllers passive,skyhook --roads paved --out results/optimize --emit-toml results/best.toml\n  \
ridelab ride --config results/best.toml --json     # one road, mass and seed: the reported a_w"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// A decision variable: KEY=LO:HI (repeat for more).
    #[arg(long = "vary", value_name = "KEY=LO:HI", value_parser = vary, required = true)]
    vary: Vec<DesignVar>,
    /// Controllers, comma-separated; each gets its own search (passive: the best passive damping).
    #[arg(long, default_value_t = names(&default_grid().controllers))]
    controllers: String,
    /// Roads, comma-separated (as `ride --road`).
    #[arg(long, default_value_t = default_grid().roads.join(","))]
    roads: String,
    /// Speeds, m/s, comma-separated; 0 = each preset's own speed.
    #[arg(long, default_value_t = joined(&default_grid().speeds_m_s))]
    speeds: String,
    /// Driver masses, kg, comma-separated.
    #[arg(long, default_value_t = joined(&default_grid().driver_masses_kg))]
    driver_masses: String,
    /// Road seeds per cell: 1..=N, the same for every design.
    #[arg(long, default_value_t = default_grid().seeds)]
    seeds: u64,
    /// Evaluated time of each ride, s.
    #[arg(long, default_value_t = default_grid().duration_s, allow_hyphen_values = true)]
    duration: f64,
    /// Constraint: the mean suspension travel r.m.s. at most this, m.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    max_travel_rms_m: Option<f64>,
    /// Particles: designs per generation.
    #[arg(long, default_value_t = DEFAULT_SEARCH.particles)]
    particles: usize,
    /// Generations after the first.
    #[arg(long, default_value_t = DEFAULT_SEARCH.generations)]
    generations: usize,
    /// ε-constraint searches that fill in the Pareto front: after the first search, N more, each
    /// as long, under travel r.m.s. limits from the least travel seen up to the best design's.
    #[arg(long, value_name = "N", default_value_t = 0)]
    front_points: usize,
    /// Seed of the swarm.
    #[arg(long, default_value_t = DEFAULT_SEARCH.seed)]
    search_seed: u64,
    /// Threads (0 = all cores); the designs and numbers are the same for any count.
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// The path of the rides, as in `compare --kernel`.
    #[arg(long, default_value = "auto", value_parser = crate::compare_cmd::kernel)]
    kernel: Kernel,
    #[command(flatten)]
    weighting: WeightingArgs,
    #[command(flatten)]
    work: crate::common::WorkArgs,
    /// Write the best feasible design as a scenario file (its controller selected; with one road,
    /// speed, mass and seed, the ride too, so that `ridelab ride --config FILE` gives its a_w).
    #[arg(long, value_name = "FILE", value_parser = crate::common::writable_file)]
    emit_toml: Option<PathBuf>,
    /// Also write every evaluation as a Parquet file (the columns of optimize_evaluations.csv,
    /// units in each field's metadata, the search in the file's, `ridelab.optimize`).
    #[arg(long, value_name = "FILE", value_parser = crate::common::writable_file)]
    parquet: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

fn vary(s: &str) -> Result<DesignVar, String> {
    DesignVar::parse(s).map_err(|e| e.to_string())
}

pub fn run(args: Args) -> Result<()> {
    let lists = [&args.controllers, &args.roads, &args.speeds, &args.driver_masses];
    let mut report = Optimize {
        vary: args.vary.clone(),
        grid: crate::compare_cmd::compare_grid(lists.map(String::as_str), args.seeds, args.duration)?,
        max_travel_rms_m: args.max_travel_rms_m,
        search: SearchSettings {
            particles: args.particles,
            generations: args.generations,
            seed: args.search_seed,
        },
        front_points: args.front_points,
        threads: args.threads,
        kernel: args.kernel,
        weighting_method: args.weighting.weighting_method,
        max_ride_steps: args.work.max_ride_steps,
    }
    .run(&args.scenario.input()?)?;
    if let Some(path) = &args.emit_toml {
        optimize_out::emit_toml(path, &mut report)?;
    }
    if let Some(dir) = args.output.dir()? {
        optimize_out::write(dir, &report)?;
    }
    if let Some(path) = &args.parquet {
        optimize_out::parquet(path, &report)?;
    }
    let mode = report.mode;
    args.output.finish(&report, || format!("c_e of the ER damper: {mode} mode\n{}", table(&report.searched)))
}

fn table(searched: &[Searched]) -> String {
    let mut o = String::new();
    for s in searched {
        let given = &s.search.main.evaluations[0];
        let _ = writeln!(o, "{}: {} designs", s.problem.controller(), s.evaluations());
        let _ = writeln!(o, "  scenario's design: {}", line(given));
        let passive = &s.search.main.passive_scenario;
        let _ = writeln!(o, "  ... field off:     {}", line(passive));
        match s.search.best() {
            Some(e) => {
                let _ = writeln!(o, "  best feasible:     {}", line(e));
                let _ = writeln!(
                    o,
                    "  best over the scenario's passive seat: {:.3}×",
                    e.aw_m_s2 / passive.aw_m_s2
                );
            }
            None => {
                let _ = writeln!(o, "  no feasible design");
            }
        }
        let _ = writeln!(o, "  Pareto front (a_w vs travel): {} designs", s.search.front.len());
    }
    o
}

fn line(e: &Evaluation) -> String {
    let set: Vec<String> = e.set.keys.iter().zip(&e.set.values).map(|(k, v)| format!("{k}={v:.6}")).collect();
    format!(
        "a_w {:.4} m/s² ({:.3}× its passive), travel {:.2} mm, {} hits [{}]",
        e.aw_m_s2,
        e.aw_rel_passive,
        e.travel_rms_m * 1e3,
        e.end_stop_hits,
        set.join(", ")
    )
}
