//! `ridelab optimize`: the damper and controller design that lowers a_w most over a compare grid,
//! found by a particle swarm, with the Pareto front of a_w against suspension travel.

use crate::common::{progress_bar, OutputArgs, ScenarioArgs, Settings, WeightingArgs};
use crate::plot::{Figure, Series};
use crate::table_out::{csv, Column};
use anyhow::Result;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare::CompareGrid;
use ridelab::optimize::{self, DesignProblem, DesignVar, Evaluation, FrontSearch, SearchSettings};
use ridelab::scenario::Scenario;
use ridelab_app::Caller;
use serde::Serialize;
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
    /// ε-constraint searches that fill in the Pareto front: after the first search, N more, each
    /// as long, under travel r.m.s. limits from the least travel seen up to the best design's.
    #[arg(long, value_name = "N", default_value_t = 0)]
    front_points: usize,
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

/// One controller's searches.
struct Searched {
    problem: DesignProblem,
    search: FrontSearch,
}

/// One evaluated design with the search it came from, as the evaluations' rows.
#[derive(Serialize)]
pub(crate) struct Row<'a> {
    #[serde(flatten)]
    pub evaluation: &'a Evaluation,
    /// 0: the first search; k: the k-th ε-constraint search.
    pub search: usize,
    /// The travel r.m.s. limit of that search, m (None: the problem's own constraints).
    pub travel_limit_m: Option<f64>,
}

impl Searched {
    fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.search.searches().flat_map(|(search, travel_limit_m, evaluations)| {
            evaluations.iter().map(move |evaluation| Row { evaluation, search, travel_limit_m })
        })
    }

    /// The front, judged by the problem's own constraints, as rows.
    fn front(&self) -> impl Iterator<Item = Row<'_>> {
        let limit = |k| self.search.limit(k);
        self.search.front.iter().map(move |&(search, ref evaluation)| Row {
            evaluation,
            search,
            travel_limit_m: limit(search),
        })
    }

    fn evaluations(&self) -> usize {
        self.search.searches().map(|(_, _, e)| e.len()).sum()
    }
}

pub fn run(args: Args) -> Result<()> {
    let scenario = args.scenario.load_with(Settings::new(Caller::Cli).with(&args.weighting))?;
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
    let rides: usize =
        problems.iter().map(|p| optimize::front_search_rides(p, settings, args.front_points)).sum();
    let bar = progress_bar(rides as u64, "rides");
    let mut searched = Vec::with_capacity(problems.len());
    for problem in problems {
        bar.set_message(problem.controller().to_string());
        let search =
            optimize::front_search(&problem, settings, args.front_points, args.threads, &|| bar.inc(1))?;
        searched.push(Searched { problem, search });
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
    let mode = scenario.damper.parameter_mode.name();
    let summary = summary(&searched, &grid, settings, best, args.emit_toml.as_deref(), mode);
    if let Some(path) = &args.parquet {
        let all = searched.iter().flat_map(Searched::rows);
        let search = serde_json::to_string(&summary["search"])?;
        crate::table_out::write_table(
            path,
            evaluation_columns(&keys(&searched), all),
            ("ridelab.optimize", search),
        )?;
    }
    args.output.finish(&summary, || format!("c_e of the ER damper: {mode} mode\n{}", table(&searched)))
}

/// The controller and design with the lowest feasible a_w over every search.
fn overall_best(searched: &[Searched]) -> Option<(&Searched, &Evaluation)> {
    searched
        .iter()
        .filter_map(|s| s.search.best().map(|b| (s, b)))
        .min_by(|a, b| a.1.aw_m_s2.total_cmp(&b.1.aw_m_s2))
}

/// The best design as a commented scenario: its values set, its controller selected, and the ride
/// of a one-cell grid.
fn best_toml(s: &Searched, e: &Evaluation, grid: &CompareGrid) -> Result<String> {
    let best = s.problem.design_scenario(&e.set.values)?;
    let how = if grid.cell_count() == 1 {
        "The ride is the grid's one cell: `ridelab ride --config FILE` gives that a_w."
    } else {
        "`ridelab compare --config FILE` with the optimize grid's options gives that mean."
    };
    Ok(design_toml("ridelab optimize: the best feasible design", &best, e, how))
}

/// A design's scenario as a commented file: `title`, the design's controller, a_w, travel and
/// decision variables, then `how` to reproduce its a_w.
pub(crate) fn design_toml(title: &str, scenario: &Scenario, e: &Evaluation, how: &str) -> String {
    let set: Vec<String> = e.set.keys.iter().zip(&e.set.values).map(|(k, v)| format!("{k} = {v}")).collect();
    let head = format!(
        "# {title}, controller {}, a_w {} m/s² (mean over the grid), travel r.m.s. {} m.\n\
         # Decision variables: {}.\n# {how}\n",
        e.controller,
        e.aw_m_s2,
        e.travel_rms_m,
        set.join(", ")
    );
    head + &scenario.to_commented_toml()
}

/// Evaluations as columns: controller, order, origin, generation, the keys' values, the means.
pub(crate) fn evaluation_columns<'a>(
    keys: &[String],
    rows: impl Iterator<Item = Row<'a>>,
) -> Vec<(String, Column)> {
    let rows: Vec<Row> = rows.collect();
    let f64s = |f: &dyn Fn(&Row) -> f64| Column::F64(rows.iter().map(f).collect());
    let u64s = |f: &dyn Fn(&Row) -> u64| Column::U64(rows.iter().map(f).collect());
    let text = |f: &dyn Fn(&Row) -> String| Column::Text(rows.iter().map(f).collect());
    let origin = |r: &Row| {
        let name = serde_json::to_value(r.evaluation.origin).ok();
        name.and_then(|v| v.as_str().map(String::from)).unwrap_or_default()
    };
    let mut columns = vec![
        ("controller".to_string(), text(&|r| r.evaluation.controller.to_string())),
        ("evaluation".into(), u64s(&|r| r.evaluation.evaluation as u64)),
        ("origin".into(), text(&origin)),
        ("generation".into(), u64s(&|r| r.evaluation.generation as u64)),
    ];
    for (i, k) in keys.iter().enumerate() {
        columns.push((k.clone(), f64s(&|r| r.evaluation.set.values[i])));
    }
    columns.extend([
        ("aw_m_s2".to_string(), f64s(&|r| r.evaluation.aw_m_s2)),
        ("travel_rms_m".into(), f64s(&|r| r.evaluation.travel_rms_m)),
        ("end_stop_hits".into(), u64s(&|r| r.evaluation.end_stop_hits as u64)),
        ("aw_rel_passive".into(), f64s(&|r| r.evaluation.aw_rel_passive)),
        ("feasible".into(), Column::Bool(rows.iter().map(|r| r.evaluation.feasible).collect())),
        ("objective".into(), f64s(&|r| r.evaluation.objective)),
        ("error".into(), text(&|r| r.evaluation.error.clone().unwrap_or_default())),
        ("search".into(), u64s(&|r| r.search as u64)),
        ("travel_limit_m".into(), f64s(&|r| r.travel_limit_m.unwrap_or(f64::NAN))),
    ]);
    columns
}

fn keys(searched: &[Searched]) -> Vec<String> {
    searched.first().map_or_else(Vec::new, |s| s.problem.vars().iter().map(|v| v.key.clone()).collect())
}

fn write(dir: &Path, searched: &[Searched]) -> Result<()> {
    let keys = keys(searched);
    let all = searched.iter().flat_map(Searched::rows);
    crate::common::write_file(
        &dir.join("optimize_evaluations.csv"),
        csv(&evaluation_columns(&keys, all)).as_bytes(),
    )?;
    let front = searched.iter().flat_map(Searched::front);
    crate::common::write_file(
        &dir.join("optimize_front.csv"),
        csv(&evaluation_columns(&keys, front)).as_bytes(),
    )?;
    let mut fig = Figure::new(
        "Designs evaluated: cushion a_w against suspension travel",
        "travel r.m.s. (mm)",
        "a_w, Wk (m/s²), mean over the grid",
    );
    let at = |e: &Evaluation| (e.travel_rms_m * 1e3, e.aw_m_s2);
    for s in searched {
        let name = s.problem.controller();
        let feasible: Vec<(f64, f64)> =
            s.rows().map(|r| r.evaluation).filter(|e| e.feasible).map(at).collect();
        let mut front: Vec<(f64, f64)> = s.search.front.iter().map(|(_, e)| at(e)).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        fig = fig
            .with(Series::markers(format!("{name}, feasible designs"), feasible))
            .with(Series::line(format!("{name}, Pareto front"), front))
            .with(Series::markers(
                format!("{name}, the scenario's design"),
                vec![at(&s.search.main.evaluations[0])],
            ));
    }
    if let Some(s) = searched.first() {
        let p = &s.search.main.passive_scenario;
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
    mode: &str,
) -> serde_json::Value {
    let vars: Vec<serde_json::Value> = searched.first().map_or_else(Vec::new, |s| {
        s.problem.vars().iter().map(|v| json!({ "key": v.key, "lo": v.lo, "hi": v.hi })).collect()
    });
    let per: Vec<serde_json::Value> = searched
        .iter()
        .map(|s| {
            let o = &s.search.main;
            json!({
                "controller": s.problem.controller(),
                "scenario_design": o.evaluations[0],
                "passive_scenario_design": o.passive_scenario,
                "best": s.search.best(),
                "front": s.front().collect::<Vec<_>>(),
                "travel_limits_m": s.search.constrained.iter().map(|(l, _)| l).collect::<Vec<_>>(),
                "evaluations": s.evaluations(),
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
        "rows": searched.iter().flat_map(Searched::rows).collect::<Vec<_>>(),
    })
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
