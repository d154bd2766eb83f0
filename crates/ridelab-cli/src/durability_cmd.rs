//! `ridelab durability`: the long resonance test of Fig. 8 with fluid heating.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs};
use crate::plot::{points, Figure, Series};
use anyhow::Result;
use ridelab::experiments::durability::{self, DurabilityResult, DurabilityRun};
use ridelab_app::commands::durability::Durability;
use std::fmt::Write;

/// The start-up transient left out of the amplitude figure, s (16 cycles at 1.6 Hz).
const SETTLE_S: f64 = 10.0;

/// Resonance excitation for a long time while the ER fluid warms (Fig. 8).
#[derive(clap::Args, Debug)]
#[command(after_help = "The damper warms by the power it dissipates (a lumped thermal model, \
[durability.thermal]); the viscosity falls with temperature (fluid.viscosity_temp_coeff_per_k), so c_e falls. \
The paper gives no numbers for either: the defaults are documented estimates (ridelab config).\n\n\
Examples:\n  ridelab durability --controller smc\n  ridelab durability --duration 600 --out results/fig8")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// Simulated time, s (overrides durability.duration_s; default 1800).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let report = Durability { control: args.control.request(), duration_s: args.duration }
        .run(&args.scenario.input()?)?;
    let r = &report.result;
    if let Some(dir) = args.output.dir()? {
        write(dir, r)?;
    }
    args.output.finish(&report, || table(r))
}

/// Writes the per-cycle data and figures of a durability test into `dir`.
pub fn write(dir: &std::path::Path, r: &DurabilityResult) -> Result<()> {
    for run in [&r.passive, &r.controlled] {
        let c = &run.cycles;
        let col = |f: fn(&durability::CycleRecord) -> f64| c.iter().map(f).collect::<Vec<f64>>();
        write_columns(
            &dir.join(format!("durability_{}.csv", run.controller)),
            &[
                ("time_s", &col(|c| c.time_s)),
                ("q2_amplitude_m", &col(|c| c.q2_amplitude_m)),
                ("travel_amplitude_m", &col(|c| c.travel_amplitude_m)),
                ("temp_c", &col(|c| c.temp_c)),
                ("ce_ns_m", &col(|c| c.ce_ns_m)),
                ("power_w", &col(|c| c.power_w)),
                ("field_rms_kv_mm", &col(|c| c.field_rms_kv_mm)),
            ],
        )?;
    }
    let series = |run: &DurabilityRun, from_s: f64, f: fn(&durability::CycleRecord) -> f64| {
        let kept = run.cycles.iter().filter(|c| c.time_s >= from_s);
        let (t, y): (Vec<f64>, Vec<f64>) = kept.map(|c| (c.time_s / 60.0, f(c))).unzip();
        Series::line(run.controller.to_string(), points(&t, &y))
    };
    // The amplitude figure starts after the start-up transient (the CSV keeps every cycle), unless the
    // run is too short to have a settled part.
    let end_s = r.passive.cycles.last().map_or(0.0, |c| c.time_s);
    let settle_s = if end_s > 2.0 * SETTLE_S { SETTLE_S } else { 0.0 };
    let title = |what: &str| format!("{what}, {} Hz ±{} mm (Fig. 8)", r.freq_hz, r.amplitude_m * 1e3);
    Figure::new(
        title(&format!("Driver displacement amplitude per cycle after {settle_s} s")),
        "time (min)",
        "q2 amplitude (m), axis not from 0",
    )
    .with(series(&r.passive, settle_s, |c| c.q2_amplitude_m))
    .with(series(&r.controlled, settle_s, |c| c.q2_amplitude_m))
    .save(dir, "durability_amplitude")?;
    Figure::new(title("Fluid temperature"), "time (min)", "fluid temperature (°C)")
        .with(series(&r.passive, 0.0, |c| c.temp_c))
        .with(series(&r.controlled, 0.0, |c| c.temp_c))
        .save(dir, "durability_temperature")?;
    Ok(())
}

fn table(r: &DurabilityResult) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Durability: {} Hz, ±{} m, {} s; thermal time constant {:.0} s",
        r.freq_hz, r.amplitude_m, r.duration_s, r.thermal_time_constant_s
    );
    let _ = writeln!(
        o,
        "{:>14} {:>14} {:>14} {:>10} {:>12} {:>14}",
        "controller", "q2 start (m)", "q2 end (m)", "change", "T end (°C)", "c_e end (N·s/m)"
    );
    for run in [&r.passive, &r.controlled] {
        let _ = writeln!(
            o,
            "{:>14} {:>14.5} {:>14.5} {:>9.1}% {:>12.1} {:>14.1}",
            run.controller.to_string(),
            run.q2_amplitude_start_m,
            run.q2_amplitude_end_m,
            run.q2_amplitude_change_percent,
            run.temp_end_c,
            run.ce_end_ns_m
        );
    }
    o
}
