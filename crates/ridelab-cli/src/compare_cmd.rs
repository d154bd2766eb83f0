//! `ridelab compare`: a grid of rides over controllers, roads, speeds, masses and seeds.

use crate::common::{list, number, progress_bar, OutputArgs, ScenarioArgs};
use crate::plot::BarChart;
use anyhow::Result;
use ridelab::control::ControllerKind;
use ridelab::experiments::compare::{self, CompareGrid, CompareRow, CompareSummary};
use std::fmt::Write;

/// Compare controllers over a grid of roads, speeds, driver masses and seeds, in parallel.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Each cell is one ride; every metric is also given relative to passive on the same road, \
speed, mass and seed. Runs on all cores; only the metrics of each ride are kept.\n\n\
Examples:\n  ridelab compare\n  ridelab compare --controllers passive,skyhook,smc --roads asphalt,paved,iso8608:C \
--speeds 10,20 --driver-masses 50,65,80 --seeds 3 --duration 60 --out results/compare"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Controllers, comma-separated.
    #[arg(long, default_value = "passive,constant,skyhook,skyhook-onoff,groundhook,hybrid,smc")]
    controllers: String,
    /// Roads, comma-separated (as `ride --road`).
    #[arg(long, default_value = "asphalt,paved")]
    roads: String,
    /// Speeds, m/s, comma-separated; 0 = each preset's own speed.
    #[arg(long, default_value = "0")]
    speeds: String,
    /// Driver masses, kg, comma-separated (the controllers keep the nominal mass).
    #[arg(long, default_value = "50,65")]
    driver_masses: String,
    /// Seeds per cell: 1..=N.
    #[arg(long, default_value_t = 2)]
    seeds: u64,
    /// Evaluated time of each ride, s.
    #[arg(long, default_value_t = 60.0, allow_hyphen_values = true)]
    duration: f64,
    /// Threads (0 = all cores).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let scenario = args.scenario.load()?;
    let grid = CompareGrid {
        controllers: list(&args.controllers, "controllers", |x| {
            x.parse::<ControllerKind>().map_err(Into::into)
        })?,
        roads: list(&args.roads, "roads", |x| Ok(x.to_string()))?,
        speeds_m_s: list(&args.speeds, "speeds", number)?,
        driver_masses_kg: list(&args.driver_masses, "driver-masses", number)?,
        seeds: args.seeds,
        duration_s: args.duration,
    };
    let system = crate::common::built(&scenario)?;
    grid.validate(&system, &scenario.ride)?;
    let bar = progress_bar(grid.rides() as u64, "rides");
    let rows = compare::run(&system, &scenario.ride, &grid, args.threads, &|| bar.inc(1))?;
    bar.finish_and_clear();
    if let Some(dir) = args.output.dir()? {
        write(dir, &rows)?;
    }
    let summary = compare::summarize(&rows);
    let out = serde_json::json!({ "rows": rows, "summary": summary });
    args.output.finish(&out, || table(&rows) + &summary_table(&summary))
}

/// Writes `compare.csv` and the grouped bar plot of mean a_w per road and controller.
pub fn write(dir: &std::path::Path, rows: &[CompareRow]) -> Result<()> {
    let header = [
        "controller",
        "road",
        "speed_m_s",
        "driver_mass_kg",
        "seed",
        "aw_m_s2",
        "vdv_m_s175",
        "rms_m_s2",
        "travel_rms_m",
        "end_stop_hits",
        "command_mean",
        "aw_rel_passive",
        "vdv_rel_passive",
        "rms_rel_passive",
        "travel_rel_passive",
    ];
    let roads = unique(rows.iter().map(|r| r.road.clone()));
    let ctls = unique(rows.iter().map(|r| r.controller.to_string()));
    let mut text = String::from("controller,road,");
    let command = rows.first().map_or("field_mean_kv_mm".to_string(), |r| r.command_mean.key());
    text.push_str(&header[2..].join(",").replace("command_mean", &command));
    text.push('\n');
    for r in rows {
        let _ = writeln!(
            text,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.controller,
            r.road,
            r.speed_m_s,
            r.driver_mass_kg,
            r.seed,
            r.aw_m_s2,
            r.vdv_m_s175,
            r.rms_m_s2,
            r.travel_rms_m,
            r.end_stop_hits,
            r.command_mean.value,
            r.aw_rel_passive,
            r.vdv_rel_passive,
            r.rms_rel_passive,
            r.travel_rel_passive
        );
    }
    crate::common::write_file(&dir.join("compare.csv"), text.as_bytes())?;
    let series = ctls
        .iter()
        .map(|c| {
            let means = roads
                .iter()
                .map(|road| {
                    let v: Vec<f64> = rows
                        .iter()
                        .filter(|r| &r.road == road && &r.controller.to_string() == c)
                        .map(|r| r.aw_m_s2)
                        .collect();
                    v.iter().sum::<f64>() / v.len().max(1) as f64
                })
                .collect();
            (c.clone(), means)
        })
        .collect();
    BarChart {
        title: "Cushion a_w (Wk) by road and controller, mean over the grid".into(),
        y_label: "a_w (m/s²)".into(),
        categories: roads,
        series,
    }
    .save(dir, "compare_aw")
}

fn unique(it: impl Iterator<Item = String>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for x in it {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

fn summary_table(summary: &[CompareSummary]) -> String {
    let mut o = String::from("\nover seeds and driver masses (mean ± sd, min–max):\n");
    for s in summary {
        let _ = writeln!(
            o,
            "{:>14} {:>12} {:>6.1} m/s  a_w {:.4} ± {:.4} ({:.4}–{:.4}) m/s²  a_w/passive {:.3} ± {:.3} ({:.3}–{:.3})  {} rides",
            s.controller.to_string(),
            s.road,
            s.speed_m_s,
            s.aw_m_s2.mean,
            s.aw_m_s2.sd,
            s.aw_m_s2.min,
            s.aw_m_s2.max,
            s.aw_rel_passive.mean,
            s.aw_rel_passive.sd,
            s.aw_rel_passive.min,
            s.aw_rel_passive.max,
            s.rides
        );
    }
    o
}

fn table(rows: &[CompareRow]) -> String {
    let mut sorted: Vec<&CompareRow> = rows.iter().collect();
    sorted.sort_by(|a, b| a.road.cmp(&b.road).then(a.aw_m_s2.total_cmp(&b.aw_m_s2)));
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{:>14} {:>12} {:>7} {:>7} {:>5} {:>9} {:>8} {:>9} {:>8} {:>10} {:>5} {:>7}",
        "controller",
        "road",
        "V m/s",
        "m2 kg",
        "seed",
        "a_w",
        "a_w/pas",
        "VDV",
        "VDV/pas",
        "travel m",
        "hits",
        "command"
    );
    for r in sorted {
        let _ = writeln!(
            o,
            "{:>14} {:>12} {:>7.1} {:>7.1} {:>5} {:>9.4} {:>8.3} {:>9.4} {:>8.3} {:>10.5} {:>5} {:>7.3}",
            r.controller.to_string(),
            r.road,
            r.speed_m_s,
            r.driver_mass_kg,
            r.seed,
            r.aw_m_s2,
            r.aw_rel_passive,
            r.vdv_m_s175,
            r.vdv_rel_passive,
            r.travel_rms_m,
            r.end_stop_hits,
            r.command_mean.value
        );
    }
    let command = rows.first().map_or("field_mean_kv_mm".to_string(), |r| r.command_mean.key());
    let _ =
        writeln!(o, "units: a_w and r.m.s. m/s², VDV m/s^1.75; command: {command}; sorted by road, then a_w");
    o
}
