//! `ridelab optimize`: the damper and controller design that lowers a_w most over a compare grid,
//! found by a particle swarm, with the Pareto front of a_w against suspension travel.

use crate::common::{progress_bar, OutputArgs, ScenarioArgs, WeightingArgs};
use crate::plot::{Figure, Series};
use anyhow::Result;
use ridelab::experiments::batched::Kernel;
use ridelab::experiments::compare::CompareGrid;
use ridelab::optimize::{self, DesignProblem, DesignVar, Evaluation, Outcome, SearchSettings};
use serde_json::json;
use std::fmt::Write;
use std::path::{Path, PathBuf};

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
r.m.s. among the feasible designs evaluated), optimize_front.svg/png.\n\n\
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
    #[arg(long, default_value = "skyhook")]
    controllers: String,
    /// Roads, comma-separated (as `ride --road`).
    #[arg(long, default_value = "paved")]
    roads: String,
    /// Speeds, m/s, comma-separated; 0 = each preset's own speed.
    #[arg(long, default_value = "0")]
    speeds: String,
    /// Driver masses, kg, comma-separated.
    #[arg(long, default_value = "50,65")]
    driver_masses: String,
    /// Road seeds per cell: 1..=N, the same for every design.
    #[arg(long, default_value_t = 1)]
    seeds: u64,
    /// Evaluated time of each ride, s.
    #[arg(long, default_value_t = 30.0, allow_hyphen_values = true)]
    duration: f64,
    /// Constraint: the mean suspension travel r.m.s. at most this, m.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    max_travel_rms_m: Option<f64>,
    /// Particles: designs per generation.
    #[arg(long, default_value_t = 16)]
    particles: usize,
    /// Generations after the first.
    #[arg(long, default_value_t = 10)]
    generations: usize,
    /// Seed of the swarm.
    #[arg(long, default_value_t = 1)]
    search_seed: u64,
    /// Threads (0 = all cores); the designs and numbers are the same for any count.
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// The path of the rides, as in `compare --kernel`.
    #[arg(long, default_value = "auto", value_parser = crate::compare_cmd::kernel)]
    kernel: Kernel,
    #[command(flatten)]
    weighting: WeightingArgs,
    /// Write the best feasible design as a scenario file (its controller selected; with one road,
    /// speed, mass and seed, the ride too, so that `ridelab ride --config FILE` gives its a_w).
    #[arg(long, value_name = "FILE", value_parser = crate::common::writable_file)]
    emit_toml: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

fn vary(s: &str) -> Result<DesignVar, String> {
    DesignVar::parse(s).map_err(|e| e.to_string())
}

/// One controller's search.
struct Searched {
    problem: DesignProblem,
    outcome: Outcome,
}

pub fn run(args: Args) -> Result<()> {
    let mut scenario = args.scenario.load()?;
    args.weighting.apply(&mut scenario);
    crate::common::built(&scenario)?;
    let lists = [&args.controllers, &args.roads, &args.speeds, &args.driver_masses];
    let grid = crate::compare_cmd::compare_grid(lists.map(String::as_str), args.seeds, args.duration)?;
    let settings =
        SearchSettings { particles: args.particles, generations: args.generations, seed: args.search_seed };
    let problems = grid
        .controllers
        .iter()
        .map(|&k| {
            DesignProblem::new(&scenario, args.vary.clone(), k, &grid, args.max_travel_rms_m, args.kernel)
        })
        .collect::<ridelab::Result<Vec<_>>>()?;
    let rides: usize = problems.iter().map(|p| settings.rides(p)).sum();
    let bar = progress_bar(rides as u64, "rides");
    let mut searched = Vec::with_capacity(problems.len());
    for problem in problems {
        bar.set_message(problem.controller().to_string());
        let outcome = optimize::optimize(&problem, settings, args.threads, &|| bar.inc(1))?;
        searched.push(Searched { problem, outcome });
    }
    bar.finish_and_clear();
    let best = overall_best(&searched);
    if let Some(path) = &args.emit_toml {
        let (s, e) = best.ok_or_else(|| anyhow::anyhow!("--emit-toml: no design met every constraint"))?;
        crate::common::write_file(path, best_toml(s, e, &grid)?.as_bytes())?;
    }
    if let Some(dir) = args.output.dir()? {
        write(dir, &searched)?;
    }
    let mode = serde_json::to_value(scenario.damper.parameter_mode)?;
    let summary = summary(&searched, &grid, settings, best, args.emit_toml.as_deref(), &mode);
    args.output.finish(&summary, || {
        format!("c_e of the ER damper: {} mode\n{}", mode.as_str().unwrap_or_default(), table(&searched))
    })
}

/// The controller and design with the lowest feasible a_w over every search.
fn overall_best(searched: &[Searched]) -> Option<(&Searched, &Evaluation)> {
    searched
        .iter()
        .filter_map(|s| s.outcome.best.map(|b| (s, &s.outcome.evaluations[b])))
        .min_by(|a, b| a.1.aw_m_s2.total_cmp(&b.1.aw_m_s2))
}

/// The best design as a commented scenario: its values set, its controller selected, and the ride
/// of a one-cell grid.
fn best_toml(s: &Searched, e: &Evaluation, grid: &CompareGrid) -> Result<String> {
    let best = s.problem.design_scenario(&e.set.values)?;
    let one_cell = grid.cell_count() == 1;
    let set: Vec<String> = e.set.keys.iter().zip(&e.set.values).map(|(k, v)| format!("{k} = {v}")).collect();
    let mut head = format!(
        "# ridelab optimize: the best feasible design, controller {}, a_w {} m/s² (mean over the grid), \
         travel r.m.s. {} m.\n# Decision variables: {}.\n",
        e.controller,
        e.aw_m_s2,
        e.travel_rms_m,
        set.join(", ")
    );
    head.push_str(if one_cell {
        "# The ride is the grid's one cell: `ridelab ride --config FILE` gives that a_w.\n"
    } else {
        "# `ridelab compare --config FILE` with the optimize grid's options gives that mean.\n"
    });
    Ok(head + &best.to_commented_toml())
}

/// Evaluations as CSV rows: controller, order, origin, generation, the keys' values, the means.
fn evaluations_csv<'a>(keys: &[String], rows: impl Iterator<Item = &'a Evaluation>) -> String {
    let mut o = String::from("controller,evaluation,origin,generation");
    for k in keys {
        let _ = write!(o, ",{k}");
    }
    o.push_str(",aw_m_s2,travel_rms_m,end_stop_hits,aw_rel_passive,feasible,objective,error\n");
    for e in rows {
        let origin = serde_json::to_value(e.origin).ok().and_then(|v| v.as_str().map(String::from));
        let _ =
            write!(o, "{},{},{},{}", e.controller, e.evaluation, origin.unwrap_or_default(), e.generation);
        for v in &e.set.values {
            let _ = write!(o, ",{v}");
        }
        let error = e.error.as_deref().map(|m| format!("\"{}\"", m.replace('"', "\"\""))).unwrap_or_default();
        let _ = writeln!(
            o,
            ",{},{},{},{},{},{},{error}",
            e.aw_m_s2, e.travel_rms_m, e.end_stop_hits, e.aw_rel_passive, e.feasible, e.objective
        );
    }
    o
}

fn write(dir: &Path, searched: &[Searched]) -> Result<()> {
    let keys: Vec<String> =
        searched.first().map_or_else(Vec::new, |s| s.problem.vars().iter().map(|v| v.key.clone()).collect());
    let all = searched.iter().flat_map(|s| &s.outcome.evaluations);
    crate::common::write_file(&dir.join("optimize_evaluations.csv"), evaluations_csv(&keys, all).as_bytes())?;
    let front = searched.iter().flat_map(|s| s.outcome.front.iter().map(|&i| &s.outcome.evaluations[i]));
    crate::common::write_file(&dir.join("optimize_front.csv"), evaluations_csv(&keys, front).as_bytes())?;
    let mut fig = Figure::new(
        "Designs evaluated: cushion a_w against suspension travel",
        "travel r.m.s. (mm)",
        "a_w, Wk (m/s²), mean over the grid",
    );
    let at = |e: &Evaluation| (e.travel_rms_m * 1e3, e.aw_m_s2);
    for s in searched {
        let name = s.problem.controller();
        let feasible: Vec<(f64, f64)> = s.outcome.evaluations.iter().filter(|e| e.feasible).map(at).collect();
        let mut front: Vec<(f64, f64)> =
            s.outcome.front.iter().map(|&i| at(&s.outcome.evaluations[i])).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        fig = fig
            .with(Series::markers(format!("{name}, feasible designs"), feasible))
            .with(Series::line(format!("{name}, Pareto front"), front))
            .with(Series::markers(
                format!("{name}, the scenario's design"),
                vec![at(&s.outcome.evaluations[0])],
            ));
    }
    if let Some(s) = searched.first() {
        let p = &s.outcome.passive_scenario;
        fig = fig.with(Series::markers("passive, the scenario's design", vec![at(p)]));
    }
    fig.save(dir, "optimize_front")
}

fn summary(
    searched: &[Searched],
    grid: &CompareGrid,
    settings: SearchSettings,
    best: Option<(&Searched, &Evaluation)>,
    emitted: Option<&Path>,
    mode: &serde_json::Value,
) -> serde_json::Value {
    let vars: Vec<serde_json::Value> = searched.first().map_or_else(Vec::new, |s| {
        s.problem.vars().iter().map(|v| json!({ "key": v.key, "lo": v.lo, "hi": v.hi })).collect()
    });
    let per: Vec<serde_json::Value> = searched
        .iter()
        .map(|s| {
            let o = &s.outcome;
            json!({
                "controller": s.problem.controller(),
                "scenario_design": o.evaluations[0],
                "passive_scenario_design": o.passive_scenario,
                "best": o.best.map(|b| &o.evaluations[b]),
                "front": o.front.iter().map(|&i| &o.evaluations[i]).collect::<Vec<_>>(),
                "evaluations": o.evaluations.len(),
            })
        })
        .collect();
    json!({
        "damper_parameter_mode": mode,
        "vars": vars,
        "grid": {
            "roads": grid.roads,
            "speeds_m_s": grid.speeds_m_s,
            "driver_masses_kg": grid.driver_masses_kg,
            "seeds": grid.seeds,
            "duration_s": grid.duration_s,
        },
        "search": settings,
        "searches": per,
        "best": best.map(|(_, e)| e),
        "emitted_toml": emitted,
    })
}

fn table(searched: &[Searched]) -> String {
    let mut o = String::new();
    for s in searched {
        let given = &s.outcome.evaluations[0];
        let _ = writeln!(o, "{}: {} designs", s.problem.controller(), s.outcome.evaluations.len());
        let _ = writeln!(o, "  scenario's design: {}", line(given));
        let passive = &s.outcome.passive_scenario;
        let _ = writeln!(o, "  ... field off:     {}", line(passive));
        match s.outcome.best {
            Some(b) => {
                let e = &s.outcome.evaluations[b];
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
        let _ = writeln!(o, "  Pareto front (a_w vs travel): {} designs", s.outcome.front.len());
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
