//! The two-objective front by the ε-constraint method: after the search without a travel limit
//! (or with the problem's own), one search per travel limit between the least travel the first
//! search saw and its best design's travel, each minimising a_w with the travel r.m.s. within its
//! limit. The front is the non-dominated set (a_w, travel r.m.s.) of every evaluation of every
//! search that meets the problem's own constraints, so it is never worse than the first search's.

use super::evaluate::{DesignProblem, Evaluation};
use super::pareto::front;
use super::search::{optimize, Outcome, SearchSettings};
use crate::error::{Error, Result};

/// The searches of [`front_search`] and their front.
#[derive(Debug, Clone)]
pub struct FrontSearch {
    /// The search under the problem's own constraints.
    pub main: Outcome,
    /// The searches under each travel limit, m, ascending.
    pub constrained: Vec<(f64, Outcome)>,
    /// The front, lowest a_w first, as (search, evaluation): search 0 the main one, k the k-th
    /// constrained one; each evaluation judged by the problem's own constraints
    /// ([`DesignProblem::judged`]), so its first is the best feasible design of all the searches.
    pub front: Vec<(usize, Evaluation)>,
}

impl FrontSearch {
    /// The travel limit of search `search` (`None` for the main one, 0).
    pub fn limit(&self, search: usize) -> Option<f64> {
        search.checked_sub(1).map(|k| self.constrained[k].0)
    }

    /// Every search's evaluations: (search, its travel limit if constrained, the evaluations).
    pub fn searches(&self) -> impl Iterator<Item = (usize, Option<f64>, &[Evaluation])> {
        let outcomes = std::iter::once(&self.main).chain(self.constrained.iter().map(|(_, o)| o));
        outcomes.enumerate().map(|(k, o)| (k, self.limit(k), &o.evaluations[..]))
    }

    /// The best feasible design of all the searches.
    pub fn best(&self) -> Option<&Evaluation> {
        self.front.first().map(|(_, e)| e)
    }
}

/// The travel limits of `points` ε-constraint searches after `main`: evenly from the least travel
/// r.m.s. among its feasible designs up to (not including) its best design's; none without a best.
pub fn travel_limits(main: &Outcome, points: usize) -> Vec<f64> {
    let Some(best) = main.best else { return Vec::new() };
    let top = main.evaluations[best].travel_rms_m;
    let least = main.evaluations.iter().filter(|e| e.feasible).map(|e| e.travel_rms_m).fold(top, f64::min);
    (0..points).map(|k| least + (top - least) * k as f64 / points as f64).collect()
}

/// Rides `front_search` takes for `points` limits.
pub fn front_search_rides(problem: &DesignProblem, settings: SearchSettings, points: usize) -> usize {
    settings.rides(problem) * (1 + points)
}

/// The search of `problem`, then `points` searches each with a travel limit of
/// [`travel_limits`], on `threads` threads; `progress` after each ride. The same searches and
/// front for any thread count.
pub fn front_search(
    problem: &DesignProblem,
    settings: SearchSettings,
    points: usize,
    threads: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<FrontSearch> {
    if points > 64 {
        return Err(Error::invalid("--front-points", "at most 64", points));
    }
    let main = optimize(problem, settings, threads, progress)?;
    let limits = travel_limits(&main, points);
    let mut constrained = Vec::with_capacity(limits.len());
    for (k, &limit) in limits.iter().enumerate() {
        let search = SearchSettings { seed: settings.seed.wrapping_add(k as u64 + 1), ..settings };
        constrained.push((limit, optimize(&problem.with_travel_limit(limit), search, threads, progress)?));
    }
    // Skipped limits still report their rides, so that a progress bar ends full.
    for _ in 0..(points - limits.len()) * settings.rides(problem) {
        progress();
    }
    let mut out = FrontSearch { main, constrained, front: Vec::new() };
    let pooled: Vec<(usize, Evaluation)> = out
        .searches()
        .flat_map(|(s, _, evaluations)| evaluations.iter().map(move |e| (s, problem.judged(e.clone()))))
        .filter(|(_, e)| e.feasible)
        .collect();
    let points: Vec<(f64, f64)> = pooled.iter().map(|(_, e)| (e.aw_m_s2, e.travel_rms_m)).collect();
    out.front = front(&points).into_iter().map(|k| pooled[k].clone()).collect();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::search::tests::problem;
    use super::*;
    use crate::optimize::Origin;

    /// Passive damping: stiffer damping lowers travel and, past the a_w optimum, raises a_w, so
    /// the front is the damping above the optimum.
    ///
    /// The front against a brute-force scan of c_e (97 points, 25 N·s/m apart) under each travel
    /// limit: each constrained search's best meets its limit, and the front's lowest a_w within the
    /// limit is within 0.3 % of the scan's; the front is a staircase, nothing of the first
    /// search's front is better than it, and it spans at least as much travel.
    #[test]
    fn each_limit_finds_what_a_scan_finds_under_it() {
        let p = problem();
        let settings = SearchSettings { particles: 16, generations: 10, seed: 2 };
        let f = front_search(&p, settings, 4, 0, &|| {}).unwrap();
        assert_eq!(f.constrained.len(), 4);
        let scan: Vec<Vec<f64>> = (0..97).map(|i| vec![100.0 + 25.0 * i as f64]).collect();
        let scanned = p.evaluate(&scan, 0, (Origin::Search, 0), &|| {});
        let on_front: Vec<&Evaluation> = f.front.iter().map(|(_, e)| e).collect();
        let best_under = |v: &mut dyn Iterator<Item = &Evaluation>, limit: f64| {
            v.filter(|e| e.feasible && e.travel_rms_m <= limit)
                .map(|e| e.aw_m_s2)
                .fold(f64::INFINITY, f64::min)
        };
        for (limit, o) in &f.constrained {
            let best = &o.evaluations[o.best.expect("a feasible design under the limit")];
            assert!(best.travel_rms_m <= *limit && best.end_stop_hits == 0, "{best:?} over {limit}");
            let scan_best = best_under(&mut scanned.iter(), *limit);
            let front_best = best_under(&mut on_front.iter().copied(), *limit);
            assert!(front_best <= scan_best * 1.003, "limit {limit}: front {front_best} vs scan {scan_best}");
        }
        for w in on_front.windows(2) {
            assert!(w[0].aw_m_s2 <= w[1].aw_m_s2 && w[0].travel_rms_m >= w[1].travel_rms_m, "{w:?}");
        }
        for &i in &f.main.front {
            let e = &f.main.evaluations[i];
            assert!(on_front.iter().any(|d| d.aw_m_s2 <= e.aw_m_s2 && d.travel_rms_m <= e.travel_rms_m));
        }
        let spread = |v: &[&Evaluation]| {
            let t = v.iter().map(|e| e.travel_rms_m);
            t.clone().fold(f64::MIN, f64::max) - t.fold(f64::MAX, f64::min)
        };
        let main_front: Vec<&Evaluation> = f.main.front.iter().map(|&i| &f.main.evaluations[i]).collect();
        assert!(on_front.len() >= main_front.len() && spread(&on_front) >= spread(&main_front));
        let again = front_search(&p, settings, 4, 1, &|| {}).unwrap();
        let values =
            |f: &FrontSearch| f.front.iter().map(|(s, e)| (*s, e.set.values.clone())).collect::<Vec<_>>();
        assert_eq!(values(&again), values(&f), "the same front on one thread");
        assert_eq!(f.best().unwrap().aw_m_s2, on_front[0].aw_m_s2);
    }

    #[test]
    fn limits_span_the_least_travel_to_the_best_design() {
        let p = problem();
        let o = optimize(&p, SearchSettings { particles: 4, generations: 1, seed: 1 }, 0, &|| {}).unwrap();
        let l = travel_limits(&o, 3);
        let top = o.evaluations[o.best.unwrap()].travel_rms_m;
        let least = o.evaluations.iter().filter(|e| e.feasible).map(|e| e.travel_rms_m).fold(top, f64::min);
        assert_eq!(l.len(), 3);
        assert_eq!(l[0], least);
        assert!(l.windows(2).all(|w| w[0] < w[1]) && l[2] < top);
        assert!(front_search(&p, SearchSettings::default(), 65, 0, &|| {}).is_err());
    }
}
