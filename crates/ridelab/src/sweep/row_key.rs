//! What names a row of a plan, so that rows read back from files (a shard's, for `merge`) can be
//! checked to be the plan's rows in the plan's order.

use super::plan::{SweepPlan, SweepRow};
use crate::control::ControllerKind;
use std::ops::Range;

/// The key columns of a row: its swept values, controller, road, driver mass and seed. (The
/// speed column is the speed the road was driven at, a preset's own for the plan's 0, so it is
/// not a key.)
#[derive(Debug, Clone, PartialEq)]
pub struct RowKey {
    /// The swept keys' values.
    pub values: Vec<f64>,
    /// The controller.
    pub controller: ControllerKind,
    /// The road.
    pub road: String,
    /// The driver mass, kg.
    pub driver_mass_kg: f64,
    /// The road seed.
    pub seed: u64,
}

impl RowKey {
    /// The key of `row`.
    pub fn of(row: &SweepRow) -> Self {
        let r = &row.row;
        Self {
            values: row.set.values.clone(),
            controller: r.controller,
            road: r.road.clone(),
            driver_mass_kg: r.driver_mass_kg,
            seed: r.seed,
        }
    }
}

impl std::fmt::Display for RowKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for v in &self.values {
            write!(f, "{v}, ")?;
        }
        write!(f, "{}, {}, {} kg, seed {}", self.controller, self.road, self.driver_mass_kg, self.seed)
    }
}

impl SweepPlan {
    /// The keys of the rows of the plan's cells `cells`, in plan order (set values, road, speed,
    /// mass, seed, then the grid's controllers), as [`SweepPlan::run`] gives them.
    pub fn row_keys(&self, cells: Range<usize>) -> Vec<RowKey> {
        let grid_cells = self.grid.cells();
        let per_combo = grid_cells.len().max(1);
        let mut out = Vec::new();
        for i in cells {
            let values = self.combo(i / per_combo);
            let Some(c) = grid_cells.get(i % per_combo) else { break };
            for &controller in &self.grid.controllers {
                out.push(RowKey {
                    values: values.clone(),
                    controller,
                    road: c.road.clone(),
                    driver_mass_kg: c.mass,
                    seed: c.seed,
                });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::RowKey;
    use crate::control::ControllerKind;
    use crate::grid::compare::CompareGrid;
    use crate::grid::Shard;
    use crate::sweep::{SweepAxis, SweepPlan};

    #[test]
    fn the_row_keys_are_those_of_the_rows_a_run_gives() {
        let plan = SweepPlan {
            axes: vec![SweepAxis { key: "damper.ce_ns_m".into(), values: vec![400.0, 900.0] }],
            grid: CompareGrid {
                controllers: vec![ControllerKind::Smc, ControllerKind::Passive],
                roads: vec!["paved".into()],
                speeds_m_s: vec![0.0],
                driver_masses_kg: vec![50.0, 65.0],
                seeds: 2,
                duration_s: 1.0,
            },
        };
        let s = crate::scenario::Scenario::default();
        let shard = Shard { index: 2, count: 3 };
        let rows = plan.run(&s, shard, 1, &|| ()).unwrap();
        let keys: Vec<RowKey> = rows.iter().map(RowKey::of).collect();
        assert_eq!(keys, plan.row_keys(shard.range(plan.cells())));
        assert_eq!(plan.row_keys(0..plan.cells()).len(), 2 * 2 * 2 * 2);
    }
}
