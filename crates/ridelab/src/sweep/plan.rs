//! The plan of a sweep (its axes over the compare grid), checked whole before anything runs, and
//! its rides run in parallel with rows in plan order whatever the thread count.

use super::axis::SweepAxis;
use crate::error::{Error, Result};
use crate::grid::batched::{self, Kernel, KernelPath, KernelUse};
use crate::grid::by_command::ByCommand;
use crate::grid::compare::{self, CompareGrid, CompareRow};
use crate::grid::Shard;
use crate::grid::{Cell, Job};
use crate::ride::RideConfig;
use crate::scenario::Scenario;
use crate::system::System;
use serde::Serialize;
use std::sync::Arc;

/// Axes of scenario keys over a compare grid: every combination of the axes' values (the first
/// axis outermost) is a scenario of its own, run over the whole grid.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPlan {
    /// The scenario keys swept (none: the grid alone, as `compare`).
    pub axes: Vec<SweepAxis>,
    /// Controllers, roads, speeds, driver masses, seeds and duration.
    pub grid: CompareGrid,
}

/// The swept keys' values of a row, serialised as one entry per key (`"control.smc.k": 35`).
#[derive(Debug, Clone, PartialEq)]
pub struct SetValues {
    /// The keys, shared by every row of a sweep.
    pub keys: Arc<[String]>,
    /// Their values, in the keys' units.
    pub values: Vec<f64>,
}

impl Serialize for SetValues {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.keys.len()))?;
        for (k, v) in self.keys.iter().zip(&self.values) {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// One ride of a sweep: the swept values, then the compare row.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    /// The swept keys' values.
    #[serde(flatten)]
    pub set: SetValues,
    /// The ride's metrics and their ratios to passive.
    #[serde(flatten)]
    pub row: CompareRow,
}

impl SweepRow {
    /// The name of the rows' command column: `field_mean_kv_mm` (ER) or `coil_voltage_mean_v` (MR),
    /// the ER damper's for no rows.
    pub fn command_column(rows: &[SweepRow]) -> String {
        let er = || ByCommand::new(&crate::signals::FIELD_KV_MM, "mean", 0.0).key();
        rows.first().map_or_else(er, |r| r.row.command_mean.key())
    }
}

impl SweepPlan {
    /// The swept keys.
    pub fn keys(&self) -> Arc<[String]> {
        self.axes.iter().map(|a| a.key.clone()).collect()
    }

    /// Number of combinations of the axes' values (1 without axes).
    pub fn combos(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// Number of cells: combinations × the grid's cells.
    pub fn cells(&self) -> usize {
        self.combos() * self.grid.cell_count()
    }

    /// The axes' values of combination `i`, the last axis fastest.
    pub(super) fn combo(&self, mut i: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.axes.len()];
        for (slot, axis) in out.iter_mut().zip(&self.axes).rev() {
            *slot = axis.values[i % axis.values.len()];
            i /= axis.values.len();
        }
        out
    }

    /// The scenario of combination `i` and its built system.
    fn point(&self, scenario: &Scenario, i: usize) -> Result<(System, RideConfig)> {
        let values = self.combo(i);
        let mut s = scenario.clone();
        let set: Vec<(&str, f64)> =
            self.axes.iter().map(|a| a.key.as_str()).zip(values.iter().copied()).collect();
        s.set_many(&set).map_err(|e| at_point(&set, e))?;
        let system = s.system().map_err(|e| at_point(&set, e))?;
        Ok((system, s.ride))
    }

    /// Checks that the plan's rides are within [`crate::budget::MAX_RIDES`], counted without
    /// overflow before anything is built (so [`Self::cells`] and [`Self::row_keys`] are then safe).
    pub fn check_size(&self) -> Result<()> {
        let combos = self.axes.iter().fold(1u128, |n, a| n.saturating_mul(a.values.len() as u128));
        let cells = [self.grid.roads.len(), self.grid.speeds_m_s.len(), self.grid.driver_masses_kg.len()]
            .iter()
            .fold(combos.saturating_mul(u128::from(self.grid.seeds)), |n, &k| n.saturating_mul(k as u128));
        let rides = cells.saturating_mul((self.grid.controllers.len() + 1) as u128);
        if rides > crate::budget::MAX_RIDES as u128 {
            return Err(Error::invalid(
                "sweep (set values × controllers × roads × speeds × driver masses × seeds)",
                format!("at most {} rides", crate::budget::MAX_RIDES),
                format!("{rides} rides"),
            ));
        }
        Ok(())
    }

    /// The rides of `shard` (the passive reference rides included) and an upper bound of their
    /// steps: each ride's run-in and duration at the smallest `sim.dt_s` and the largest
    /// `ride.warmup_s` an axis sets. Counted without building anything; after [`Self::check_size`].
    pub fn work(&self, scenario: &Scenario, shard: Shard) -> (u128, u128) {
        let axis = |key: &str| -> Vec<f64> {
            self.axes.iter().filter(|a| a.key == key).flat_map(|a| a.values.iter().copied()).collect()
        };
        let dt = axis("sim.dt_s").into_iter().fold(scenario.sim.dt_s, f64::min);
        let warmup = axis("ride.warmup_s").into_iter().fold(scenario.ride.warmup_s, f64::max);
        let steps = crate::budget::ride_steps_bound(dt, warmup, self.grid.duration_s);
        let cells =
            if shard.check(self.cells()).is_ok() { shard.range(self.cells()).len() } else { self.cells() };
        let rides = cells as u128 * self.grid.rides_per_cell() as u128;
        (rides, rides.saturating_mul(steps))
    }

    /// Checks every axis, the size of the whole sweep and every combination's scenario against
    /// the grid, so that an error comes before the first ride, naming the key and the value.
    pub fn validate(&self, scenario: &Scenario, shard: Shard) -> Result<()> {
        self.prepare(scenario, shard).map(|_| ())
    }

    /// [`Self::validate`], keeping the built systems of `shard`'s combinations for
    /// [`PreparedSweep::run`].
    pub fn prepare(&self, scenario: &Scenario, shard: Shard) -> Result<PreparedSweep<'_>> {
        for (i, a) in self.axes.iter().enumerate() {
            a.validate(scenario)?;
            if self.axes[..i].iter().any(|b| b.key == a.key) {
                return Err(Error::invalid("--set", "each key once", &a.key));
            }
        }
        self.check_size()?;
        shard.check(self.cells())?;
        let range = shard.range(self.cells());
        let per_combo = self.grid.cell_count();
        let mine = range.start / per_combo..range.end.div_ceil(per_combo);
        let mut points = Vec::with_capacity(mine.len());
        for i in 0..self.combos() {
            let (system, ride) = self.point(scenario, i)?;
            self.grid.validate(&system, &ride)?;
            if mine.contains(&i) {
                points.push((system, ride));
            }
        }
        Ok(PreparedSweep {
            plan: self,
            range,
            first: mine.start,
            points,
            cells: self.grid.cells(),
            path: Some(KernelPath::detect()),
        })
    }

    /// Runs `shard` of the sweep on `threads` threads (0 = all cores), calling `progress` after
    /// each ride. Rows come in plan order (set values, road, speed, mass, seed, controller).
    pub fn run(
        &self,
        scenario: &Scenario,
        shard: Shard,
        threads: usize,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<SweepRow>> {
        self.prepare(scenario, shard)?.run(threads, progress)
    }
}

/// A checked sweep with the systems of its shard built.
pub struct PreparedSweep<'a> {
    plan: &'a SweepPlan,
    range: std::ops::Range<usize>,
    first: usize,
    points: Vec<(System, RideConfig)>,
    cells: Vec<Cell>,
    path: Option<KernelPath>,
}

impl PreparedSweep<'_> {
    /// Number of rides it will run.
    pub fn rides(&self) -> usize {
        self.range.len() * self.plan.grid.rides_per_cell()
    }

    /// The same sweep on the path `kernel` allows (the batched kernel by default); an error for
    /// instructions this CPU does not have.
    pub fn with_kernel(self, kernel: Kernel) -> Result<Self> {
        Ok(Self { path: kernel.path()?, ..self })
    }

    /// The shard's cells with their systems, in plan order.
    fn jobs(&self) -> Vec<Job<'_>> {
        let per_combo = self.plan.grid.cell_count();
        self.range
            .clone()
            .map(|g| {
                let (system, base) = &self.points[g / per_combo - self.first];
                Job { system, base, cell: &self.cells[g % per_combo] }
            })
            .collect()
    }

    /// Which path its rides will take.
    pub fn kernel_use(&self) -> KernelUse {
        batched::kernel_use(&self.jobs(), &self.plan.grid, self.path)
    }

    /// Runs it on `threads` threads (0 = all cores), calling `progress` after each ride; rows in
    /// plan order whatever the thread count (and the same bytes on either kernel).
    pub fn run(&self, threads: usize, progress: &(dyn Fn() + Sync)) -> Result<Vec<SweepRow>> {
        let plan = self.plan;
        let pool = compare::thread_pool(threads)?;
        let per_combo = plan.grid.cell_count();
        let jobs = self.jobs();
        let per_cell = pool.install(|| compare::run_jobs(&jobs, &plan.grid, self.path, progress));
        let keys = plan.keys();
        let mut rows = Vec::with_capacity(self.rides());
        for (g, cell) in self.range.clone().zip(per_cell) {
            let values = plan.combo(g / per_combo);
            rows.extend(
                cell?.into_iter().map(|row| SweepRow {
                    set: SetValues { keys: keys.clone(), values: values.clone() },
                    row,
                }),
            );
        }
        Ok(rows)
    }
}

fn at_point(set: &[(&str, f64)], e: Error) -> Error {
    if set.is_empty() {
        return e;
    }
    let at: Vec<String> = set.iter().map(|(k, v)| format!("{k}={v}")).collect();
    Error::Parse(format!("{e} (at {})", at.join(", ")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::ControllerKind;

    fn plan(axes: &[&str]) -> SweepPlan {
        SweepPlan {
            axes: axes.iter().map(|a| SweepAxis::parse(a).unwrap()).collect(),
            grid: CompareGrid {
                controllers: vec![ControllerKind::Skyhook, ControllerKind::Smc],
                roads: vec!["paved".into()],
                speeds_m_s: vec![0.0],
                driver_masses_kg: vec![50.0, 65.0],
                seeds: 2,
                duration_s: 4.0,
            },
        }
    }

    #[test]
    fn a_sweep_point_is_the_compare_grid_of_its_own_scenario() {
        let s = Scenario::default();
        let p = plan(&["damper.ce_ns_m=400,1600", "control.smc.k=10,35"]);
        let rows = p.run(&s, Shard::default(), 0, &|| {}).unwrap();
        assert_eq!(rows.len(), 2 * 2 * 2 * 2 * 2);
        assert_eq!(rows[0].set.values, vec![400.0, 10.0]);
        assert_eq!(rows[8].set.values, vec![400.0, 35.0]);
        assert_eq!(rows[31].set.values, vec![1600.0, 35.0]);
        let mut one = s.clone();
        one.set_many(&[("damper.ce_ns_m", 1600.0), ("control.smc.k", 35.0)]).unwrap();
        let alone = compare::run(&one.system().unwrap(), &one.ride, &p.grid, 1, &|| {}).unwrap();
        let tail: Vec<&CompareRow> = rows[24..].iter().map(|r| &r.row).collect();
        assert_eq!(serde_json::to_string(&tail).unwrap(), serde_json::to_string(&alone).unwrap());
        // The SMC gain moves SMC's rides, not skyhook's; c_e moves both.
        assert_eq!(rows[0].row.aw_m_s2, rows[8].row.aw_m_s2);
        assert_ne!(rows[1].row.aw_m_s2, rows[9].row.aw_m_s2);
        assert_ne!(rows[0].row.aw_m_s2, rows[16].row.aw_m_s2);
        let j = serde_json::to_value(&rows[0]).unwrap();
        assert_eq!(j["damper.ce_ns_m"], 400.0);
        assert_eq!(j["controller"], "skyhook");
    }

    #[test]
    fn shards_joined_in_order_are_the_whole_sweep_on_any_thread_count() {
        let s = Scenario::default();
        let p = plan(&["control.smc.k=10,35,100"]);
        let whole = serde_json::to_string(&p.run(&s, Shard::default(), 1, &|| {}).unwrap()).unwrap();
        let mut joined = Vec::new();
        for index in 1..=5 {
            joined.extend(p.run(&s, Shard { index, count: 5 }, 0, &|| {}).unwrap());
        }
        assert_eq!(serde_json::to_string(&joined).unwrap(), whole);
        assert_eq!(p.prepare(&s, Shard { index: 1, count: 5 }).unwrap().rides(), 2 * 3);
    }

    #[test]
    fn every_point_is_checked_before_any_ride() {
        let s = Scenario::default();
        let e = plan(&["control.smc.k=10,35", "x.y=1"]).validate(&s, Shard::default()).unwrap_err();
        assert!(e.to_string().contains("\"x.y\""), "{e}");
        let e = plan(&["control.smc.k=1,1"]).validate(&s, Shard::default());
        assert!(e.is_ok(), "repeated values are the user's choice");
        let e = plan(&["control.smc.k=1", "control.smc.k=2"]).validate(&s, Shard::default()).unwrap_err();
        assert!(e.to_string().contains("each key once"), "{e}");
        let big = plan(&["control.smc.k=1:2:1000", "damper.ce_ns_m=400:1600:1000"]);
        assert!(big
            .validate(&s, Shard::default())
            .unwrap_err()
            .to_string()
            .contains("at most 1000000 rides"));
        let e = plan(&[]).validate(&s, Shard { index: 1, count: 9 }).unwrap_err();
        assert!(e.to_string().contains("at most 4 shards"), "{e}");
    }
}
