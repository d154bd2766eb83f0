//! A candidate design's score: one controller's rides over a compare grid under the scenario with
//! the candidate's key values. Every candidate rides the same roads with the same seeds (common
//! random numbers), so that two candidates differ by their design, not by their noise.

use super::vary::DesignVar;
use crate::control::ControllerKind;
use crate::error::{Error, Result};
use crate::grid::batched::{Kernel, KernelPath};
use crate::grid::compare::{self, CompareGrid, CompareRow};
use crate::grid::Job;
use crate::ride::RideConfig;
use crate::scenario::Scenario;
use crate::sweep::SetValues;
use crate::system::System;
use serde::Serialize;
use std::sync::Arc;

/// The objective of a candidate that breaks a constraint: above every feasible a_w, so that a
/// search prefers any feasible design, and growing with the violation so that it is led back.
const INFEASIBLE: f64 = 1.0e3;
/// The objective of a candidate that could not be ridden (a scenario error, a diverged ride).
const FAILED: f64 = 1.0e6;

/// What a search minimises and under which constraints.
#[derive(Debug, Clone)]
pub struct DesignProblem {
    scenario: Scenario,
    vars: Vec<DesignVar>,
    controller: ControllerKind,
    grid: CompareGrid,
    keys: Arc<[String]>,
    max_travel_rms_m: Option<f64>,
    path: Option<KernelPath>,
}

/// Where an evaluated design came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Origin {
    /// The scenario as given (the paper's design on the defaults).
    Scenario,
    /// A candidate of the search.
    Search,
}

/// One evaluated design: its key values and its grid means.
#[derive(Debug, Clone, Serialize)]
pub struct Evaluation {
    /// Order of evaluation (0 = the scenario as given).
    pub evaluation: usize,
    /// The scenario as given or a candidate.
    pub origin: Origin,
    /// The search's generation (0: the scenario and the first swarm).
    pub generation: usize,
    /// The decision variables' values, in their keys' units.
    #[serde(flatten)]
    pub set: SetValues,
    /// The controller ridden.
    pub controller: ControllerKind,
    /// Cushion a_w (Wk, ISO 2631-1), m/s², mean over the grid's cells (NaN when not ridden).
    pub aw_m_s2: f64,
    /// Suspension travel r.m.s., m, mean over the cells.
    pub travel_rms_m: f64,
    /// End-stop hits, summed over the cells.
    pub end_stop_hits: usize,
    /// a_w over that of the same design with the field off (passive) on the same cell, mean over
    /// the cells.
    pub aw_rel_passive: f64,
    /// Meets every constraint: no end-stop hit, travel r.m.s. within its limit if one is set
    /// (the field stays within its limit by the semi-active stage, Eq. 18).
    pub feasible: bool,
    /// What the search minimised: a_w if feasible, else 1000 + the violation (hits + travel
    /// excess over its limit), 1e6 when the design could not be ridden.
    pub objective: f64,
    /// Why it could not be ridden, if so.
    pub error: Option<String>,
}

impl DesignProblem {
    /// Checks every variable against the scenario (each key once), the grid and the kernel, so
    /// that an error comes before the first ride. The grid's controllers are replaced by
    /// `controller` (passive is ridden beside it as the reference).
    pub fn new(
        scenario: &Scenario,
        vars: Vec<DesignVar>,
        controller: ControllerKind,
        grid: &CompareGrid,
        max_travel_rms_m: Option<f64>,
        kernel: Kernel,
    ) -> Result<Self> {
        if vars.is_empty() {
            return Err(Error::invalid("--vary", "at least one KEY=LO:HI", "none"));
        }
        for (i, v) in vars.iter().enumerate() {
            v.validate(scenario)?;
            if vars[..i].iter().any(|w| w.key == v.key) {
                return Err(Error::invalid("--vary", "each key once", &v.key));
            }
        }
        if let Some(t) = max_travel_rms_m {
            crate::error::require_positive("--max-travel-rms-m", t)?;
        }
        let grid = CompareGrid { controllers: vec![controller], ..grid.clone() };
        grid.validate(&scenario.system()?, &scenario.ride)?;
        let keys = vars.iter().map(|v| v.key.clone()).collect();
        let path = kernel.path()?;
        Ok(Self { scenario: scenario.clone(), vars, controller, grid, keys, max_travel_rms_m, path })
    }

    /// The same problem for another controller.
    pub fn with_controller(&self, controller: ControllerKind) -> Self {
        let grid = CompareGrid { controllers: vec![controller], ..self.grid.clone() };
        Self { controller, grid, ..self.clone() }
    }

    /// The same problem with the travel constraint at `max_travel_rms_m` (the ε-constraint
    /// searches of [`front_search`](super::front_search)).
    pub fn with_travel_limit(&self, max_travel_rms_m: f64) -> Self {
        Self { max_travel_rms_m: Some(max_travel_rms_m), ..self.clone() }
    }

    /// The same problem riding another grid of roads, speeds, masses and seeds (its controllers
    /// replaced as in [`DesignProblem::new`]), checked as there.
    pub fn with_grid(&self, grid: &CompareGrid) -> Result<Self> {
        let grid = CompareGrid { controllers: vec![self.controller], ..grid.clone() };
        grid.validate(&self.scenario.system()?, &self.scenario.ride)?;
        Ok(Self { grid, ..self.clone() })
    }

    /// The decision variables.
    pub fn vars(&self) -> &[DesignVar] {
        &self.vars
    }

    /// The controller whose design is searched.
    pub fn controller(&self) -> ControllerKind {
        self.controller
    }

    /// The grid every candidate rides.
    pub fn grid(&self) -> &CompareGrid {
        &self.grid
    }

    /// The variables' values in the scenario as given.
    pub fn scenario_values(&self) -> Result<Vec<f64>> {
        self.vars.iter().map(|v| self.scenario.get_f64(&v.key)).collect()
    }

    /// The scenario with the variables at `values`.
    pub fn scenario_at(&self, values: &[f64]) -> Result<Scenario> {
        let mut s = self.scenario.clone();
        let set: Vec<(&str, f64)> =
            self.keys.iter().map(String::as_str).zip(values.iter().copied()).collect();
        s.set_many(&set)?;
        Ok(s)
    }

    /// The scenario of the design at `values` as a file would hold it: the values set, the
    /// controller selected and, when the grid has one cell, that cell's ride and driver (the
    /// compare grid's own mapping, `CompareGrid::cell_ride`), so that riding it is that cell's ride.
    pub fn design_scenario(&self, values: &[f64]) -> Result<Scenario> {
        let mut s = self.scenario_at(values)?;
        s.control.controller = self.controller;
        if let [cell] = &self.grid.cells()[..] {
            let (system, ride) = self.grid.cell_ride(&s.system()?, &s.ride, cell);
            s.ride = RideConfig { history_decimation: s.ride.history_decimation, ..ride };
            s.seat.driver_mass_kg = system.seat.driver_mass_kg;
        }
        Ok(s)
    }

    /// Rides per evaluated design.
    pub fn rides_per_design(&self) -> usize {
        self.grid.rides()
    }

    /// Scores the designs at `values` (each in the keys' units), numbered from `first`, on the
    /// current thread pool, in one run of the grid so that candidates share the kernel's batches;
    /// `progress` after each ride.
    pub fn evaluate(
        &self,
        values: &[Vec<f64>],
        first: usize,
        (origin, generation): (Origin, usize),
        progress: &(dyn Fn() + Sync),
    ) -> Vec<Evaluation> {
        let points: Vec<Result<(System, RideConfig)>> = values
            .iter()
            .map(|v| {
                let s = self.scenario_at(v)?;
                Ok((s.system()?, s.ride))
            })
            .collect();
        let cells = self.grid.cells();
        let mut jobs = Vec::with_capacity(points.len() * cells.len());
        for (system, base) in points.iter().flatten() {
            jobs.extend(cells.iter().map(|cell| Job { system, base, cell }));
        }
        let mut rides = compare::run_jobs(&jobs, &self.grid, self.path, progress).into_iter();
        values
            .iter()
            .zip(&points)
            .enumerate()
            .map(|(i, (v, point))| {
                let scored = match point {
                    Ok(_) => self.score(rides.by_ref().take(cells.len())),
                    Err(e) => Err(Error::Parse(e.to_string())),
                };
                self.evaluation(first + i, origin, generation, v, scored)
            })
            .collect()
    }

    /// Means over the cells: (a_w, travel r.m.s., hits, a_w over passive's).
    fn score(&self, cells: impl Iterator<Item = Result<Vec<CompareRow>>>) -> Result<(f64, f64, usize, f64)> {
        let (mut aw, mut travel, mut hits, mut rel, mut n) = (0.0, 0.0, 0, 0.0, 0usize);
        for rows in cells {
            for r in rows? {
                if r.controller == self.controller {
                    aw += r.aw_m_s2;
                    travel += r.travel_rms_m;
                    hits += r.end_stop_hits;
                    rel += r.aw_rel_passive;
                    n += 1;
                }
            }
        }
        let n = n as f64;
        Ok((aw / n, travel / n, hits, rel / n))
    }

    fn evaluation(
        &self,
        evaluation: usize,
        origin: Origin,
        generation: usize,
        values: &[f64],
        scored: Result<(f64, f64, usize, f64)>,
    ) -> Evaluation {
        let set = SetValues { keys: self.keys.clone(), values: values.to_vec() };
        let base = Evaluation {
            evaluation,
            origin,
            generation,
            set,
            controller: self.controller,
            aw_m_s2: f64::NAN,
            travel_rms_m: f64::NAN,
            end_stop_hits: 0,
            aw_rel_passive: f64::NAN,
            feasible: false,
            objective: FAILED,
            error: None,
        };
        match scored {
            Err(e) => Evaluation { error: Some(e.to_string()), ..base },
            Ok((aw, travel, hits, rel)) => self.judged(Evaluation {
                aw_m_s2: aw,
                travel_rms_m: travel,
                end_stop_hits: hits,
                aw_rel_passive: rel,
                ..base
            }),
        }
    }

    /// `e` with its feasibility and objective under this problem's constraints (an evaluation of
    /// a problem with another travel limit judged by this one's).
    pub fn judged(&self, e: Evaluation) -> Evaluation {
        if e.error.is_some() {
            return Evaluation { feasible: false, objective: FAILED, ..e };
        }
        let excess = self.max_travel_rms_m.map_or(0.0, |t| ((e.travel_rms_m - t) / t).max(0.0));
        let feasible = e.end_stop_hits == 0 && excess == 0.0;
        let objective = if feasible { e.aw_m_s2 } else { INFEASIBLE + e.end_stop_hits as f64 + excess };
        Evaluation { feasible, objective, ..e }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn grid(seeds: u64) -> CompareGrid {
        CompareGrid {
            controllers: vec![ControllerKind::Passive],
            roads: vec!["paved".into(), "asphalt".into()],
            speeds_m_s: vec![0.0],
            driver_masses_kg: vec![50.0, 65.0],
            seeds,
            duration_s: 4.0,
        }
    }

    /// A candidate's means are those of `compare` run on the scenario with its values set, and the
    /// same design scores the same wherever it comes in a generation (common random numbers).
    #[test]
    fn a_design_scores_the_mean_of_its_compare_rows() {
        let s = Scenario::default();
        let vars = vec![
            DesignVar::parse("damper.ce_ns_m=300:1600").unwrap(),
            DesignVar::parse("control.skyhook.c_sky_ns_m=0:4000").unwrap(),
        ];
        let p = DesignProblem::new(&s, vars, ControllerKind::Skyhook, &grid(2), None, Kernel::Auto).unwrap();
        let designs = vec![vec![500.0, 2500.0], vec![1200.0, 800.0], vec![500.0, 2500.0]];
        let e = p.evaluate(&designs, 7, (Origin::Search, 3), &|| {});
        assert_eq!((e[0].evaluation, e[2].evaluation, e[1].generation), (7, 9, 3));
        assert_eq!(
            serde_json::to_string(&e[0]).unwrap().replace("\"evaluation\":7", ""),
            serde_json::to_string(&e[2]).unwrap().replace("\"evaluation\":9", "")
        );
        let at = p.scenario_at(&designs[1]).unwrap();
        let g = CompareGrid { controllers: vec![ControllerKind::Skyhook], ..grid(2) };
        let rows = compare::run(&at.system().unwrap(), &at.ride, &g, 1, &|| {}).unwrap();
        let mine: Vec<&CompareRow> =
            rows.iter().filter(|r| r.controller == ControllerKind::Skyhook).collect();
        let mean = |f: fn(&CompareRow) -> f64| mine.iter().map(|r| f(r)).sum::<f64>() / mine.len() as f64;
        assert_eq!(mine.len(), 8);
        assert_eq!(e[1].aw_m_s2, mean(|r| r.aw_m_s2));
        assert_eq!(e[1].travel_rms_m, mean(|r| r.travel_rms_m));
        assert_eq!(e[1].aw_rel_passive, mean(|r| r.aw_rel_passive));
        assert_eq!(e[1].feasible, e[1].end_stop_hits == 0);
        if e[1].feasible {
            assert_eq!(e[1].objective, e[1].aw_m_s2);
        }
    }

    /// Constraints: a travel limit under every design's travel makes each infeasible, with an
    /// objective above every feasible one; a design the scenario refuses is an error, not a ride.
    #[test]
    fn constraints_and_refused_designs_are_reported() {
        let s = Scenario::default();
        let vars = vec![DesignVar::parse("damper.ce_ns_m=300:1600").unwrap()];
        let tight =
            DesignProblem::new(&s, vars.clone(), ControllerKind::Passive, &grid(1), Some(1e-6), Kernel::Auto)
                .unwrap();
        let e = tight.evaluate(&[vec![800.0], vec![-1.0]], 0, (Origin::Search, 0), &|| {});
        assert!(!e[0].feasible && e[0].objective > 1e3 && e[0].objective < 1e6, "{:?}", e[0]);
        assert_eq!(e[1].objective, 1e6);
        assert!(e[1].error.as_deref().unwrap().contains("damper.ce_ns_m"), "{:?}", e[1].error);
        for bad in [vec![], vec![vars[0].clone(), vars[0].clone()]] {
            assert!(
                DesignProblem::new(&s, bad, ControllerKind::Passive, &grid(1), None, Kernel::Auto).is_err()
            );
        }
        let e = DesignProblem::new(&s, vars, ControllerKind::Passive, &grid(1), Some(-1.0), Kernel::Auto)
            .unwrap_err();
        assert!(e.to_string().contains("--max-travel-rms-m"), "{e}");
    }
}
