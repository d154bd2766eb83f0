//! The design study of `reproduce`, the question the paper leaves open: what a semi-active seat
//! buys over the best passive one. On both of the paper's roads and both of its driver masses
//! (Section 4.2: the nominal and the nominal + 15 kg), with common random numbers, it sets
//! side by side
//! - the paper's design: its seat passive and under its sliding-mode controller (Eqs. 14–19);
//! - the best passive damping c_e for the same seat;
//! - the best semi-active designs with the paper's ER damper geometry (Section 2.2), skyhook and
//!   clipped-optimal LQR, each with c_e and its own gain free;
//! - the same with a free geometry (electrode gap h and length L, so F_ER through Eq. 8; the
//!   electrode's width stays the cylinder's circumference, so its area follows L);
//! - skyhook on Spencer's MR damper (the dyno set, its 0 V damping and Bouc–Wen gain and its
//!   field gain free),
//!   which the batched kernel does not cover, so it rides scalar.
//!
//! Each searched design is then ridden on more seeds than the search saw, so that a design tuned
//! to one road's noise shows it.

use super::evaluate::{DesignProblem, Evaluation, Origin};
use super::search::{optimize, Outcome, SearchSettings};
use super::vary::DesignVar;
use crate::control::ControllerKind;
use crate::damper::DamperModel;
use crate::error::Result;
use crate::experiments::reproduce::PAPER_DELTA_M_KG;
use crate::grid::batched::Kernel;
use crate::grid::compare::CompareGrid;
use crate::scenario::Scenario;
use serde::Serialize;

/// The grid and the search of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// What every design rides in the search: the paper's two roads at their own speeds, the
    /// scenario's driver and one 15 kg heavier, one seed.
    pub grid: CompareGrid,
    /// The swarm of each search.
    pub settings: SearchSettings,
    /// The seeds 1..=N each chosen design is ridden on afterwards (more than the search saw).
    pub check_seeds: u64,
}

impl StudyConfig {
    /// The full study for a scenario whose driver weighs `driver_mass_kg`: 30 s rides, 16
    /// particles for 10 generations, checked on 4 seeds.
    pub fn new(driver_mass_kg: f64) -> Self {
        Self {
            grid: CompareGrid {
                controllers: vec![ControllerKind::Passive],
                roads: vec!["asphalt".into(), "paved".into()],
                speeds_m_s: vec![0.0],
                driver_masses_kg: vec![driver_mass_kg, driver_mass_kg + PAPER_DELTA_M_KG],
                seeds: 1,
                duration_s: 30.0,
            },
            settings: SearchSettings::default(),
            check_seeds: 4,
        }
    }

    /// The shortened study of `reproduce --quick`: 10 s rides, 6 particles for 3 generations,
    /// checked on 2 seeds.
    pub fn quick(&self) -> Self {
        Self {
            grid: CompareGrid { duration_s: 10.0, ..self.grid.clone() },
            settings: SearchSettings { particles: 6, generations: 3, ..self.settings },
            check_seeds: 2,
        }
    }

    /// The grid of the check on more seeds.
    pub fn check_grid(&self) -> CompareGrid {
        CompareGrid { seeds: self.check_seeds, ..self.grid.clone() }
    }
}

/// What is searched in one design of the study.
struct Design {
    name: &'static str,
    what: &'static str,
    controller: ControllerKind,
    damper: DamperModel,
    vars: &'static [(&'static str, f64, f64)],
}

const CE: (&str, f64, f64) = ("damper.ce_ns_m", 100.0, 1600.0);
const C_SKY: (&str, f64, f64) = ("control.skyhook.c_sky_ns_m", 0.0, 5000.0);
const A_REF: (&str, f64, f64) = ("control.lqr.accel_ref_m_s2", 0.05, 5.0);
const GAP: (&str, f64, f64) = ("damper.geometry.gap_m", 0.0005, 0.002);
const LENGTH: (&str, f64, f64) = ("damper.geometry.electrode_length_m", 0.06, 0.24);

/// The searched designs, in the table's order.
const DESIGNS: [Design; 6] = [
    Design {
        name: "best-passive",
        what: "the best passive damping c_e for the paper's seat",
        controller: ControllerKind::Passive,
        damper: DamperModel::Er,
        vars: &[CE],
    },
    Design {
        name: "skyhook-paper-geometry",
        what: "skyhook, the paper's ER damper geometry, c_e and c_sky free",
        controller: ControllerKind::Skyhook,
        damper: DamperModel::Er,
        vars: &[CE, C_SKY],
    },
    Design {
        name: "lqr-paper-geometry",
        what: "clipped-optimal LQR, the paper's ER damper geometry, c_e and the acceleration weight free",
        controller: ControllerKind::Lqr,
        damper: DamperModel::Er,
        vars: &[CE, A_REF],
    },
    Design {
        name: "skyhook-free-geometry",
        what: "skyhook, the ER damper's electrode gap and length free (F_ER by Eq. 8), c_e and c_sky free",
        controller: ControllerKind::Skyhook,
        damper: DamperModel::Er,
        vars: &[CE, C_SKY, GAP, LENGTH],
    },
    Design {
        name: "lqr-free-geometry",
        what: "clipped-optimal LQR, the ER damper's electrode gap and length free, c_e and the acceleration weight free",
        controller: ControllerKind::Lqr,
        damper: DamperModel::Er,
        vars: &[CE, A_REF, GAP, LENGTH],
    },
    Design {
        name: "skyhook-mr",
        what: "skyhook on Spencer's MR damper (dyno set), its 0 V damping c0a and Bouc-Wen gain alpha_a, its field gain alpha_b and c_sky free",
        controller: ControllerKind::Skyhook,
        damper: DamperModel::MrSpencer,
        vars: &[
            ("damper.mr_spencer.c0a_ns_m", 100.0, 1600.0),
            ("damper.mr_spencer.alpha_a_n_m", 0.0, 40000.0),
            ("damper.mr_spencer.alpha_b_n_m_v", 0.0, 40000.0),
            C_SKY,
        ],
    },
];

/// Progress steps of [`run`]: the paper's design, each search and the check.
pub const STUDY_STEPS: u64 = DESIGNS.len() as u64 + 2;

/// One line of the study's table.
#[derive(Debug, Clone)]
pub struct StudyRow {
    /// A short name (file names of its scenario and evaluations).
    pub name: &'static str,
    /// What the design is.
    pub what: &'static str,
    /// The design on the search's grid.
    pub design: Evaluation,
    /// The same design on the check's seeds.
    pub checked: Evaluation,
    /// The decision variables and their bounds (a value at a bound: the bound binds).
    pub vars: Vec<DesignVar>,
    /// The design as a scenario file would hold it (its controller selected).
    pub scenario: Scenario,
}

/// A search of the study.
#[derive(Debug, Clone)]
pub struct StudySearch {
    /// The design's name, as its row's.
    pub name: &'static str,
    /// What was searched.
    pub problem: DesignProblem,
    /// Everything it evaluated.
    pub outcome: Outcome,
}

/// The study: its table and its searches.
#[derive(Debug, Clone)]
pub struct Study {
    /// The settings it ran with.
    pub cfg: StudyConfig,
    /// The paper's seat passive, under its SMC, then each search's best feasible design.
    pub rows: Vec<StudyRow>,
    /// Every search, in the rows' order.
    pub searches: Vec<StudySearch>,
}

/// What the best semi-active design buys: its a_w over the best passive seat's and over the
/// paper's passive seat's, on the search's seeds and on the check's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gain<'a> {
    /// The semi-active row with the lowest a_w on the search's grid.
    pub design: &'a str,
    /// Its a_w over the best passive design's, on the search's seeds.
    pub over_best_passive: f64,
    /// Its a_w over the paper's passive seat's, on the search's seeds.
    pub over_paper_passive: f64,
    /// The same on the check's seeds.
    pub checked_over_best_passive: f64,
    /// The same on the check's seeds.
    pub checked_over_paper_passive: f64,
    /// Its end-stop hits on the check's seeds (none on the search's: it is feasible there).
    pub checked_end_stop_hits: usize,
}

impl Study {
    /// The row named `name`.
    pub fn row(&self, name: &str) -> Option<&StudyRow> {
        self.rows.iter().find(|r| r.name == name)
    }

    /// What the best semi-active design buys; `None` when no semi-active search found a feasible
    /// design or the best passive one is missing.
    pub fn gain(&self) -> Option<Gain<'_>> {
        let (paper, passive) = (self.row("paper-passive")?, self.row("best-passive")?);
        let best = self
            .rows
            .iter()
            .filter(|r| r.design.controller != ControllerKind::Passive)
            .filter(|r| self.searches.iter().any(|s| s.name == r.name))
            .min_by(|a, b| a.design.aw_m_s2.total_cmp(&b.design.aw_m_s2))?;
        let over = |r: &StudyRow, checked: bool| {
            if checked {
                best.checked.aw_m_s2 / r.checked.aw_m_s2
            } else {
                best.design.aw_m_s2 / r.design.aw_m_s2
            }
        };
        Some(Gain {
            design: best.name,
            over_best_passive: over(passive, false),
            over_paper_passive: over(paper, false),
            checked_over_best_passive: over(passive, true),
            checked_over_paper_passive: over(paper, true),
            checked_end_stop_hits: best.checked.end_stop_hits,
        })
    }
}

/// Runs the study on `scenario` (the paper's seat) with `cfg`, on `threads` threads;
/// `progress(label)` after each of the [`STUDY_STEPS`] steps. The same numbers on any thread count.
pub fn run(
    scenario: &Scenario,
    cfg: &StudyConfig,
    threads: usize,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<Study> {
    let ce = [DesignVar { key: CE.0.into(), lo: CE.1, hi: CE.2 }];
    let problem = |s: &Scenario, vars: Vec<DesignVar>, k: ControllerKind, grid: &CompareGrid| {
        DesignProblem::new(s, vars, k, grid, None, Kernel::Auto)
    };
    let mut picked: Vec<(&'static str, &'static str, DesignProblem, Vec<f64>, Evaluation)> = Vec::new();
    let pool = crate::grid::compare::thread_pool(threads)?;
    for (name, what, k) in [
        ("paper-passive", "the paper's seat, field off", ControllerKind::Passive),
        ("paper-smc", "the paper's seat under its sliding-mode controller as printed", ControllerKind::Smc),
    ] {
        let p = problem(scenario, ce.to_vec(), k, &cfg.grid)?;
        let given = p.scenario_values()?;
        let e = pool.install(|| p.evaluate(std::slice::from_ref(&given), 0, (Origin::Scenario, 0), &|| {}));
        picked.push((name, what, p, given, e.into_iter().next().expect("one design")));
    }
    progress("study: the paper's design");
    let mut searches = Vec::with_capacity(DESIGNS.len());
    for d in &DESIGNS {
        let mut s = scenario.clone();
        s.damper.model = d.damper;
        let vars = d.vars.iter().map(|&(key, lo, hi)| DesignVar { key: key.into(), lo, hi }).collect();
        let p = problem(&s, vars, d.controller, &cfg.grid)?;
        let outcome = optimize(&p, cfg.settings, threads, &|| {})?;
        if let Some(best) = outcome.best.map(|i| outcome.evaluations[i].clone()) {
            picked.push((d.name, d.what, p.clone(), best.set.values.clone(), best));
        }
        searches.push(StudySearch { name: d.name, problem: p, outcome });
        progress(&format!("study: {}", d.name));
    }
    let check = cfg.check_grid();
    let mut rows = Vec::with_capacity(picked.len());
    for (name, what, p, values, design) in picked {
        let on_more = p.with_grid(&check)?;
        let checked =
            pool.install(|| on_more.evaluate(std::slice::from_ref(&values), 0, (Origin::Search, 0), &|| {}));
        let scenario = p.design_scenario(&values)?;
        let checked = checked.into_iter().next().expect("one design");
        rows.push(StudyRow { name, what, design, checked, vars: p.vars().to_vec(), scenario });
    }
    progress("study: the designs on more seeds");
    Ok(Study { cfg: cfg.clone(), rows, searches })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::compare::{self, CompareRow};

    fn small() -> StudyConfig {
        let full = StudyConfig::new(50.0);
        StudyConfig {
            grid: CompareGrid { duration_s: 4.0, ..full.grid },
            settings: SearchSettings { particles: 3, generations: 1, seed: 1 },
            check_seeds: 1,
        }
    }

    /// Each row is what `compare` gives on the row's own scenario over the study's grid (so the
    /// MR damper's row too, on the scalar path); checked on the search's own seeds, a design
    /// scores what it scored in the search; the table holds the paper's design and every search.
    #[test]
    fn every_row_is_the_compare_of_its_scenario() {
        let s = Scenario::default();
        let cfg = small();
        let steps = std::sync::atomic::AtomicU64::new(0);
        let study = run(&s, &cfg, 2, &|_| {
            steps.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        })
        .unwrap();
        assert_eq!(steps.into_inner(), STUDY_STEPS);
        assert_eq!(study.searches.len(), DESIGNS.len());
        let names: Vec<&str> = study.rows.iter().map(|r| r.name).collect();
        assert_eq!(names[..2], ["paper-passive", "paper-smc"]);
        assert!(names.contains(&"best-passive") && names.contains(&"skyhook-mr"), "{names:?}");
        for row in &study.rows {
            let sys = row.scenario.system().unwrap();
            let k = row.scenario.control.controller;
            assert_eq!(k, row.design.controller, "{}", row.name);
            let grid = CompareGrid { controllers: vec![k], ..cfg.grid.clone() };
            let rows = compare::run(&sys, &row.scenario.ride, &grid, 1, &|| {}).unwrap();
            let mine: Vec<&CompareRow> = rows.iter().filter(|r| r.controller == k).collect();
            let aw = mine.iter().map(|r| r.aw_m_s2).sum::<f64>() / mine.len() as f64;
            assert_eq!(mine.len(), 4, "{}", row.name);
            assert!(
                (aw - row.design.aw_m_s2).abs() <= 1e-12 * aw,
                "{}: {aw} vs {}",
                row.name,
                row.design.aw_m_s2
            );
            assert_eq!(row.checked.aw_m_s2, row.design.aw_m_s2, "{}", row.name);
        }
        let mr = study.row("skyhook-mr").unwrap();
        assert_eq!(mr.scenario.damper.model, DamperModel::MrSpencer);
        let mut paper = s.clone();
        paper.control.controller = ControllerKind::Smc;
        let smc = &study.row("paper-smc").unwrap().scenario;
        assert_eq!(smc.to_commented_toml(), paper.to_commented_toml());
    }
}
