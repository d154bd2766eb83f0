//! `compare` and `sweep`: the compare grid (controllers × roads × speeds × driver masses ×
//! seeds) at every point of the sweep's axes, in parallel.

use crate::error::Result;
use crate::input::Input;
use crate::params::WEIGHTING_METHOD;
use crate::progress::progress_bar;
use crate::work::Work;
use ridelab::comfort::WeightingMethod;
use ridelab::control::ControllerKind;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare::CompareGrid;
use ridelab::grid::Shard;
use ridelab::scenario::Scenario;
use ridelab::sweep::{SweepAxis, SweepPlan, SweepRow};
use std::sync::Arc;

/// The roads of a grid when none are asked for.
pub const DEFAULT_ROADS: [&str; 2] = ["asphalt", "paved"];
/// The speeds, m/s (0: each preset's own).
pub const DEFAULT_SPEEDS_M_S: [f64; 1] = [0.0];
/// The driver masses, kg.
pub const DEFAULT_DRIVER_MASSES_KG: [f64; 2] = [50.0, 65.0];
/// The seeds per cell.
pub const DEFAULT_SEEDS: u64 = 2;
/// The evaluated time of each ride, s.
pub const DEFAULT_DURATION_S: f64 = 60.0;

/// The grid when nothing is asked for: the comparison tables' controllers on the paper's roads.
pub fn default_grid() -> CompareGrid {
    CompareGrid {
        controllers: ControllerKind::TABLE.to_vec(),
        roads: DEFAULT_ROADS.map(String::from).to_vec(),
        speeds_m_s: DEFAULT_SPEEDS_M_S.to_vec(),
        driver_masses_kg: DEFAULT_DRIVER_MASSES_KG.to_vec(),
        seeds: DEFAULT_SEEDS,
        duration_s: DEFAULT_DURATION_S,
    }
}

/// The grid at every combination of the axes' values (none: `compare`).
#[derive(Debug, Clone)]
pub struct Grid {
    /// The swept keys and their values, the first outermost.
    pub axes: Vec<SweepAxis>,
    /// The grid of every point.
    pub grid: CompareGrid,
    /// How each ride weights the cushion and floor by Wk (`ride.weighting_method`).
    pub weighting_method: Option<WeightingMethod>,
    /// Threads (0: all cores); the rows are the same for any count.
    pub threads: usize,
    /// The part of the plan's cells to run.
    pub shard: Shard,
    /// The kernel that steps the rides (the rows are the same bytes on every path).
    pub kernel: Kernel,
    /// The most ride-steps the run may take ([`crate::work`]).
    pub max_ride_steps: f64,
}

/// The rows of a grid and the plan they are of.
pub struct GridReport {
    /// The swept keys (none for `compare`).
    pub keys: Arc<[String]>,
    /// The rows, in plan order.
    pub rows: Vec<SweepRow>,
    /// The plan as JSON: axes, grid and the scenario's TOML (what makes two shards one run).
    pub plan: serde_json::Value,
    /// The plan's cells.
    pub cells: usize,
    /// The part that ran.
    pub shard: Shard,
}

impl Grid {
    /// Runs the request on `input`, with a progress bar on stderr.
    pub fn run(&self, input: &Input) -> Result<GridReport> {
        let p = input.prepare(|s| {
            s.param(&WEIGHTING_METHOD, self.weighting_method.map(WeightingMethod::name));
        })?;
        let plan = SweepPlan { axes: self.axes.clone(), grid: self.grid.clone() };
        plan.check_size()?;
        let (rides, ride_steps) = plan.work(&p.scenario, self.shard);
        let what = if self.axes.is_empty() { "compare" } else { "sweep" };
        Work { what, rides, ride_steps }.check(
            self.max_ride_steps,
            input.caller(),
            &p.system,
            &p.scenario.ride,
            self.threads,
        )?;
        let prepared = plan.prepare(&p.scenario, self.shard)?.with_kernel(self.kernel)?;
        eprintln!("{}", prepared.kernel_use());
        let described = describe(&plan, &p.scenario)?;
        let bar = progress_bar(prepared.rides() as u64, "rides");
        let rows = prepared.run(self.threads, &|| bar.inc(1))?;
        bar.finish_and_clear();
        Ok(GridReport { keys: plan.keys(), rows, plan: described, cells: plan.cells(), shard: self.shard })
    }
}

/// The plan as JSON: axes, grid and the scenario's TOML.
fn describe(plan: &SweepPlan, scenario: &Scenario) -> Result<serde_json::Value> {
    let g = &plan.grid;
    let axes: Vec<serde_json::Value> =
        plan.axes.iter().map(|a| serde_json::json!({ "key": a.key, "values": a.values })).collect();
    let scenario = toml::to_string(scenario).map_err(|e| ridelab::Error::Parse(e.to_string()))?;
    Ok(serde_json::json!({
        "axes": axes,
        "controllers": g.controllers,
        "roads": g.roads,
        "speeds_m_s": g.speeds_m_s,
        "driver_masses_kg": g.driver_masses_kg,
        "seeds": g.seeds,
        "duration_s": g.duration_s,
        "scenario": scenario,
    }))
}
