//! `ridelab occupant`: an occupant model alone on a rigid seat, its apparent mass and
//! seat-to-head transmissibility.

use crate::common::{write_csv, ModelArgs, OutputArgs, ScenarioArgs};
use crate::plot::{Figure, Series};
use anyhow::Result;
use ridelab::experiments::occupant::{self, OccupantResult};
use ridelab::occupant::OccupantModel;
use ridelab_app::commands::occupant::Occupant;
use std::fmt::Write;
use std::path::PathBuf;

/// An occupant alone on a rigid seat: apparent mass (modulus and phase) and seat-to-head
/// transmissibility over 0.2-20 Hz.
#[derive(clap::Args, Debug)]
#[command(after_help = "The four-DOF models (wan-schimmels, boileau-rakheja) carry values as commonly \
reproduced in reviews, not checked against the original papers: the output says \"unverified\": true.\n\
Masses: the model's own published masses unless --mass scales the model to a total (masses, stiffnesses and \
dampings by one factor, which keeps its frequencies); the rigid and Fairley-Griffin models have no mass of their \
own and take seat.driver_mass_kg.\n\n\
Examples:\n  ridelab occupant --model fairley-griffin --json\n  \
ridelab occupant --model wan-schimmels --out results/occupant\n  \
ridelab occupant --model custom --config my-occupant.toml --mass 75")]
pub struct Args {
    /// Scenario file (TOML); `[seat.custom_occupant]` and `[seat.fairley_griffin]` are read from it.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Set any key of `ridelab config` (repeatable), after --config and before --model.
    #[arg(long = "set", value_name = "KEY=VALUE", value_parser = crate::common::parse_set)]
    set: Vec<(String, String)>,
    /// The occupant: rigid, fairley-griffin, wan-schimmels, boileau-rakheja or custom
    /// (default: seat.occupant of the scenario).
    #[arg(long, value_name = "NAME", value_parser = model)]
    model: Option<OccupantModel>,
    /// Scale the model to this total mass, kg.
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    mass: Option<f64>,
    /// Frequencies of the response, log-spaced over 0.2-20 Hz.
    #[arg(long, default_value_t = 200)]
    points: usize,
    #[command(flatten)]
    output: OutputArgs,
}

fn model(s: &str) -> Result<OccupantModel, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

pub fn run(args: Args) -> Result<()> {
    let scenario_args = ScenarioArgs {
        models: ModelArgs { config: args.config.clone(), ..Default::default() },
        set: args.set.clone(),
    };
    let report = Occupant { model: args.model, mass_kg: args.mass, points: args.points }
        .run(&scenario_args.input()?)?;
    if let Some(dir) = args.output.dir()? {
        write(dir, &report.result)?;
    }
    args.output.finish(&report, || table(&report.result, report.mass_source))
}

fn write(dir: &std::path::Path, r: &OccupantResult) -> Result<()> {
    write_csv(
        &dir.join("occupant_response.csv"),
        &["freq_hz", "apparent_mass_kg", "apparent_mass_phase_deg", "stht", "stht_phase_deg"],
        r.points.iter().map(|p| {
            vec![p.freq_hz, p.apparent_mass_kg, p.apparent_mass_phase_deg, p.stht, p.stht_phase_deg]
        }),
    )?;
    let tag = if r.unverified { " (unverified values)" } else { "" };
    let pts = |y: fn(&occupant::OccupantPoint) -> f64| {
        r.points.iter().map(|p| (p.freq_hz, y(p))).collect::<Vec<_>>()
    };
    Figure::new(
        format!("Apparent mass on a rigid seat: {}{tag}", r.model),
        "frequency (Hz)",
        "|apparent mass| (kg)",
    )
    .log_x()
    .with(Series::line(r.model.clone(), pts(|p| p.apparent_mass_kg)))
    .save(dir, "occupant_apparent_mass")?;
    Figure::new(format!("Apparent mass phase: {}{tag}", r.model), "frequency (Hz)", "phase (degrees)")
        .log_x()
        .with(Series::line(r.model.clone(), pts(|p| p.apparent_mass_phase_deg)))
        .save(dir, "occupant_apparent_mass_phase")?;
    if r.stht_peak.is_some() {
        Figure::new(format!("Seat-to-head transmissibility: {}{tag}", r.model), "frequency (Hz)", "|STHT|")
            .log_x()
            .with(Series::line(r.model.clone(), pts(|p| p.stht)))
            .save(dir, "occupant_stht")?;
    }
    Ok(())
}

fn table(r: &OccupantResult, source: &str) -> String {
    let mut o = String::new();
    let tag = if r.unverified { ", values UNVERIFIED against the original paper" } else { "" };
    let _ = writeln!(o, "occupant {} on a rigid seat ({source} mass{tag})", r.model);
    let _ = writeln!(o, "  mass {:.2} kg, moving {:.2} kg", r.mass_kg, r.moving_mass_kg);
    let _ = writeln!(
        o,
        "  apparent mass: {:.2} kg at 0.5 Hz, peak {:.2} kg at {:.2} Hz",
        r.apparent_mass_0p5hz_kg, r.apparent_mass_peak_kg, r.apparent_mass_peak_hz
    );
    match (r.stht_peak, r.stht_peak_hz) {
        (Some(p), Some(f)) => {
            let _ = writeln!(o, "  seat-to-head transmissibility: peak {p:.3} at {f:.2} Hz");
        }
        _ => {
            let _ = writeln!(o, "  no head in this model");
        }
    }
    o
}
