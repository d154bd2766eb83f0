//! Rides of a grid that are one ride: the same seat with the same driver, truck, roads and
//! step, the same ride settings and cell, and the same built controller. A sweep over one
//! controller's keys (`--set control.smc.k=10,35,100`) leaves the other controllers' rides and
//! the passive reference the same at every value: each such ride is stepped once and its score
//! given to its twins, bit for bit what stepping it again would give (a ride is a deterministic
//! function of these inputs).

use super::cells::Job;
use crate::comfort::RideScore;
use crate::control::{AnyController, ControlConfig, ControllerKind, Guarded};
use crate::error::{Error, Result};
use crate::ride::RideConfig;
use crate::system::System;
use std::collections::HashMap;
use std::hash::{DefaultHasher, Hasher};

/// A cell's rides in the order of its controllers, each the ride's score with its speed (m/s),
/// or `None` for a ride left to its twin.
pub(crate) type Stepped = Vec<Option<Result<(RideScore, f64)>>>;

/// What a ride is made of besides its road, speed and seed.
#[derive(Debug, PartialEq)]
struct RideInputs {
    /// The system with the cell's driver on the seat and, of the controllers' section, only
    /// what a ride reads besides its controller: the sample rate and the field's lag.
    system: System,
    /// The ride settings the cell's are made from.
    base: RideConfig,
    /// The controller as built for this driver, in its end-stop guard.
    controller: Guarded<AnyController>,
}

impl RideInputs {
    /// The inputs of `kind`'s ride of a `mass_kg` driver; `None` where the controller cannot be
    /// built (such a ride shares nothing, and reports its own error).
    fn of(system: &System, base: &RideConfig, mass_kg: f64, kind: ControllerKind) -> Option<Self> {
        let mut system = system.clone();
        system.seat.driver_mass_kg = mass_kg;
        let controller = system.controller(kind).ok()?;
        let c = &system.control;
        system.control = ControlConfig {
            sample_rate_hz: c.sample_rate_hz,
            field_lag_s: c.field_lag_s,
            ..Default::default()
        };
        Some(Self { system, base: base.clone(), controller })
    }

    /// A hash of the printed inputs: equal inputs print alike (classes are then told apart
    /// exactly, by `==`).
    fn hash(&self) -> u64 {
        struct Hashing(DefaultHasher);
        impl std::fmt::Write for Hashing {
            fn write_str(&mut self, s: &str) -> std::fmt::Result {
                self.0.write(s.as_bytes());
                Ok(())
            }
        }
        let mut h = Hashing(DefaultHasher::new());
        // Formatting fails only when the writer does, and this one never does.
        let _ = std::fmt::write(&mut h, format_args!("{self:?}"));
        h.0.finish()
    }
}

/// For each ride of a grid's jobs (job, controller), the earlier job whose ride it is, if any.
pub(crate) struct Twins {
    kinds: usize,
    of: Vec<Option<usize>>,
}

impl Twins {
    /// The twins among the rides of `jobs` under `kinds` (the jobs' systems and ride settings
    /// are told apart by address: a grid's jobs share them).
    pub fn find(jobs: &[Job<'_>], kinds: &[ControllerKind]) -> Self {
        let mut points: HashMap<(*const System, *const RideConfig), usize> = HashMap::new();
        let point_of: Vec<usize> = jobs
            .iter()
            .map(|j| {
                let next = points.len();
                *points.entry((j.system, j.base)).or_insert(next)
            })
            .collect();
        let mut job_at: HashMap<(usize, usize), usize> = HashMap::new();
        for (i, (job, &p)) in jobs.iter().zip(&point_of).enumerate() {
            job_at.entry((p, job.cell.index)).or_insert(i);
        }
        // Per point, driver mass and controller: the first point whose ride has the same inputs.
        let mut classes: HashMap<u64, Vec<(RideInputs, usize)>> = HashMap::new();
        let mut first: HashMap<(usize, u64, usize), usize> = HashMap::new();
        let mut of = Vec::with_capacity(jobs.len() * kinds.len());
        for (job, &p) in jobs.iter().zip(&point_of) {
            for (k, &kind) in kinds.iter().enumerate() {
                let rep = *first.entry((p, job.cell.mass.to_bits(), k)).or_insert_with(|| {
                    RideInputs::of(job.system, job.base, job.cell.mass, kind).map_or(p, |inputs| {
                        let class = classes.entry(inputs.hash()).or_default();
                        match class.iter().find(|(c, _)| *c == inputs) {
                            Some(&(_, q)) => q,
                            None => {
                                class.push((inputs, p));
                                p
                            }
                        }
                    })
                });
                of.push(if rep == p { None } else { job_at.get(&(rep, job.cell.index)).copied() });
            }
        }
        Self { kinds: kinds.len(), of }
    }

    /// The earlier job whose ride under controller `k` job `j`'s is (`None`: it is stepped).
    pub fn of(&self, j: usize, k: usize) -> Option<usize> {
        self.of[j * self.kinds + k]
    }

    /// Which of job `j`'s rides are stepped, in `kinds` order.
    pub fn steps(&self, j: usize) -> Vec<bool> {
        self.of[j * self.kinds..(j + 1) * self.kinds].iter().map(Option::is_none).collect()
    }

    /// Each job's scores in `kinds` order: the stepped rides', and each other ride's from its
    /// twin; a cell's error is its first ride's in that order, as when every ride is stepped.
    pub fn fill(&self, stepped: Vec<Result<Stepped>>) -> Vec<Result<Vec<(RideScore, f64)>>> {
        let unstepped = |j: usize, k: usize| {
            Error::Numerical(format!("ride {k} of cell {j} was neither stepped nor shared"))
        };
        let taken = |j: usize, k: usize| match self.of(j, k).map(|t| &stepped[t]) {
            Some(Ok(rides)) => rides[k].clone().unwrap_or_else(|| Err(unstepped(j, k))),
            Some(Err(e)) => Err(e.clone()),
            None => Err(unstepped(j, k)),
        };
        stepped
            .iter()
            .enumerate()
            .map(|(j, cell)| match cell {
                Ok(rides) => {
                    rides.iter().enumerate().map(|(k, r)| r.clone().unwrap_or_else(|| taken(j, k))).collect()
                }
                Err(e) => Err(e.clone()),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::batched::{kernel_use, Kernel, KernelPath};
    use crate::grid::compare::{self, CompareGrid};
    use crate::grid::Cell;
    use crate::scenario::Scenario;
    use std::sync::atomic::{AtomicUsize, Ordering};

    fn system(toml: &str) -> System {
        Scenario::from_toml_str(toml, "t").unwrap().system().unwrap()
    }

    /// Five points over one grid (skyhook, SMC and passive on 4 cells): the paper's; another
    /// damping; another SMC gain; another sample rate; the paper's again at another address.
    /// The SMC gain's cells make a batch of their own, so that it steps SMC alone.
    #[test]
    fn rides_told_apart_only_by_another_controllers_keys_are_stepped_once() {
        let base = &RideConfig::default();
        let points = [
            system(""),
            system("[damper]\nce_ns_m = 1600.0\n"),
            system("[control.smc]\nk = 10.0\n"),
            system("[control]\nsample_rate_hz = 500.0\n"),
            system(""),
        ];
        let g = CompareGrid {
            controllers: vec![ControllerKind::Skyhook, ControllerKind::Smc],
            roads: vec!["paved".into()],
            speeds_m_s: vec![7.0],
            driver_masses_kg: vec![50.0, 65.0],
            seeds: 2,
            duration_s: 3.0,
        };
        let cells = g.cells();
        let jobs: Vec<Job<'_>> = points
            .iter()
            .flat_map(|system| cells.iter().map(move |cell: &Cell| Job { system, base, cell }))
            .collect();
        let (kinds, _) = g.kinds();
        let twins = Twins::find(&jobs, &kinds);
        let n = cells.len();
        let of =
            |p: usize, c: usize| -> Vec<Option<usize>> { (0..3).map(|k| twins.of(p * n + c, k)).collect() };
        for c in 0..n {
            assert_eq!(of(0, c), [None; 3], "the first point steps everything");
            assert_eq!(of(1, c), [None; 3], "the damping moves every ride");
            assert_eq!(of(2, c), [Some(c), None, Some(c)], "the SMC gain moves SMC's rides only");
            assert_eq!(of(3, c), [None; 3], "every ride reads the sample rate");
            assert_eq!(of(4, c), [Some(c); 3], "equal systems share every ride");
        }
        for (path, kernel) in [(None, Kernel::Scalar), (Some(KernelPath::detect()), Kernel::Auto)] {
            let calls = AtomicUsize::new(0);
            let rows = compare::run_jobs(&jobs, &g, path, &|| {
                calls.fetch_add(1, Ordering::Relaxed);
            });
            assert_eq!(calls.load(Ordering::Relaxed), 5 * n * 3, "a progress call per ride, shared or not");
            let used = kernel_use(&jobs, &g, path);
            assert_eq!(used.shared_rides, n * 2 + n * 3, "{used}");
            assert_eq!(used.batched_rides + used.scalar_rides, 5 * n * 3 - used.shared_rides, "{used}");
            let rows: Vec<Vec<_>> = rows.into_iter().map(Result::unwrap).collect();
            // Each point's rows are its grid's run alone, where nothing is shared.
            for (p, system) in points.iter().enumerate() {
                let alone = compare::run_with(system, base, &g, 1, kernel, &|| {}).unwrap();
                let mine: Vec<_> = rows[p * n..(p + 1) * n].iter().flatten().collect();
                assert_eq!(serde_json::to_string(&mine).unwrap(), serde_json::to_string(&alone).unwrap());
            }
            // The SMC gain does move SMC's rides: had they been shared, the rows would differ.
            assert_ne!(rows[2 * n][1].aw_m_s2, rows[0][1].aw_m_s2);
        }
    }

    #[test]
    fn a_ride_taken_from_its_twin_takes_its_error_and_a_cell_reports_its_first() {
        let score = RideScore {
            aw_m_s2: 0.5,
            vdv_m_s175: 1.0,
            rms_m_s2: 0.6,
            travel_rms_m: 0.01,
            end_stop_hits: 0,
            command_mean: 0.2,
        };
        let twins = Twins { kinds: 2, of: vec![None, None, Some(0), None] };
        let diverged = || Error::Numerical("diverged".into());
        let filled = twins.fill(vec![
            Ok(vec![Some(Ok((score, 7.0))), Some(Err(diverged()))]),
            Ok(vec![None, Some(Ok((score, 7.0)))]),
        ]);
        assert_eq!(filled[0].as_ref().unwrap_err().to_string(), diverged().to_string());
        assert_eq!(filled[1].as_ref().unwrap(), &vec![(score, 7.0); 2]);
        let filled =
            twins.fill(vec![Err(Error::Parse("road: bad".into())), Ok(vec![None, Some(Err(diverged()))])]);
        assert_eq!(filled[1].as_ref().unwrap_err().to_string(), "road: bad", "the twin's failure, first");
    }
}
