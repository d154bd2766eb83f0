//! `ridelab reproduce`: every experiment of the paper on the embedded defaults, its data and
//! figures, an audit of the paper's statements, and one self-contained `report.html`.

use crate::common::{progress_bar, OutputArgs, ScenarioArgs};
use anyhow::{Context, Result};
use ridelab::experiments::reproduce::{self, AuditRow, Reproduction};
use serde_json::json;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Redo the whole paper from its models and report where paper and models differ.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Writes into DIR (default results/): one folder per figure (fig2b, fig4, fig6_*, fig7, \
fig8, fig11_*) with CSV data and SVG/PNG plots, audit.json, summary.json and report.html (figures inline, opens \
offline).\n\nExamples:\n  ridelab reproduce\n  ridelab reproduce --quick --out /tmp/r --json"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Shorter runs (fewer frequencies, 5 min durability, 20 s rides) for a first look.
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
    let scenario = args.scenario.load()?;
    let bar = progress_bar(reproduce::STEPS, "reproduce");
    let system = scenario.system()?;
    let (cfg, differs) = scenario.reproduce_plan(args.quick);
    let rep = reproduce::run(&system, &cfg, differs, args.quick, &|label| {
        bar.set_message(label.to_string());
        bar.inc(1);
    })?;
    bar.finish_and_clear();
    let out = OutputArgs { out: Some(args.out.clone()), json: args.json };
    let dir = out.dir()?.context("no output directory")?;
    let figures = write_all(dir, &scenario, &rep)?;
    crate::common::write_file(&dir.join("audit.json"), serde_json::to_string_pretty(&rep.audit)?.as_bytes())?;
    let html = report_html(dir, &scenario, &rep, &figures)?;
    crate::common::write_file(&dir.join("report.html"), html.as_bytes())?;
    let summary = json!({
        "quick": rep.quick,
        "out": dir.display().to_string(),
        "report": dir.join("report.html").display().to_string(),
        "figures": figures.iter().map(|(_, p)| p.display().to_string()).collect::<Vec<_>>(),
        "audit": rep.audit,
        "differs_from_print": rep.differs_from_print,
    });
    out.finish(&summary, || table(&rep, dir))
}

/// Writes every experiment's files; returns (caption, SVG path) of every figure.
fn write_all(
    dir: &Path,
    scenario: &ridelab::scenario::Scenario,
    rep: &Reproduction,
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
        crate::ride_cmd::write_outputs(&d, &scenario.ride, &f.smc, Some(&f.passive))?;
    }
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

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn report_html(
    dir: &Path,
    scenario: &ridelab::scenario::Scenario,
    rep: &Reproduction,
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
         figure{{margin:1em 0}}svg{{max-width:100%;height:auto}}pre{{background:#f7f7f7;padding:1em;overflow:auto;font-size:12px}}</style></head><body>\
         <h1>Choi &amp; Han (2003), redone by ridelab {}</h1>\
         <p>Command: <code>{}</code>{}. All values come from the models with the parameters below; \
         where the paper and the models differ, the table says so.</p>",
        env!("CARGO_PKG_VERSION"),
        escape(&cmd.join(" ")),
        if rep.quick { " (quick: shortened runs)" } else { "" }
    );
    h.push_str("<h2>The paper's statements against the models</h2><table><tr><th>section</th><th>statement</th><th>paper</th><th>model</th><th>verdict</th></tr>");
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
    h.push_str("<h2>Options that differ from the print</h2>");
    if rep.differs_from_print.is_empty() {
        h.push_str("<p>None: every parameter is the paper's (or ridelab's documented default where the paper is silent).</p>");
    } else {
        h.push_str("<ul>");
        for d in &rep.differs_from_print {
            let _ = write!(h, "<li><code>{}</code></li>", escape(d));
        }
        h.push_str("</ul>");
    }
    h.push_str("<h2>Figures</h2>");
    for (caption, path) in figures {
        let svg = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let body = svg.find("<svg").map(|i| &svg[i..]).unwrap_or(&svg);
        let _ = write!(h, "<figure>{body}<figcaption>{}</figcaption></figure>", escape(caption));
    }
    let _ = write!(
        h,
        "<h2>Parameters used</h2><pre>{}</pre><p>Data: CSV files with units in the column names under <code>{}</code>.</p></body></html>",
        escape(&scenario.to_commented_toml()),
        escape(&dir.display().to_string())
    );
    Ok(h)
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
