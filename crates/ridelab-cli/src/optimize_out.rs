//! The files of `optimize` (and of the design study in `reproduce`): every evaluation and the
//! front as CSV and Parquet, the best design as a scenario file, the Pareto plot.

use crate::plot::{Figure, Series};
use crate::table_out::{csv, Column};
use anyhow::Result;
use ridelab::grid::compare::CompareGrid;
use ridelab::optimize::Evaluation;
use ridelab::scenario::Scenario;
use ridelab_app::commands::optimize::{OptimizeReport, Row, Searched};
use std::path::Path;

/// Writes the best feasible design of `report` to `path` as a scenario file and records it in
/// the report.
pub fn emit_toml(path: &Path, report: &mut OptimizeReport) -> Result<()> {
    let (s, e) =
        report.best().ok_or_else(|| anyhow::anyhow!("--emit-toml: no design met every constraint"))?;
    crate::common::write_file(path, best_toml(s, e, &report.grid)?.as_bytes())?;
    report.emitted_toml = Some(path.to_path_buf());
    Ok(())
}

/// Writes every evaluation of `report` to `path` as Parquet, the search in the file's metadata.
pub fn parquet(path: &Path, report: &OptimizeReport) -> Result<()> {
    // As the summary's `search` (a JSON map: its keys sorted).
    let search = serde_json::to_value(report.search)?.to_string();
    crate::table_out::write_table(
        path,
        evaluation_columns(&report.keys(), report.rows()),
        ("ridelab.optimize", search),
    )
}

/// The best design as a commented scenario: its values set, its controller selected, and the ride
/// of a one-cell grid.
fn best_toml(s: &Searched, e: &Evaluation, grid: &CompareGrid) -> Result<String> {
    let best = s.problem.design_scenario(&e.set.values)?;
    let how = if grid.cell_count() == 1 {
        "The ride is the grid's one cell: `ridelab ride --config FILE` gives that a_w."
    } else {
        "`ridelab compare --config FILE` with the optimize grid's options gives that mean."
    };
    Ok(design_toml("ridelab optimize: the best feasible design", &best, e, how))
}

/// A design's scenario as a commented file: `title`, the design's controller, a_w, travel and
/// decision variables, then `how` to reproduce its a_w.
pub fn design_toml(title: &str, scenario: &Scenario, e: &Evaluation, how: &str) -> String {
    let set: Vec<String> = e.set.keys.iter().zip(&e.set.values).map(|(k, v)| format!("{k} = {v}")).collect();
    let head = format!(
        "# {title}, controller {}, a_w {} m/s² (mean over the grid), travel r.m.s. {} m.\n\
         # Decision variables: {}.\n# {how}\n",
        e.controller,
        e.aw_m_s2,
        e.travel_rms_m,
        set.join(", ")
    );
    head + &scenario.to_commented_toml()
}

/// Evaluations as columns: controller, order, origin, generation, the keys' values, the means.
pub fn evaluation_columns<'a>(keys: &[String], rows: impl Iterator<Item = Row<'a>>) -> Vec<(String, Column)> {
    let rows: Vec<Row> = rows.collect();
    let f64s = |f: &dyn Fn(&Row) -> f64| Column::F64(rows.iter().map(f).collect());
    let u64s = |f: &dyn Fn(&Row) -> u64| Column::U64(rows.iter().map(f).collect());
    let text = |f: &dyn Fn(&Row) -> String| Column::Text(rows.iter().map(f).collect());
    let origin = |r: &Row| {
        let name = serde_json::to_value(r.evaluation.origin).ok();
        name.and_then(|v| v.as_str().map(String::from)).unwrap_or_default()
    };
    let mut columns = vec![
        ("controller".to_string(), text(&|r| r.evaluation.controller.to_string())),
        ("evaluation".into(), u64s(&|r| r.evaluation.evaluation as u64)),
        ("origin".into(), text(&origin)),
        ("generation".into(), u64s(&|r| r.evaluation.generation as u64)),
    ];
    for (i, k) in keys.iter().enumerate() {
        columns.push((k.clone(), f64s(&|r| r.evaluation.set.values[i])));
    }
    columns.extend([
        ("aw_m_s2".to_string(), f64s(&|r| r.evaluation.aw_m_s2)),
        ("travel_rms_m".into(), f64s(&|r| r.evaluation.travel_rms_m)),
        ("end_stop_hits".into(), u64s(&|r| r.evaluation.end_stop_hits as u64)),
        ("aw_rel_passive".into(), f64s(&|r| r.evaluation.aw_rel_passive)),
        ("feasible".into(), Column::Bool(rows.iter().map(|r| r.evaluation.feasible).collect())),
        ("objective".into(), f64s(&|r| r.evaluation.objective)),
        ("error".into(), text(&|r| r.evaluation.error.clone().unwrap_or_default())),
        ("search".into(), u64s(&|r| r.search as u64)),
        ("travel_limit_m".into(), f64s(&|r| r.travel_limit_m.unwrap_or(f64::NAN))),
    ]);
    columns
}

/// The evaluations, the front and the Pareto plot into `dir`.
pub fn write(dir: &Path, report: &OptimizeReport) -> Result<()> {
    let (keys, searched) = (report.keys(), &report.searched);
    let all = report.rows();
    crate::common::write_file(
        &dir.join("optimize_evaluations.csv"),
        csv(&evaluation_columns(&keys, all)).as_bytes(),
    )?;
    let front = searched.iter().flat_map(Searched::front);
    crate::common::write_file(
        &dir.join("optimize_front.csv"),
        csv(&evaluation_columns(&keys, front)).as_bytes(),
    )?;
    let mut fig = Figure::new(
        "Designs evaluated: cushion a_w against suspension travel",
        "travel r.m.s. (mm)",
        "a_w, Wk (m/s²), mean over the grid",
    );
    let at = |e: &Evaluation| (e.travel_rms_m * 1e3, e.aw_m_s2);
    for s in searched {
        let name = s.problem.controller();
        let feasible: Vec<(f64, f64)> =
            s.rows().map(|r| r.evaluation).filter(|e| e.feasible).map(at).collect();
        let mut front: Vec<(f64, f64)> = s.search.front.iter().map(|(_, e)| at(e)).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        fig = fig
            .with(Series::markers(format!("{name}, feasible designs"), feasible))
            .with(Series::line(format!("{name}, Pareto front"), front))
            .with(Series::markers(
                format!("{name}, the scenario's design"),
                vec![at(&s.search.main.evaluations[0])],
            ));
    }
    if let Some(s) = searched.first() {
        let p = &s.search.main.passive_scenario;
        fig = fig.with(Series::markers("passive, the scenario's design", vec![at(p)]));
    }
    fig.save(dir, "optimize_front")
}
