//! `ridelab reproduce`: every experiment of the paper on the embedded defaults, its data and
//! figures, an audit of the paper's statements, and one self-contained `report.html`.

use crate::common::{OutputArgs, ScenarioArgs};
use crate::html::escape;
use crate::plot::{Figure, Series};
use anyhow::{Context, Result};
use ridelab::experiments::real_seat::{RealSeatRow, VARIANTS};
use ridelab::experiments::reproduce::{AuditRow, Reproduction};
use ridelab::experiments::seat_test::SeatCell;
use ridelab::optimize::study::Study;
use ridelab_app::commands::reproduce::{Reproduce, ReproduceReport};
use serde_json::json;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Redo the whole paper from its models and report where paper and models differ.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Writes into DIR (default results/): one folder per figure (fig2b, fig4, fig6_*, fig7, \
fig8, fig11_*, seat_test, real_seat, study) with CSV data and SVG/PNG plots, audit.json, summary.json and report.html \
(figures inline, opens offline). study/ holds the design study: study_table.csv, a scenario file per design \
(NAME.toml; the compare command in its header gives its a_w), every search's evaluations and the Pareto plot.\n\nExamples:\n  ridelab reproduce\n  ridelab reproduce --quick --out /tmp/r --json"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Shorter runs (fewer frequencies, 5 min durability, 20 s rides, a smaller design study: 10 s
    /// rides, 6 particles × 4 generations, 2 seeds) for a first look.
    #[arg(long)]
    quick: bool,
    /// Print the summary as one JSON object on stdout instead of the table.
    #[arg(long)]
    json: bool,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "results")]
    out: PathBuf,
}

pub fn run(args: Args) -> Result<()> {
    let report = Reproduce { quick: args.quick }.run(&args.scenario.input()?)?;
    let out = OutputArgs { out: Some(args.out.clone()), json: args.json };
    let dir = out.dir()?.context("no output directory")?;
    let summary = files(dir, &report)?;
    let (rep, study) = (&report.reproduction, &report.study);
    out.finish(&summary, || table(rep, dir) + &crate::study_out::table(study))
}

/// Writes every experiment's files, `audit.json` and `report.html` of `report` into `dir`;
/// returns the summary (what `--json` prints).
pub fn files(dir: &Path, report: &ReproduceReport) -> Result<serde_json::Value> {
    let (scenario, rep, study) = (&report.scenario, &report.reproduction, &report.study);
    let figures = write_all(dir, scenario, rep, study)?;
    crate::common::write_file(&dir.join("audit.json"), serde_json::to_string_pretty(&rep.audit)?.as_bytes())?;
    let html = report_html(dir, scenario, rep, study, &figures)?;
    crate::common::write_file(&dir.join("report.html"), html.as_bytes())?;
    Ok(json!({
        "quick": rep.quick,
        "out": dir.display().to_string(),
        "report": dir.join("report.html").display().to_string(),
        "figures": figures.iter().map(|(_, p)| p.display().to_string()).collect::<Vec<_>>(),
        "audit": rep.audit,
        "differs_from_print": rep.differs_from_print,
        "real_seat": rep.real_seat,
        "study": crate::study_out::summary(study),
    }))
}

/// Writes every experiment's files; returns (caption, SVG path) of every figure.
fn write_all(
    dir: &Path,
    scenario: &ridelab::scenario::Scenario,
    rep: &Reproduction,
    study: &Study,
) -> Result<Vec<(String, PathBuf)>> {
    let sub = |name: &str| -> Result<PathBuf> {
        let d = dir.join(name);
        std::fs::create_dir_all(&d).with_context(|| format!("cannot create {}", d.display()))?;
        Ok(d)
    };
    let d = sub("fig2b")?;
    crate::damper_cmd::write(&d, &rep.damper)?;
    let d = sub("fig4")?;
    for id in &rep.identification {
        crate::identify_cmd::write(&d, id, &format!("synthetic {} example, seed 1", id.kind))?;
    }
    for t in &rep.transmissibility {
        let d = sub(&format!("fig6_{}kg", t.driver_mass_kg))?;
        crate::transmissibility_cmd::write(&d, t)?;
    }
    crate::sine_cmd::write(&sub("fig7")?, &rep.sine)?;
    crate::durability_cmd::write(&sub("fig8")?, &rep.durability)?;
    for f in &rep.rides {
        let d = sub(&format!("fig11_{}_{}kg", f.road, f.driver_mass_kg))?;
        crate::ride_cmd::write_outputs(&d, &scenario.ride, &f.smc, Some(&f.passive), None)?;
    }
    write_seat_table(&sub("seat_test")?, &rep.seat_table)?;
    write_real_seat(&sub("real_seat")?, &rep.real_seat)?;
    crate::study_out::write(&sub("study")?, study)?;
    let mut figs = Vec::new();
    for entry in walk(dir)? {
        if entry.extension().is_some_and(|e| e == "svg") {
            let rel = entry.strip_prefix(dir).unwrap_or(&entry).display().to_string();
            figs.push((rel, entry));
        }
    }
    figs.sort();
    Ok(figs)
}

/// The controllers of the seat table, in its order.
fn seat_controllers(cells: &[SeatCell]) -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for c in cells {
        if !names.contains(&c.controller) {
            names.push(c.controller);
        }
    }
    names
}

/// The seat table's rows: (class, mass) with the cells of every controller.
fn seat_rows(cells: &[SeatCell]) -> Vec<(&'static str, f64, Vec<&SeatCell>)> {
    let mut rows: Vec<(&'static str, f64, Vec<&SeatCell>)> = Vec::new();
    for c in cells {
        match rows.last_mut() {
            Some(r) if r.0 == c.class && r.1 == c.driver_mass_kg => r.2.push(c),
            _ => rows.push((c.class, c.driver_mass_kg, vec![c])),
        }
    }
    rows
}

/// `seat_test/seat_table.csv` (one row per class and test person; EM n as `class_number`) and
/// its figure.
fn write_seat_table(dir: &Path, cells: &[SeatCell]) -> Result<()> {
    let names = seat_controllers(cells);
    let rows = seat_rows(cells);
    let number = |class: &str| {
        class.trim_start_matches(|c: char| c.is_ascii_alphabetic()).parse::<f64>().unwrap_or(f64::NAN)
    };
    let mut header = vec!["class_number".to_string(), "driver_mass_kg".into(), "linear_passive_seat".into()];
    header.extend(names.iter().map(|n| format!("{n}_seat")));
    let header_refs: Vec<&str> = header.iter().map(String::as_str).collect();
    crate::common::write_csv(
        &dir.join("seat_table.csv"),
        &header_refs,
        rows.iter().map(|(class, m, cs)| {
            let mut row =
                vec![number(class), *m, cs.first().map_or(f64::NAN, |c| c.seat_value_linear_prediction)];
            row.extend(cs.iter().map(|c| c.seat.seat_value));
            row
        }),
    )?;
    let mut masses: Vec<f64> = rows.iter().map(|r| r.1).collect();
    masses.sort_by(f64::total_cmp);
    masses.dedup();
    let mut fig = Figure::new(
        "SEAT of the paper's seat on the ISO 7096 inputs EM1–EM9",
        "input class EM n",
        "SEAT = a_w(cushion)/a_w(platform)",
    );
    for &m in &masses {
        for (j, name) in names.iter().enumerate() {
            let pts: Vec<(f64, f64)> =
                rows.iter().filter(|r| r.1 == m).map(|r| (number(r.0), r.2[j].seat.seat_value)).collect();
            fig = fig.with(Series::line(format!("{name}, {m} kg"), pts));
        }
    }
    fig.save(dir, "seat_table")
}

/// `real_seat/real_seat.csv` (one row per seat and controller) and its figure.
fn write_real_seat(dir: &Path, rows: &[RealSeatRow]) -> Result<()> {
    let mut csv = String::from(
        "seat,controller,em3_seat_value,em3_vdv_m_s175,em3_dz_m_s2,em3_max_travel_m,em3_max_penetration_m,\
paved_aw_m_s2,paved_vdv_m_s175,paved_max_travel_m,paved_max_penetration_m\n",
    );
    let depth = |e: Option<ridelab::comfort::EndStopMetrics>| e.map_or(f64::NAN, |e| e.max_penetration_m);
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{}",
            r.seat,
            r.controller,
            r.em3.seat_value,
            r.em3.vdv_m_s175,
            r.em3.dz_m_s2,
            r.em3.max_travel_m,
            depth(r.em3.end_stops),
            r.paved_cushion.aw_m_s2,
            r.paved_cushion.vdv_m_s175,
            r.paved_travel.max_abs_m,
            depth(r.paved_travel.end_stops)
        );
    }
    crate::common::write_file(&dir.join("real_seat.csv"), csv.as_bytes())?;
    let seats: Vec<&str> = VARIANTS.iter().map(|v| v.name).collect();
    let mut fig = Figure::new(
        format!("The paper's seat made real: EM3 SEAT of each seat (1–6: {})", seats.join(", ")),
        "seat",
        "SEAT = a_w(cushion)/a_w(platform), EM3",
    );
    for controller in ["passive", "smc"] {
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.controller == controller)
            .map(|r| {
                (
                    seats.iter().position(|s| *s == r.seat).map_or(f64::NAN, |i| i as f64 + 1.0),
                    r.em3.seat_value,
                )
            })
            .collect();
        fig = fig.with(Series::line(controller, pts));
    }
    fig.save(dir, "real_seat")
}

/// The real seat's table as HTML: one row per seat, passive and SMC side by side.
fn real_seat_html(rows: &[RealSeatRow]) -> String {
    let mut h = String::from(
        "<table><tr><th rowspan=\"2\">seat</th><th colspan=\"3\">EM3, passive</th><th colspan=\"3\">EM3, SMC</th>\
<th colspan=\"3\">paved, passive</th><th colspan=\"3\">paved, SMC</th></tr><tr><th>SEAT</th><th>VDV (m/s^1.75)</th>\
<th>D_z (m/s²)</th><th>SEAT</th><th>VDV</th><th>D_z</th><th>a_w (m/s²)</th><th>VDV</th><th>travel (mm)</th><th>a_w</th>\
<th>VDV</th><th>travel (mm)</th></tr>",
    );
    for pair in rows.chunks(2) {
        let _ = write!(h, "<tr><td>{}</td>", escape(pair[0].seat));
        for r in pair {
            let _ = write!(
                h,
                "<td>{:.3}</td><td>{:.3}</td><td>{:.3}</td>",
                r.em3.seat_value, r.em3.vdv_m_s175, r.em3.dz_m_s2
            );
        }
        for r in pair {
            let (c, travel_mm) = (&r.paved_cushion, 1e3 * r.paved_travel.max_abs_m);
            let _ = write!(h, "<td>{:.3}</td><td>{:.3}</td><td>{travel_mm:.1}</td>", c.aw_m_s2, c.vdv_m_s175);
        }
        h.push_str("</tr>");
    }
    let deepest = |f: fn(&RealSeatRow) -> f64| 1e3 * rows.iter().map(f).fold(0.0, f64::max);
    let limit_mm = rows.first().map_or(f64::NAN, |r| 1e3 * r.paved_travel.limit_m);
    let _ = write!(
        h,
        "</table><p>The deepest travel: {:.1} mm on EM3 (the runs), {:.1} mm on the paved road, against end stops \
at {limit_mm:.1} mm: the buffers and the guard act only where the travel reaches them.</p>",
        deepest(|r| r.em3.max_travel_m),
        deepest(|r| r.paved_travel.max_abs_m)
    );
    h
}

/// The seat table as HTML: one row per class and test person, one column per controller, the
/// lowest SEAT of a row in bold.
fn seat_table_html(cells: &[SeatCell]) -> String {
    let names = seat_controllers(cells);
    let mut h = String::from("<table><tr><th>class</th><th>test person (kg)</th><th>linear passive</th>");
    for n in &names {
        let _ = write!(h, "<th>{n}</th>");
    }
    h.push_str("</tr>");
    for (class, m, cs) in seat_rows(cells) {
        let best = cs.iter().map(|c| c.seat.seat_value).fold(f64::INFINITY, f64::min);
        let _ = write!(
            h,
            "<tr><td>{class}</td><td>{m}</td><td>{:.3}</td>",
            cs.first().map_or(f64::NAN, |c| c.seat_value_linear_prediction)
        );
        for c in cs {
            let mark = if c.seat.runs_within_tolerance { "" } else { " †" };
            if c.seat.seat_value == best {
                let _ = write!(h, "<td><b>{:.3}</b>{mark}</td>", c.seat.seat_value);
            } else {
                let _ = write!(h, "<td>{:.3}{mark}</td>", c.seat.seat_value);
            }
        }
        h.push_str("</tr>");
    }
    h.push_str("</table><p>Mean SEAT of the runs (seeds ride.seed, +1, +2); † a run is more than ±5 % from the mean.</p>");
    h
}

fn walk(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir)? {
        let p = e?.path();
        if p.is_dir() {
            out.extend(walk(&p)?);
        } else {
            out.push(p);
        }
    }
    Ok(out)
}

fn report_html(
    dir: &Path,
    scenario: &ridelab::scenario::Scenario,
    rep: &Reproduction,
    study: &Study,
    figures: &[(String, PathBuf)],
) -> Result<String> {
    let mut h = String::new();
    let cmd: Vec<String> = std::env::args().collect();
    let _ = write!(
        h,
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>ridelab reproduce</title><style>\
         body{{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}}\
         table{{border-collapse:collapse;width:100%}}td,th{{border:1px solid #ccc;padding:4px 6px;vertical-align:top;font-size:14px}}\
         .agrees{{background:#e8f5e9}}.differs{{background:#fff3e0}}.info{{background:#f5f5f5}}\
         figure{{margin:1em 0}}svg{{max-width:100%;height:auto}}.caption{{font-style:italic}}\
         pre{{background:#f7f7f7;padding:1em;white-space:pre-wrap;overflow-wrap:anywhere;font-size:12px}}\
         nav li{{margin:2px 0}}</style></head><body>\
         <h1>Choi &amp; Han (2003), redone by ridelab {}</h1>\
         <p>Command: <code>{}</code>{}. All values come from the models with the parameters below; \
         where the paper and the models differ, the table says so.</p>",
        env!("CARGO_PKG_VERSION"),
        escape(&cmd.join(" ")),
        if rep.quick { " (quick: shortened runs)" } else { "" }
    );
    h.push_str(
        "<nav><h2>Contents</h2><ul><li><a href=\"#audit\">The paper's statements against the models</a></li>\
                <li><a href=\"#options\">Options that differ from the print</a></li>",
    );
    for (id, title, _, _) in sections(figures) {
        let _ = write!(h, "<li><a href=\"#{id}\">{}</a></li>", escape(&title));
    }
    h.push_str("<li><a href=\"#parameters\">Parameters used</a></li></ul></nav>");
    h.push_str("<h2 id=\"audit\">The paper's statements against the models</h2><table><tr><th>section</th><th>statement</th><th>paper</th><th>model</th><th>verdict</th></tr>");
    for r in &rep.audit {
        let _ = write!(
            h,
            "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            r.verdict,
            escape(&r.source),
            escape(&r.statement),
            escape(&r.paper),
            escape(&r.model),
            r.verdict
        );
    }
    h.push_str("</table>");
    h.push_str("<h2 id=\"options\">Options that differ from the print</h2>");
    if rep.differs_from_print.is_empty() {
        h.push_str("<p>None: every parameter is the paper's (or ridelab's documented default where the paper is silent).</p>");
    } else {
        h.push_str("<ul>");
        for d in &rep.differs_from_print {
            let _ = write!(h, "<li><code>{}</code></li>", escape(d));
        }
        h.push_str("</ul>");
    }
    for (id, title, caption, figs) in sections(figures) {
        let _ =
            write!(h, "<h2 id=\"{id}\">{}</h2><p class=\"caption\">{}</p>", escape(&title), escape(&caption));
        let csvs = csv_links(dir, &figs);
        if !csvs.is_empty() {
            let _ = write!(h, "<p class=\"data\">Data: {}</p>", csvs.join(", "));
        }
        if id == "seat_test" {
            h.push_str(&seat_table_html(&rep.seat_table));
        }
        if id == "real_seat" {
            h.push_str(&real_seat_html(&rep.real_seat));
        }
        if id == "study" {
            h.push_str(&crate::study_out::html(study));
        }
        for (rel, path) in figs {
            let svg = crate::common::read_own_output(path)?;
            let body = svg.find("<svg").map(|i| &svg[i..]).unwrap_or(&svg);
            let _ = write!(h, "<figure>{body}<figcaption>{}</figcaption></figure>", escape(rel));
        }
    }
    let _ = write!(
        h,
        "<h2 id=\"parameters\">Parameters used</h2><pre>{}</pre><p>Data: CSV files with units in the column names under <code>{}</code>.</p></body></html>",
        escape(&scenario.to_commented_toml()),
        escape(&dir.display().to_string())
    );
    Ok(h)
}

/// The figures of the paper in its order, then anything beyond it: (anchor, heading, caption, figures).
type Section<'a> = (String, String, String, Vec<&'a (String, PathBuf)>);

/// What each folder of `reproduce` shows, in the paper's order.
const FIGURES: &[(&str, &str, &str)] = &[
    ("fig2b", "Fig. 2b: the ER damper", "Force against piston displacement and velocity at 0–5 kV/mm (20 mm, 0.5–3.5 Hz), the peak force against the peak velocity, and the part the field adds, F − F(0 kV/mm), which the totals hide: Eqs. 7–8 with the identified k_e, c_e and the printed geometry."),
    ("fig4", "Fig. 4: identification", "Each model identified from a synthetic measurement made from the paper's parameters with noise (seed 1): the fluid, the spring, the cushion (Eq. 20, X the amplitude) and the damper."),
    ("fig6", "Fig. 6: transmissibility", "Stepped-sine |q2/q0| and |q̈2/q̈0| of the seat, passive and with the sliding-mode controller, for the nominal driver and the nominal + 15 kg, with the passive seat's analytic curve."),
    ("fig7", "Fig. 7: response at resonance", "The driver's displacement and acceleration and the field, uncontrolled against the sliding-mode controller, on a 1.6 Hz ±20 mm platform sine; q0 is the platform."),
    ("fig8", "Fig. 8: durability", "30 min at 1.6 Hz ±20 mm while the fluid warms (lumped thermal model, documented estimates): the q2 amplitude per cycle and the fluid's temperature."),
    ("fig11", "Fig. 11: the truck ride", "Cushion acceleration PSD on the paper's asphalt and paved roads, passive and with the sliding-mode controller, against the withdrawn ISO 2631 FDP 1 h boundary (commonly quoted values)."),
    ("seat_test", "Beyond the paper: the seat by the standards' test", "SEAT (ISO 10326-1, Wk) of the paper's seat on the platform inputs EM1–EM9 of EN ISO 7096 (HVLab's class definitions; EM7's G0 misses its own r.m.s. target by 4.7 %, the signal follows the target), for the standards' light and heavy test persons, passive and with every controller, beside the linear passive seat's prediction from the PSD. The standards' acceptance values are not public here."),
    ("real_seat", "Beyond the paper: a real seat", "The paper's seat is an ideal one. Here it gains, one at a time and then together, what real seats are dominated by: Hunt–Crossley end stops at ride.travel_limit_m ([seat.end_stops]' defaults), 60 N of linkage friction (tanh over 0.01 m/s), an air spring of A = 0.005 m² with the paper's k_s as its small-amplitude stiffness for the nominal driver (V0 = n·p_s·A²/k_s, so the linear analyses and the controller's model are unchanged), and all three with the end-stop guard of 10 mm (Wu & Griffin 1997). Each on the EM3 seat test (SEAT, VDV and ISO 2631-5 D_z of the cushion, the nominal driver, the runs' mean) and on the paved road (a_w, VDV), passive and under the sliding-mode controller. Stated choices, not a calibration."),
    ("study", "Beyond the paper: what damper and control design buy", "The question the paper leaves open. On both of its roads and both driver masses, with the same random roads for every candidate: the paper's seat passive and under its SMC; the best passive damping c_e for the same seat; the best skyhook and clipped-optimal LQR designs with the paper's ER geometry, and with the electrode gap and length free (F_ER through Eq. 8); skyhook on Spencer's MR damper. Each found by a particle swarm, then ridden on more seeds than it was searched on. The plot: each search's Pareto front of a_w against travel, each design marked."),
];

fn sections(figures: &[(String, PathBuf)]) -> Vec<Section<'_>> {
    let folder = |rel: &str| rel.split('/').next().unwrap_or("").to_string();
    let mut out: Vec<Section<'_>> = Vec::new();
    for (prefix, title, caption) in FIGURES {
        let mut groups: Vec<String> = figures
            .iter()
            .map(|(r, _)| folder(r))
            .filter(|f| f == prefix || f.starts_with(&format!("{prefix}_")))
            .collect();
        groups.dedup();
        for g in groups {
            let figs: Vec<&(String, PathBuf)> = figures.iter().filter(|(r, _)| folder(r) == g).collect();
            let detail = g
                .strip_prefix(prefix)
                .unwrap_or("")
                .trim_start_matches('_')
                .replace('_', ", ")
                .replace("kg", " kg");
            let heading = if detail.is_empty() { title.to_string() } else { format!("{title} ({detail})") };
            out.push((g.clone(), heading, caption.to_string(), figs));
        }
    }
    let known: Vec<String> = out.iter().map(|s| s.0.clone()).collect();
    let rest: Vec<&(String, PathBuf)> = figures.iter().filter(|(r, _)| !known.contains(&folder(r))).collect();
    if !rest.is_empty() {
        out.push(("beyond".into(), "Beyond the paper".into(), "What the paper does not show.".into(), rest));
    }
    out
}

/// Links to the CSV files beside a section's figures, relative to the report.
fn csv_links(dir: &Path, figs: &[&(String, PathBuf)]) -> Vec<String> {
    let mut out = Vec::new();
    let mut seen = Vec::new();
    for (_, path) in figs {
        let Some(folder) = path.parent() else { continue };
        if seen.contains(&folder.to_path_buf()) {
            continue;
        }
        seen.push(folder.to_path_buf());
        let Ok(entries) = std::fs::read_dir(folder) else { continue };
        let mut files: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "csv"))
            .collect();
        files.sort();
        for f in files {
            let rel = f.strip_prefix(dir).unwrap_or(&f).display().to_string();
            out.push(format!("<a href=\"{0}\">{0}</a>", escape(&rel)));
        }
    }
    out
}

fn table(rep: &Reproduction, dir: &Path) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "The paper against the models{}:", if rep.quick { " (quick)" } else { "" });
    for AuditRow { source, statement, paper, model, verdict } in &rep.audit {
        let _ = writeln!(
            o,
            "[{verdict:>7}] {source}: {statement}\n           paper: {paper}\n           model: {model}"
        );
    }
    if !rep.differs_from_print.is_empty() {
        let _ = writeln!(o, "options that differ from the print: {}", rep.differs_from_print.join("; "));
    }
    let _ = writeln!(o, "report: {}", dir.join("report.html").display());
    o
}
