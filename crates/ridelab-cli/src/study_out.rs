//! The design study's files in `reproduce`'s `study/`: the table as CSV, each design as a scenario
//! file that `ridelab compare` reproduces, each search's evaluations, the Pareto plot; and the
//! study as the report's table and the summary's JSON.

use crate::optimize_out::{design_toml, evaluation_columns};
use crate::plot::{Figure, Series};
use crate::table_out::{csv, Column};
use anyhow::Result;
use ridelab::optimize::study::{Study, StudyRow};
use ridelab::optimize::Evaluation;
use ridelab_app::commands::optimize::Row;
use serde_json::json;
use std::fmt::Write;
use std::path::Path;

/// The `compare` command that gives a row's mean a_w from its scenario file over the study's grid.
fn compare_command(study: &Study, row: &StudyRow) -> String {
    let g = &study.cfg.grid;
    let masses: Vec<String> = g.driver_masses_kg.iter().map(f64::to_string).collect();
    format!(
        "ridelab compare --config study/{}.toml --controllers {} --roads {} --driver-masses {} --seeds {} --duration {}",
        row.name,
        row.design.controller,
        g.roads.join(","),
        masses.join(","),
        g.seeds,
        g.duration_s
    )
}

/// A row's decision variables, `KEY=VALUE; …`, each at a bound marked so (the bound binds).
fn values(r: &StudyRow) -> String {
    let set: Vec<String> = r
        .vars
        .iter()
        .zip(&r.design.set.values)
        .map(|(var, &v)| {
            let at_bound = [var.lo, var.hi].iter().any(|b| (v - b).abs() <= 1e-9 * b.abs().max(1e-12));
            format!("{}={v:.6}{}", var.key, if at_bound { " (at bound)" } else { "" })
        })
        .collect();
    set.join("; ")
}

/// Writes `study/`: study_table.csv, NAME.toml per row, NAME_evaluations.csv per search and
/// study_front.svg/png.
pub fn write(dir: &Path, study: &Study) -> Result<()> {
    for row in &study.rows {
        let how = format!(
            "`{}` gives that mean over its rows; --seeds {} the check's.",
            compare_command(study, row),
            study.cfg.check_seeds
        );
        let title = format!("ridelab reproduce, design study: {}", row.what);
        let text = design_toml(&title, &row.scenario, &row.design, &how);
        crate::common::write_file(&dir.join(format!("{}.toml", row.name)), text.as_bytes())?;
    }
    let rows = &study.rows;
    let f64s = |f: &dyn Fn(&StudyRow) -> f64| Column::F64(rows.iter().map(f).collect());
    let u64s = |f: &dyn Fn(&StudyRow) -> u64| Column::U64(rows.iter().map(f).collect());
    let text = |f: &dyn Fn(&StudyRow) -> String| Column::Text(rows.iter().map(f).collect());
    let paper = study.row("paper-passive").map_or(f64::NAN, |r| r.design.aw_m_s2);
    let passive = study.row("best-passive").map_or(f64::NAN, |r| r.design.aw_m_s2);
    let columns = vec![
        ("design".to_string(), text(&|r| r.name.to_string())),
        ("controller".into(), text(&|r| r.design.controller.to_string())),
        ("values".into(), text(&|r| values(r))),
        ("aw_m_s2".into(), f64s(&|r| r.design.aw_m_s2)),
        ("travel_rms_m".into(), f64s(&|r| r.design.travel_rms_m)),
        ("end_stop_hits".into(), u64s(&|r| r.design.end_stop_hits as u64)),
        ("aw_rel_paper_passive".into(), f64s(&|r| r.design.aw_m_s2 / paper)),
        ("aw_rel_best_passive".into(), f64s(&|r| r.design.aw_m_s2 / passive)),
        ("checked_aw_m_s2".into(), f64s(&|r| r.checked.aw_m_s2)),
        ("checked_travel_rms_m".into(), f64s(&|r| r.checked.travel_rms_m)),
        ("checked_end_stop_hits".into(), u64s(&|r| r.checked.end_stop_hits as u64)),
    ];
    crate::common::write_file(&dir.join("study_table.csv"), csv(&columns).as_bytes())?;
    for s in &study.searches {
        let keys: Vec<String> = s.problem.vars().iter().map(|v| v.key.clone()).collect();
        let all = s.outcome.evaluations.iter().map(|evaluation| Row {
            evaluation,
            search: 0,
            travel_limit_m: None,
        });
        let columns = evaluation_columns(&keys, all);
        crate::common::write_file(
            &dir.join(format!("{}_evaluations.csv", s.name)),
            csv(&columns).as_bytes(),
        )?;
    }
    front_plot(dir, study)
}

fn front_plot(dir: &Path, study: &Study) -> Result<()> {
    let mut fig = Figure::new(
        "Design study: cushion a_w against suspension travel (Pareto fronts of each search)",
        "travel r.m.s. (mm)",
        "a_w, Wk (m/s²), mean over roads and masses",
    );
    let at = |e: &Evaluation| (e.travel_rms_m * 1e3, e.aw_m_s2);
    for s in &study.searches {
        let mut front: Vec<(f64, f64)> =
            s.outcome.front.iter().map(|&i| at(&s.outcome.evaluations[i])).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        fig = fig.with(Series::line(format!("{}, front", s.name), front));
    }
    for row in &study.rows {
        fig = fig.with(Series::markers(row.name, vec![at(&row.design)]));
    }
    fig.save(dir, "study_front")
}

/// The report's table and its verdict.
pub fn html(study: &Study) -> String {
    let esc = crate::html::escape;
    let g = &study.cfg;
    let mut h = format!(
        "<p>Grid: roads {}, driver masses {} kg, road seeds 1 to {}, {} s rides; a particle swarm of {} particles \
         for {} generations after the first per design (search seed {}); then each design on road seeds 1 to {}. \
         The damper's parameters are in {} mode (identified: c_e is its own variable; design: c_e follows \
         from the geometry by Eqs. 2–6, and searching it changes nothing). Each design's scenario is \
         <code>study/NAME.toml</code>; the command in its header gives its a_w.</p>",
        esc(&g.grid.roads.join(", ")),
        g.grid.driver_masses_kg.iter().map(f64::to_string).collect::<Vec<_>>().join(", "),
        g.grid.seeds,
        g.grid.duration_s,
        g.settings.particles,
        g.settings.generations,
        g.settings.seed,
        g.check_seeds,
        study.rows.first().map_or("", |r| r.scenario.damper.parameter_mode.name())
    );
    if let Some(gain) = study.gain() {
        let _ = write!(
            h,
            "<p><b>What control buys.</b> The best semi-active design ({}) gives {:.3}× the a_w of the best passive \
             seat and {:.3}× the paper's passive seat on the searched seed; on road seeds 1 to {} {:.3}× and {:.3}×, with {} \
             end-stop hits.</p>",
            esc(gain.design),
            gain.over_best_passive,
            gain.over_paper_passive,
            g.check_seeds,
            gain.checked_over_best_passive,
            gain.checked_over_paper_passive,
            gain.checked_end_stop_hits
        );
    }
    h.push_str(
        "<table><tr><th>design</th><th>controller</th><th>values</th><th>a_w (m/s²)</th><th>travel r.m.s. (mm)</th>\
         <th>end-stop hits</th><th>a_w, more seeds (m/s²)</th><th>travel, more seeds (mm)</th><th>hits, more seeds</th></tr>",
    );
    for r in &study.rows {
        let _ = write!(
            h,
            "<tr><td title=\"{}\">{}</td><td>{}</td><td>{}</td><td>{:.4}</td><td>{:.2}</td><td>{}</td><td>{:.4}</td><td>{:.2}</td><td>{}</td></tr>",
            esc(r.what),
            esc(r.name),
            r.design.controller,
            esc(&values(r)),
            r.design.aw_m_s2,
            r.design.travel_rms_m * 1e3,
            r.design.end_stop_hits,
            r.checked.aw_m_s2,
            r.checked.travel_rms_m * 1e3,
            r.checked.end_stop_hits
        );
    }
    h.push_str("</table>");
    h
}

/// The study in `reproduce`'s summary.
pub fn summary(study: &Study) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = study
        .rows
        .iter()
        .map(|r| {
            json!({
                "design": r.name,
                "what": r.what,
                "searched": r.design,
                "checked": r.checked,
                "toml": format!("study/{}.toml", r.name),
                "reproduce": compare_command(study, r),
            })
        })
        .collect();
    json!({
        "roads": study.cfg.grid.roads,
        "driver_masses_kg": study.cfg.grid.driver_masses_kg,
        "seeds": study.cfg.grid.seeds,
        "duration_s": study.cfg.grid.duration_s,
        "search": study.cfg.settings,
        "check_seeds": study.cfg.check_seeds,
        "rows": rows,
        "gain": study.gain(),
    })
}

/// The study's lines of `reproduce`'s table.
pub fn table(study: &Study) -> String {
    let mut o =
        String::from("Design study (a_w mean over roads and masses; on more seeds after the arrow):\n");
    for r in &study.rows {
        let _ = writeln!(
            o,
            "  {:<24} {:>13} a_w {:.4} -> {:.4} m/s², travel {:.2} -> {:.2} mm, hits {} -> {}",
            r.name,
            r.design.controller.to_string(),
            r.design.aw_m_s2,
            r.checked.aw_m_s2,
            r.design.travel_rms_m * 1e3,
            r.checked.travel_rms_m * 1e3,
            r.design.end_stop_hits,
            r.checked.end_stop_hits
        );
    }
    if let Some(g) = study.gain() {
        let _ = writeln!(
            o,
            "  what control buys: {} at {:.3}× the best passive seat's a_w ({:.3}× on more seeds), {:.3}× the paper's passive",
            g.design, g.over_best_passive, g.checked_over_best_passive, g.over_paper_passive
        );
    }
    o
}
