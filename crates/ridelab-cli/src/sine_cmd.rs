//! `ridelab sine`: the resonance response of Fig. 7.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs};
use crate::plot::{points, Figure, Series};
use anyhow::Result;
use ridelab::experiments::resonance::SineResult;
use ridelab_app::commands::sine::Sine;
use std::fmt::Write;

/// Sinusoidal platform at one frequency: time histories, uncontrolled against controlled.
#[derive(clap::Args, Debug)]
#[command(after_help = "The field plot shows the field switching on only when the semi-active condition \
(Eq. 18) allows it.\n\nExamples:\n  ridelab sine --freq 1.6 --amplitude 0.02 --controller smc\n  \
ridelab sine --controller skyhook --out results/fig7 --json")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// Platform frequency, Hz (overrides sine.freq_hz; default 1.6).
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    freq: Option<f64>,
    /// Platform amplitude, m (overrides sine.amplitude_m; default 0.02).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    amplitude: Option<f64>,
    /// Simulated time, s (overrides sine.duration_s; default 10).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let report = Sine {
        control: args.control.request(),
        freq_hz: args.freq,
        amplitude_m: args.amplitude,
        duration_s: args.duration,
    }
    .run(&args.scenario.input()?)?;
    let r = &report.result;
    if let Some(dir) = args.output.dir()? {
        write(dir, r)?;
    }
    args.output.finish(&report, || table(r))
}

/// Writes the histories and figures of a sine test into `dir`.
pub fn write(dir: &std::path::Path, r: &SineResult) -> Result<()> {
    let (p, c) = (&r.passive.history, &r.controlled.history);
    let name = r.controlled.controller.to_string();
    let (cq, ca, cf) =
        (format!("{name}_q2_m"), format!("{name}_accel_m_s2"), format!("{name}_{}", c.command_signal));
    write_columns(
        &dir.join("sine_history.csv"),
        &[
            ("time_s", &p.time_s),
            ("q0_m", &p.q0_m),
            ("passive_q2_m", &p.q2_m),
            ("passive_accel_m_s2", &p.accel_m_s2),
            (&cq, &c.q2_m),
            (&ca, &c.accel_m_s2),
            (&cf, &c.command),
        ],
    )?;
    let title = |what: &str| format!("{what} at {} Hz, ±{} mm (Fig. 7)", r.freq_hz, r.amplitude_m * 1e3);
    Figure::new(title("Driver displacement"), "time (s)", "displacement (m)")
        .with(Series::line("passive q2 (field off)", points(&p.time_s, &p.q2_m)))
        .with(Series::line(format!("{name} q2"), points(&c.time_s, &c.q2_m)))
        .with(Series::line("platform q0", points(&p.time_s, &p.q0_m)))
        .save(dir, "sine_displacement")?;
    Figure::new(title("Driver acceleration"), "time (s)", "driver acceleration (m/s²)")
        .with(Series::line("passive (field off)", points(&p.time_s, &p.accel_m_s2)))
        .with(Series::line(&name, points(&c.time_s, &c.accel_m_s2)))
        .save(dir, "sine_acceleration")?;
    Figure::new(
        title("Applied command"),
        "time (s)",
        format!("{} ({})", c.command_signal, r.controlled.command_rms.signal.unit),
    )
    .with(Series::line(format!("{name} command"), points(&c.time_s, &c.command)))
    .save(dir, "sine_field")?;
    Ok(())
}

fn table(r: &SineResult) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Platform {} Hz, ±{} m, driver {} kg; steady-state fundamentals",
        r.freq_hz, r.amplitude_m, r.driver_mass_kg
    );
    let _ = writeln!(
        o,
        "{:>14} {:>12} {:>14} {:>14} {:>12}",
        "controller",
        "q2 (m)",
        "q̈2 (m/s²)",
        format!("cmd rms ({})", r.controlled.command_rms.signal.unit),
        "saturated"
    );
    for s in [&r.passive, &r.controlled] {
        let _ = writeln!(
            o,
            "{:>14} {:>12.5} {:>14.4} {:>14.3} {:>11.1}%",
            s.controller.to_string(),
            s.q2_amplitude_m,
            s.accel_amplitude_m_s2,
            s.command_rms.value,
            100.0 * s.saturated_fraction.value
        );
    }
    let _ = writeln!(
        o,
        "change of q2 amplitude: {:+.1} %",
        100.0 * (r.controlled.q2_amplitude_m / r.passive.q2_amplitude_m - 1.0)
    );
    o
}
