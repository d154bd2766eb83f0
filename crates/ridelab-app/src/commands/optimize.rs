//! `optimize`: the damper and controller design with the lowest a_w over a compare grid, found by
//! a particle swarm for each controller, with the Pareto front of a_w against suspension travel.

use crate::error::Result;
use crate::input::Input;
use crate::params::WEIGHTING_METHOD;
use crate::progress::progress_bar;
use crate::work::Work;
use ridelab::comfort::WeightingMethod;
use ridelab::control::ControllerKind;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare::CompareGrid;
use ridelab::optimize::{self, DesignProblem, DesignVar, Evaluation, FrontSearch, SearchSettings};
use serde::{Serialize, Serializer};
use serde_json::json;
use std::path::PathBuf;

/// The grid when nothing is asked for: skyhook on the paved road, the paper's two masses, one seed
/// of 30 s.
pub fn default_grid() -> CompareGrid {
    CompareGrid {
        controllers: vec![ControllerKind::Skyhook],
        roads: vec!["paved".into()],
        speeds_m_s: vec![0.0],
        driver_masses_kg: vec![50.0, 65.0],
        seeds: 1,
        duration_s: 30.0,
    }
}

/// The swarm when nothing is asked for: 16 particles, 10 generations after the first, seed 1.
pub const DEFAULT_SEARCH: SearchSettings = SearchSettings { particles: 16, generations: 10, seed: 1 };

/// A search of the `vary` keys for each of the grid's controllers.
#[derive(Debug, Clone)]
pub struct Optimize {
    /// The decision variables: keys and their bounds.
    pub vary: Vec<DesignVar>,
    /// The grid every design rides (the same roads for every design).
    pub grid: CompareGrid,
    /// Constraint: the mean suspension travel r.m.s. at most this, m.
    pub max_travel_rms_m: Option<f64>,
    /// The swarm.
    pub search: SearchSettings,
    /// ε-constraint searches that fill in the Pareto front.
    pub front_points: usize,
    /// Threads (0: all cores); the designs are the same for any count.
    pub threads: usize,
    /// The kernel of the rides.
    pub kernel: Kernel,
    /// How each ride weights the cushion and floor by Wk (`ride.weighting_method`).
    pub weighting_method: Option<WeightingMethod>,
    /// The most ride-steps the search may take ([`crate::work`]).
    pub max_ride_steps: f64,
}

/// One controller's searches.
pub struct Searched {
    /// The controller's design problem.
    pub problem: DesignProblem,
    /// Its searches and front.
    pub search: FrontSearch,
}

/// One evaluated design with the search it came from, as the evaluations' rows.
#[derive(Serialize)]
pub struct Row<'a> {
    /// The design and its means.
    #[serde(flatten)]
    pub evaluation: &'a Evaluation,
    /// 0: the first search; k: the k-th ε-constraint search.
    pub search: usize,
    /// The travel r.m.s. limit of that search, m (None: the problem's own constraints).
    pub travel_limit_m: Option<f64>,
}

impl Searched {
    /// Every evaluation, as rows.
    pub fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.search.searches().flat_map(|(search, travel_limit_m, evaluations)| {
            evaluations.iter().map(move |evaluation| Row { evaluation, search, travel_limit_m })
        })
    }

    /// The front, judged by the problem's own constraints, as rows.
    pub fn front(&self) -> impl Iterator<Item = Row<'_>> {
        let limit = |k| self.search.limit(k);
        self.search.front.iter().map(move |&(search, ref evaluation)| Row {
            evaluation,
            search,
            travel_limit_m: limit(search),
        })
    }

    /// The designs evaluated.
    pub fn evaluations(&self) -> usize {
        self.search.searches().map(|(_, _, e)| e.len()).sum()
    }
}

/// Every controller's searches, and where the best design was written.
pub struct OptimizeReport {
    /// Each controller's searches, in the grid's order.
    pub searched: Vec<Searched>,
    /// The grid.
    pub grid: CompareGrid,
    /// The swarm.
    pub search: SearchSettings,
    /// `damper.parameter_mode`'s name.
    pub mode: &'static str,
    /// The scenario file the best design was written to, if any.
    pub emitted_toml: Option<PathBuf>,
}

impl Optimize {
    /// Runs the request on `input`, with a progress bar on stderr.
    pub fn run(&self, input: &Input) -> Result<OptimizeReport> {
        let p = input.prepare(|s| {
            s.param(&WEIGHTING_METHOD, self.weighting_method.map(WeightingMethod::name));
        })?;
        let problems = self
            .grid
            .controllers
            .iter()
            .map(|&k| {
                DesignProblem::new(
                    &p.scenario,
                    self.vary.clone(),
                    k,
                    &self.grid,
                    self.max_travel_rms_m,
                    self.kernel,
                )
            })
            .collect::<ridelab::Result<Vec<_>>>()?;
        let rides: usize =
            problems.iter().map(|p| optimize::front_search_rides(p, self.search, self.front_points)).sum();
        let ride = &p.scenario.ride;
        let steps = ridelab::budget::ride_steps_bound(p.system.dt_s, ride.warmup_s, self.grid.duration_s);
        let work = Work {
            what: "optimize",
            rides: rides as u128,
            ride_steps: (rides as u128).saturating_mul(steps),
        };
        work.check(self.max_ride_steps, input.caller(), &p.system, ride, self.threads)?;
        let bar = progress_bar(rides as u64, "rides");
        let mut searched = Vec::with_capacity(problems.len());
        for problem in problems {
            bar.set_message(problem.controller().to_string());
            let search =
                optimize::front_search(&problem, self.search, self.front_points, self.threads, &|| {
                    bar.inc(1)
                })?;
            searched.push(Searched { problem, search });
        }
        bar.finish_and_clear();
        Ok(OptimizeReport {
            searched,
            grid: self.grid.clone(),
            search: self.search,
            mode: p.scenario.damper.parameter_mode.name(),
            emitted_toml: None,
        })
    }
}

impl OptimizeReport {
    /// The controller and design with the lowest feasible a_w over every search.
    pub fn best(&self) -> Option<(&Searched, &Evaluation)> {
        self.searched
            .iter()
            .filter_map(|s| s.search.best().map(|b| (s, b)))
            .min_by(|a, b| a.1.aw_m_s2.total_cmp(&b.1.aw_m_s2))
    }

    /// The decision variables' keys.
    pub fn keys(&self) -> Vec<String> {
        self.searched
            .first()
            .map_or_else(Vec::new, |s| s.problem.vars().iter().map(|v| v.key.clone()).collect())
    }

    /// Every evaluation of every controller, as rows.
    pub fn rows(&self) -> impl Iterator<Item = Row<'_>> {
        self.searched.iter().flat_map(Searched::rows)
    }
}

impl Serialize for OptimizeReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let vars: Vec<serde_json::Value> = self.searched.first().map_or_else(Vec::new, |s| {
            s.problem.vars().iter().map(|v| json!({ "key": v.key, "lo": v.lo, "hi": v.hi })).collect()
        });
        let per: Vec<serde_json::Value> = self
            .searched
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
        let grid = &self.grid;
        json!({
            "damper_parameter_mode": self.mode,
            "vars": vars,
            "grid": {
                "roads": grid.roads,
                "speeds_m_s": grid.speeds_m_s,
                "driver_masses_kg": grid.driver_masses_kg,
                "seeds": grid.seeds,
                "duration_s": grid.duration_s,
            },
            "search": self.search,
            "searches": per,
            "best": self.best().map(|(_, e)| e),
            "emitted_toml": self.emitted_toml,
            "rows": self.rows().collect::<Vec<_>>(),
        })
        .serialize(s)
    }
}
