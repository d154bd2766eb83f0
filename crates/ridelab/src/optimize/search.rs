//! The search: argmin's particle swarm over the decision variables scaled to [0, 1], each
//! generation's candidates ridden together ([`DesignProblem::evaluate`]), every evaluation kept.

use super::evaluate::{DesignProblem, Evaluation, Origin};
use super::pareto::front;
use crate::control::ControllerKind;
use crate::error::{Error, Result};
use argmin::core::{CostFunction, Executor};
use argmin::solver::particleswarm::ParticleSwarm;
use rand_xoshiro::rand_core::SeedableRng;
use serde::Serialize;
use std::sync::Mutex;

/// How long and from where the swarm searches.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SearchSettings {
    /// Particles (candidates per generation), >= 2.
    pub particles: usize,
    /// Generations after the first.
    pub generations: usize,
    /// Seed of the swarm's random numbers (the roads' seeds are the grid's).
    pub seed: u64,
}

impl Default for SearchSettings {
    fn default() -> Self {
        Self { particles: 16, generations: 10, seed: 1 }
    }
}

/// Everything a search evaluated, the best feasible design and the Pareto front.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    /// Every evaluation in order; the first is the scenario as given.
    pub evaluations: Vec<Evaluation>,
    /// The scenario as given with the field off (passive): the reference a design is worth
    /// comparing with besides its own passive.
    pub passive_scenario: Evaluation,
    /// The evaluation with the lowest a_w among those meeting every constraint, if any.
    pub best: Option<usize>,
    /// The feasible evaluations no other feasible one beats in both a_w and travel r.m.s.
    /// (lowest a_w first): the front of what was evaluated, not of every possible design.
    pub front: Vec<usize>,
}

impl SearchSettings {
    /// Designs it will evaluate: the scenario's, then `particles` per generation.
    pub fn designs(&self) -> usize {
        1 + self.particles * (self.generations + 1)
    }

    /// Rides a search of `problem` takes: every design's, and the scenario's design with the
    /// field off.
    pub fn rides(&self, problem: &DesignProblem) -> usize {
        self.designs() * problem.rides_per_design() + problem.grid().cell_count()
    }

    fn validate(&self, rides_per_design: usize) -> Result<()> {
        if self.particles < 2 {
            return Err(Error::invalid("--particles", ">= 2", self.particles));
        }
        crate::budget::count("--particles", self.particles as u64, crate::budget::MAX_POINTS)?;
        crate::budget::count("--generations", self.generations as u64, crate::budget::MAX_POINTS)?;
        let rides = (self.designs() as u128).saturating_mul(rides_per_design as u128);
        if rides > crate::budget::MAX_RIDES as u128 {
            return Err(Error::invalid(
                "optimize (designs × rides per design)",
                format!("at most {} rides", crate::budget::MAX_RIDES),
                format!("{rides} rides"),
            ));
        }
        Ok(())
    }
}

/// The swarm's cost: a generation's positions as designs, ridden together, kept in `archive`.
struct Swarm<'a> {
    problem: &'a DesignProblem,
    archive: &'a Mutex<Vec<Evaluation>>,
    progress: &'a (dyn Fn() + Sync),
}

impl Swarm<'_> {
    fn costs(&self, positions: &[&Vec<f64>]) -> Vec<f64> {
        let values: Vec<Vec<f64>> = positions
            .iter()
            .map(|u| self.problem.vars().iter().zip(u.iter()).map(|(v, &u)| v.at(u)).collect())
            .collect();
        let mut archive = self.archive.lock().unwrap_or_else(|e| e.into_inner());
        let first = archive.len();
        let generation = (first - 1) / positions.len().max(1);
        let scored = self.problem.evaluate(&values, first, (Origin::Search, generation), self.progress);
        let costs = scored.iter().map(|e| e.objective).collect();
        archive.extend(scored);
        costs
    }
}

impl CostFunction for Swarm<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        Ok(self.costs(&[u])[0])
    }

    /// The whole generation in one run of the grid (the kernel's lanes hold several candidates).
    fn bulk_cost<P>(&self, params: &[P]) -> std::result::Result<Vec<f64>, argmin::core::Error>
    where
        P: std::borrow::Borrow<Vec<f64>> + argmin::core::SyncAlias,
    {
        let positions: Vec<&Vec<f64>> = params.iter().map(|p| p.borrow()).collect();
        Ok(self.costs(&positions))
    }
}

/// Searches `problem` with `settings` on `threads` threads (0 = all cores), `progress` after each
/// ride; the same evaluations for any thread count. The scenario as given is evaluated first.
pub fn optimize(
    problem: &DesignProblem,
    settings: SearchSettings,
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Outcome> {
    settings.validate(problem.rides_per_design())?;
    let pool = crate::grid::compare::thread_pool(threads)?;
    let given = problem.scenario_values()?;
    let d = problem.vars().len();
    let evaluations = pool.install(|| {
        let passive = problem.with_controller(ControllerKind::Passive);
        let mut reference =
            passive.evaluate(std::slice::from_ref(&given), 0, (Origin::Scenario, 0), progress);
        let first = problem.evaluate(&[given], 0, (Origin::Scenario, 0), progress);
        let archive = Mutex::new(first);
        let swarm = Swarm { problem, archive: &archive, progress };
        let solver = ParticleSwarm::new((vec![0.0; d], vec![1.0; d]), settings.particles)
            .with_rng_generator(rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(settings.seed));
        Executor::new(swarm, solver)
            .configure(|s| s.max_iters(settings.generations as u64))
            .run()
            .map_err(|e| Error::Numerical(format!("particle swarm: {e}")))?;
        let evaluations = archive.into_inner().unwrap_or_else(|e| e.into_inner());
        Ok::<_, Error>((evaluations, reference.remove(0)))
    })?;
    let (evaluations, passive_scenario) = evaluations;
    let feasible: Vec<usize> = (0..evaluations.len()).filter(|&i| evaluations[i].feasible).collect();
    let best =
        feasible.iter().copied().min_by(|&a, &b| evaluations[a].aw_m_s2.total_cmp(&evaluations[b].aw_m_s2));
    let points: Vec<(f64, f64)> =
        feasible.iter().map(|&i| (evaluations[i].aw_m_s2, evaluations[i].travel_rms_m)).collect();
    let front = front(&points).into_iter().map(|k| feasible[k]).collect();
    Ok(Outcome { evaluations, passive_scenario, best, front })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::grid::batched::Kernel;
    use crate::grid::compare::CompareGrid;
    use crate::optimize::DesignVar;
    use crate::scenario::Scenario;

    /// Passive damping c_e over 100–2500 N·s/m on one 5 s paved ride with 65 kg.
    pub(in crate::optimize) fn problem() -> DesignProblem {
        let grid = CompareGrid {
            controllers: vec![ControllerKind::Passive],
            roads: vec!["paved".into()],
            speeds_m_s: vec![0.0],
            driver_masses_kg: vec![65.0],
            seeds: 1,
            duration_s: 5.0,
        };
        let vars = vec![DesignVar::parse("damper.ce_ns_m=100:2500").unwrap()];
        DesignProblem::new(&Scenario::default(), vars, ControllerKind::Passive, &grid, None, Kernel::Auto)
            .unwrap()
    }

    /// The swarm's best passive damping against a brute-force scan of the same range (41 points,
    /// 60 N·s/m apart): at least as good as the scan's best feasible point to 0.2 %, and within two
    /// scan steps of it; every evaluation kept, the scenario's first; the best is on the front.
    #[test]
    fn the_swarm_finds_the_best_damping_a_scan_finds() {
        let p = problem();
        let settings = SearchSettings { particles: 8, generations: 8, seed: 3 };
        let out = optimize(&p, settings, 0, &|| {}).unwrap();
        assert_eq!(out.evaluations.len(), settings.designs());
        assert_eq!(out.evaluations[0].origin, Origin::Scenario);
        assert_eq!(out.evaluations[0].set.values, vec![p.scenario_values().unwrap()[0]]);
        let scan: Vec<Vec<f64>> = (0..41).map(|i| vec![100.0 + 60.0 * i as f64]).collect();
        let scanned = p.evaluate(&scan, 0, (Origin::Search, 0), &|| {});
        let scan_best =
            scanned.iter().filter(|e| e.feasible).min_by(|a, b| a.aw_m_s2.total_cmp(&b.aw_m_s2)).unwrap();
        let best = &out.evaluations[out.best.unwrap()];
        assert!(best.aw_m_s2 <= scan_best.aw_m_s2 * 1.002, "{best:?} vs {scan_best:?}");
        assert!((best.set.values[0] - scan_best.set.values[0]).abs() <= 120.0, "{best:?} vs {scan_best:?}");
        assert!(out.front.contains(&out.best.unwrap()));
        let given = &out.evaluations[0];
        assert_eq!(
            serde_json::to_value(&out.passive_scenario).unwrap(),
            serde_json::to_value(given).unwrap()
        );
        for &i in &out.front {
            assert!(out.evaluations[i].feasible);
        }
    }

    /// The same seed gives the same evaluations on one thread and on all; another seed other ones.
    #[test]
    fn a_search_is_deterministic_for_its_seed() {
        let p = problem();
        let settings = SearchSettings { particles: 4, generations: 2, seed: 9 };
        let json = |threads, seed| {
            let out = optimize(&p, SearchSettings { seed, ..settings }, threads, &|| {}).unwrap();
            serde_json::to_string(&out).unwrap()
        };
        assert_eq!(json(1, 9), json(2, 9));
        assert_ne!(json(1, 9), json(1, 10));
        let e = optimize(&p, SearchSettings { particles: 1, ..settings }, 1, &|| {}).unwrap_err();
        assert!(e.to_string().contains("--particles"), "{e}");
    }
}
