//! The controller comparison the paper leaves for future work: a grid of rides over controllers,
//! roads, speeds, driver masses and seeds, run in parallel, each cell reduced to its metrics at
//! once (no histories kept) and set against passive on the same road, speed, mass and seed.

use super::batched::{self, Kernel, KernelPath, Unit};
use super::by_command::ByCommand;
pub use super::cells::CompareGrid;
use super::cells::{Cell, Job};
use super::twins::{Stepped, Twins};
use crate::comfort::RideScore;
use crate::control::ControllerKind;
use crate::error::{Error, Result};
use crate::ride::{self, RideConfig};
use crate::signals::Signal;
use crate::system::System;
use rayon::prelude::*;
use serde::Serialize;

/// One cell of the grid.
#[derive(Debug, Clone, Serialize)]
pub struct CompareRow {
    /// The controller.
    pub controller: ControllerKind,
    /// The road.
    pub road: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Driver mass, kg.
    pub driver_mass_kg: f64,
    /// Road seed.
    pub seed: u64,
    /// Cushion a_w (Wk), m/s².
    pub aw_m_s2: f64,
    /// Cushion VDV, m/s^1.75.
    pub vdv_m_s175: f64,
    /// Cushion r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Travel r.m.s., m.
    pub travel_rms_m: f64,
    /// End-stop hits.
    pub end_stop_hits: usize,
    /// Mean applied command: `field_mean_kv_mm` for ER, `coil_voltage_mean_v` for MR.
    #[serde(flatten)]
    pub command_mean: ByCommand<f64>,
    /// a_w over passive's on the same road, speed, mass and seed.
    pub aw_rel_passive: f64,
    /// VDV over passive's.
    pub vdv_rel_passive: f64,
    /// r.m.s. over passive's.
    pub rms_rel_passive: f64,
    /// Travel r.m.s. over passive's.
    pub travel_rel_passive: f64,
}

/// Runs the grid on `threads` threads (0 = all cores), calling `progress` after each ride.
/// Rows come in grid order (road, speed, mass, seed, controller) whatever the thread count.
pub fn run(
    system: &System,
    base: &RideConfig,
    grid: &CompareGrid,
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<CompareRow>> {
    run_with(system, base, grid, threads, Kernel::Auto, progress)
}

/// [`run`] on the path `kernel` allows.
pub fn run_with(
    system: &System,
    base: &RideConfig,
    grid: &CompareGrid,
    threads: usize,
    kernel: Kernel,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<CompareRow>> {
    grid.validate(system, base)?;
    let pool = thread_pool(threads)?;
    let cells = grid.cells();
    let jobs: Vec<Job<'_>> = cells.iter().map(|cell| Job { system, base, cell }).collect();
    let mut rows = Vec::new();
    let path = kernel.path()?;
    for r in pool.install(|| run_jobs(&jobs, grid, path, progress)) {
        rows.extend(r?);
    }
    Ok(rows)
}

/// The rows of each job's cell, in job order, on the current thread pool: batches of covered
/// cells on the batched kernel at `path` (`None`: every cell scalar), the others one by one; a
/// ride with the same inputs as an earlier one ([`Twins`]) is not stepped again but takes its
/// scores.
pub(crate) fn run_jobs(
    jobs: &[Job<'_>],
    grid: &CompareGrid,
    path: Option<KernelPath>,
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<Vec<CompareRow>>> {
    let (kinds, _) = grid.kinds();
    let twins = Twins::find(jobs, &kinds);
    let units = batched::units(jobs, grid, path, &twins);
    let per_unit: Vec<Vec<Result<Stepped>>> = units
        .par_iter()
        .map(|unit| {
            let mine: Vec<Job<'_>> = unit.jobs().iter().map(|&i| jobs[i]).collect();
            let steps = twins.steps(unit.jobs()[0]);
            let batch = if let Unit::Batch(_) = unit { path } else { None };
            let cells = if !steps.contains(&true) {
                mine.iter().map(|_| Ok(vec![None; kinds.len()])).collect()
            } else {
                batch
                    .and_then(|p| batched::run_batch(&mine, grid, &kinds, &steps, p, progress))
                    .unwrap_or_else(|| run_scalar(&mine, grid, &steps, progress))
            };
            // The rides left to a twin are done as far as a progress bar is concerned.
            (0..mine.len() * steps.iter().filter(|&&s| !s).count()).for_each(|_| progress());
            cells
        })
        .collect();
    // Every job is in one unit: sorted by job, the units' cells are the jobs' in order.
    let mut stepped: Vec<(usize, Result<Stepped>)> =
        units.iter().zip(per_unit).flat_map(|(unit, cells)| unit.jobs().iter().copied().zip(cells)).collect();
    stepped.sort_by_key(|(i, _)| *i);
    let scores = twins.fill(stepped.into_iter().map(|(_, cell)| cell).collect());
    scores
        .into_iter()
        .zip(jobs)
        .map(|(s, job)| s.map(|s| rows_of(grid, job.cell, &s, job.system.damper.command_signal())))
        .collect()
}

/// A pool of `threads` workers (0 = all cores), within the budget.
pub(crate) fn thread_pool(threads: usize) -> Result<rayon::ThreadPool> {
    crate::budget::count("threads", threads as u64, crate::budget::MAX_THREADS)?;
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::Numerical(format!("thread pool: {e}")))
}

/// The rides of cells on the scalar path: those of the controllers `stepped` marks (the others
/// are left to their twins), passive's among them as the reference. The cells share one floor
/// ([`batched::units`] gave them one, or the unit is one cell with two-way coupling) and their
/// rides run on it ([`ride::run_on_one_floor`]).
fn run_scalar(
    jobs: &[Job<'_>],
    grid: &CompareGrid,
    stepped: &[bool],
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<Stepped>> {
    let (kinds, _) = grid.kinds();
    let cells: Vec<(System, RideConfig)> =
        jobs.iter().map(|j| grid.cell_ride(j.system, j.base, j.cell)).collect();
    let (system, cfg) = &cells[0];
    let (spec, road) = match ride::RideRoad::plan(system, cfg, None) {
        Ok(planned) => planned,
        // The cells share the road (its inputs are the unit's key), so each reports its error.
        Err(_) => {
            let own = |(s, c): &(System, RideConfig)| {
                let planned = ride::RideRoad::plan(s, c, None);
                planned.and_then(|_| {
                    Err(Error::Numerical("the cells of one floor planned different roads".into()))
                })
            };
            return cells.iter().map(own).collect();
        }
    };
    let stepped_kinds: Vec<ControllerKind> =
        kinds.iter().zip(stepped).filter(|(_, &s)| s).map(|(&k, _)| k).collect();
    let seats = cells.iter().map(|(s, c)| (s, c));
    let mut done = ride::run_kinds_on_one_floor(seats, &stepped_kinds, &spec, &road, progress).into_iter();
    let mut cell =
        || stepped.iter().map(|&s| s.then(|| done.next().expect("a ride of each").map(score))).collect();
    cells.iter().map(|_| Ok(cell())).collect()
}

/// A ride's score and speed (m/s) for the grid.
fn score(r: ride::RideResult) -> (RideScore, f64) {
    let r = r.summary;
    let score = RideScore {
        aw_m_s2: r.cushion.aw_m_s2,
        vdv_m_s175: r.cushion.vdv_m_s175,
        rms_m_s2: r.cushion.rms_m_s2,
        travel_rms_m: r.travel.rms_m,
        end_stop_hits: r.travel.end_stop_hits,
        command_mean: r.command.mean,
    };
    (score, r.road.speed_m_s)
}

/// A cell's rows from its rides' scores and speeds (m/s), in the order of [`CompareGrid::kinds`].
fn rows_of(
    grid: &CompareGrid,
    c: &Cell,
    scores: &[(RideScore, f64)],
    command: &'static Signal,
) -> Vec<CompareRow> {
    let (_, passive_at) = grid.kinds();
    let passive = &scores[passive_at].0;
    let rel = |a: f64, b: f64| if b > 0.0 { a / b } else { f64::NAN };
    grid.controllers
        .iter()
        .zip(scores)
        .map(|(&k, (r, speed_m_s))| CompareRow {
            controller: k,
            road: c.road.clone(),
            speed_m_s: *speed_m_s,
            driver_mass_kg: c.mass,
            seed: c.seed,
            aw_m_s2: r.aw_m_s2,
            vdv_m_s175: r.vdv_m_s175,
            rms_m_s2: r.rms_m_s2,
            travel_rms_m: r.travel_rms_m,
            end_stop_hits: r.end_stop_hits,
            command_mean: ByCommand::new(command, "mean", r.command_mean),
            aw_rel_passive: rel(r.aw_m_s2, passive.aw_m_s2),
            vdv_rel_passive: rel(r.vdv_m_s175, passive.vdv_m_s175),
            rms_rel_passive: rel(r.rms_m_s2, passive.rms_m_s2),
            travel_rel_passive: rel(r.travel_rms_m, passive.travel_rms_m),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> CompareGrid {
        CompareGrid {
            controllers: vec![ControllerKind::Passive, ControllerKind::Skyhook, ControllerKind::Smc],
            roads: vec!["asphalt".into(), "paved".into()],
            speeds_m_s: vec![0.0],
            driver_masses_kg: vec![50.0, 65.0],
            seeds: 2,
            duration_s: 10.0,
        }
    }

    #[test]
    fn one_thread_and_all_threads_give_identical_numbers() {
        let (s, r) = (System::default(), RideConfig::default());
        let a = run(&s, &r, &grid(), 1, &|| {}).unwrap();
        // Three workers even on a one-core machine, so that a batch's controllers run in parallel.
        let b = run(&s, &r, &grid(), 3, &|| {}).unwrap();
        assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
        assert_eq!(a.len(), 2 * 2 * 2 * 3);
    }

    #[test]
    fn passive_rows_are_exactly_the_rides() {
        let (s, base) = (System::default(), RideConfig::default());
        let rows = run(&s, &base, &grid(), 0, &|| {}).unwrap();
        let row = rows
            .iter()
            .find(|r| {
                r.controller == ControllerKind::Passive
                    && r.road == "paved"
                    && r.driver_mass_kg == 65.0
                    && r.seed == 2
            })
            .unwrap();
        let one = RideConfig { road: "paved".into(), seed: 2, duration_s: 10.0, ..base };
        let heavy = s.with_driver_mass(65.0).unwrap();
        let (spec, road) = ride::RideRoad::plan(&heavy, &one, None).unwrap();
        let passive = heavy.controller(ControllerKind::Passive).unwrap();
        let r = ride::run(&heavy, &one, passive, &spec, &road).unwrap().summary;
        assert_eq!(row.aw_m_s2, r.cushion.aw_m_s2);
        assert_eq!(row.vdv_m_s175, r.cushion.vdv_m_s175);
        assert_eq!(row.travel_rms_m, r.travel.rms_m);
        assert_eq!(row.aw_rel_passive, 1.0);
    }

    /// The rides the kernel does not cover (here the MR damper) run on the scalar path, one-way
    /// on a floor that a cell's controllers and both its drivers share, two-way each on its own
    /// truck: every row is still the ride alone.
    #[test]
    fn scalar_rows_on_a_shared_floor_are_exactly_the_rides() {
        let base = RideConfig::default();
        for coupling in ["one-way", "two-way"] {
            let toml = format!("[damper]\nmodel = \"mr-spencer\"\n[truck]\ncoupling = \"{coupling}\"\n");
            let s = crate::scenario::Scenario::from_toml_str(&toml, "t").unwrap().system().unwrap();
            let g = CompareGrid { duration_s: 3.0, ..grid() };
            let calls = std::sync::atomic::AtomicUsize::new(0);
            let count = || {
                calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            };
            let rows = run(&s, &base, &g, 0, &count).unwrap();
            assert_eq!(rows.len(), 24);
            assert_eq!(calls.into_inner(), 24, "{coupling}: progress once per ride");
            for row in &rows {
                let one =
                    RideConfig { road: row.road.clone(), seed: row.seed, duration_s: 3.0, ..base.clone() };
                let sys = s.with_driver_mass(row.driver_mass_kg).unwrap();
                let (spec, road) = ride::RideRoad::plan(&sys, &one, None).unwrap();
                let controller = sys.controller(row.controller).unwrap();
                let r = ride::run(&sys, &one, controller, &spec, &road).unwrap().summary;
                let got = (row.aw_m_s2, row.vdv_m_s175, row.rms_m_s2, row.travel_rms_m);
                let alone = (r.cushion.aw_m_s2, r.cushion.vdv_m_s175, r.cushion.rms_m_s2, r.travel.rms_m);
                assert_eq!(got, alone, "{coupling} {row:?}");
            }
        }
    }

    #[test]
    fn the_passive_reference_is_the_same_wherever_passive_is_listed_or_not() {
        let (s, r) = (System::default(), RideConfig::default());
        let small = |controllers| CompareGrid {
            controllers,
            roads: vec!["paved".into()],
            driver_masses_kg: vec![50.0],
            seeds: 1,
            ..grid()
        };
        let without = run(&s, &r, &small(vec![ControllerKind::Smc]), 0, &|| {}).unwrap();
        let after =
            run(&s, &r, &small(vec![ControllerKind::Smc, ControllerKind::Passive]), 0, &|| {}).unwrap();
        assert_eq!(without.len(), 1);
        assert_eq!(after.len(), 2);
        assert_eq!(after[1].controller, ControllerKind::Passive);
        assert_eq!(without[0].aw_rel_passive, after[0].aw_rel_passive);
        assert_eq!(after[0].aw_rel_passive, after[0].aw_m_s2 / after[1].aw_m_s2);
        assert_ne!(after[0].aw_rel_passive, 1.0);
    }
}
