//! `ridelab transmissibility`: the stepped-sine test of Fig. 6.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs};
use crate::plot::{points, Figure, Series};
use anyhow::Result;
use ridelab::experiments::transmissibility::{Curve, TransmissibilityResult};
use ridelab_app::commands::transmissibility::Transmissibility;
use std::fmt::Write;

/// Stepped-sine displacement and acceleration transmissibility, passive against a controller.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "At each frequency the rig runs to steady state and the fundamentals of the driver's \
displacement and acceleration are fitted by least squares over whole periods. Grid, amplitude and settling: \
[transmissibility] in the scenario.\n\nExamples:\n  ridelab transmissibility --controller smc\n  \
ridelab transmissibility --controller smc --driver-mass 65 --out results/fig6"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// Platform amplitude, m (overrides transmissibility.amplitude_m).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    amplitude: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let report = Transmissibility { control: args.control.request(), amplitude_m: args.amplitude }
        .run(&args.scenario.input()?)?;
    let r = &report.result;
    if let Some(dir) = args.output.dir()? {
        write(dir, r)?;
    }
    args.output.finish(&report, || table(r))
}

/// Writes the data and figures of a transmissibility test into `dir`.
pub fn write(dir: &std::path::Path, r: &TransmissibilityResult) -> Result<()> {
    let mut cols: Vec<(String, &[f64])> = vec![
        ("freq_hz".into(), &r.passive.freq_hz),
        ("analytic_passive_displacement_ratio".into(), &r.analytic_passive),
        ("passive_displacement_ratio".into(), &r.passive.displacement),
        ("passive_acceleration_ratio".into(), &r.passive.acceleration),
    ];
    if let Some(h) = &r.passive.head_acceleration {
        cols.push(("passive_head_acceleration_ratio".into(), h));
    }
    if let Some(c) = &r.controlled {
        cols.push((format!("{}_displacement_ratio", c.controller), &c.displacement));
        cols.push((format!("{}_acceleration_ratio", c.controller), &c.acceleration));
        if let Some(h) = &c.head_acceleration {
            cols.push((format!("{}_head_acceleration_ratio", c.controller), h));
        }
        cols.push((format!("{}_{}", c.controller, c.command_rms.key()), &c.command_rms.value));
    }
    let named: Vec<(&str, &[f64])> = cols.iter().map(|(n, c)| (n.as_str(), *c)).collect();
    write_columns(&dir.join("transmissibility.csv"), &named)?;
    for (name, label, pick) in [
        ("transmissibility_displacement", "displacement transmissibility |q2|/|q0|", 0),
        ("transmissibility_acceleration", "acceleration transmissibility |q̈2|/|q̈0|", 1),
    ] {
        let get = |c: &Curve| if pick == 0 { c.displacement.clone() } else { c.acceleration.clone() };
        let mut fig = Figure::new(
            format!("Transmissibility, {} mm, driver {} kg (Fig. 6)", r.amplitude_m * 1e3, r.driver_mass_kg),
            "frequency (Hz)",
            label,
        )
        .log_x()
        .log_y()
        .with(Series::line("passive, analytic (linear)", points(&r.passive.freq_hz, &r.analytic_passive)))
        .with(Series::markers("passive, simulated", points(&r.passive.freq_hz, &get(&r.passive))));
        if let Some(c) = &r.controlled {
            fig = fig.with(Series::line(format!("{}, simulated", c.controller), points(&c.freq_hz, &get(c))));
        }
        fig.save(dir, name)?;
    }
    Ok(())
}

fn table(r: &TransmissibilityResult) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Stepped sine, amplitude {} m, driver {} kg (nominal {} kg)",
        r.amplitude_m, r.driver_mass_kg, r.nominal_driver_mass_kg
    );
    let name = r.controlled.as_ref().map(|c| c.controller.to_string()).unwrap_or_default();
    let _ = writeln!(
        o,
        "{:>9} {:>10} {:>10} {:>10} {:>12} {:>12}",
        "f (Hz)",
        "analytic",
        "passive",
        "pass. acc",
        name.clone() + " disp",
        name + " acc"
    );
    for i in 0..r.passive.freq_hz.len() {
        let (cd, ca) = r
            .controlled
            .as_ref()
            .map(|c| (c.displacement[i], c.acceleration[i]))
            .unwrap_or((f64::NAN, f64::NAN));
        let _ = writeln!(
            o,
            "{:>9.3} {:>10.4} {:>10.4} {:>10.4} {:>12.4} {:>12.4}",
            r.passive.freq_hz[i],
            r.analytic_passive[i],
            r.passive.displacement[i],
            r.passive.acceleration[i],
            cd,
            ca
        );
    }
    let _ = writeln!(o, "passive peak {:.4} at {:.3} Hz", r.passive.peak.value, r.passive.peak.freq_hz);
    if let Some(c) = &r.controlled {
        let _ = writeln!(
            o,
            "{} peak {:.4} at {:.3} Hz ({:+.1} %)",
            c.controller,
            c.peak.value,
            c.peak.freq_hz,
            100.0 * (c.peak.value / r.passive.peak.value - 1.0)
        );
    }
    o
}
