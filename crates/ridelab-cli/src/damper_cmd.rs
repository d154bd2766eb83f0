//! `ridelab damper`: the damper characterisation of Fig. 2b, for any damper.

use crate::common::{list, number, write_csv, OutputArgs, ScenarioArgs};
use crate::plot::{Figure, Series};
use anyhow::Result;
use ridelab::experiments::damper_test::DamperTestResult;
use ridelab_app::commands::damper::DamperTest;
use std::fmt::Write;

/// Sinusoidal piston displacement at several frequencies and commands (Fig. 2b): force loops,
/// peak forces and the force range of each command level.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Defaults of the grids and the amplitude: [damper_test] in the scenario (ridelab config). \
Each level is driven for damper_test.cycles cycles through the damper's own dynamics; the last cycle is the \
loop, the last two give force_min_n and force_max_n. Forces include a damper's preload (what a dyno measures).\n\n\
Examples:\n  ridelab damper\n  ridelab damper --fields 0,2.5,5 --freq 1,2 --out results/damper\n  \
ridelab damper --damper mr-spencer --voltages 0,1,2 --freq 2.5 --amplitude 0.015 --json
  ridelab damper --config my-damper.toml --currents 0,0.5,1 --out results/table   # [damper.table]"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Fields of the levels for an ER damper, kV/mm, comma-separated.
    #[arg(long, value_name = "LIST")]
    fields: Option<String>,
    /// Coil voltages of the levels for an MR damper, V, comma-separated.
    #[arg(long, value_name = "LIST")]
    voltages: Option<String>,
    /// Coil currents of the levels for a damper commanded in A (a dyno table's current_a), A,
    /// comma-separated (default: its smallest, middle and largest).
    #[arg(long, value_name = "LIST")]
    currents: Option<String>,
    /// Excitation frequencies, Hz, comma-separated.
    #[arg(long, value_name = "LIST")]
    freq: Option<String>,
    /// Piston displacement amplitude, m.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    amplitude: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let levels = |text: &Option<String>, flag| text.as_deref().map(|t| list(t, flag, number)).transpose();
    let report = DamperTest {
        fields_kv_mm: levels(&args.fields, "fields")?,
        voltages_v: levels(&args.voltages, "voltages")?,
        currents_a: levels(&args.currents, "currents")?,
        freqs_hz: levels(&args.freq, "freq")?,
        amplitude_m: args.amplitude,
    }
    .run(&args.scenario.input()?)?;
    let r = &report.result;
    if let Some(dir) = args.output.dir()? {
        write(dir, r)?;
    }
    args.output.finish(&report, || table(&report.damper.to_string(), r))
}

/// The label of a level: `E = 2 kV/mm` for a field, `coil_voltage_v = 1 V` otherwise.
fn label(r: &DamperTestResult, command: f64) -> String {
    if r.command_signal == ridelab::signals::FIELD_KV_MM.name {
        format!("E = {command} kV/mm")
    } else {
        format!("{command} {}", r.command_unit)
    }
}

/// Writes the data and figures of a damper characterisation into `dir`.
pub fn write(dir: &std::path::Path, r: &DamperTestResult) -> Result<()> {
    {
        write_csv(
            &dir.join("damper_loops.csv"),
            &[r.command_signal, "freq_hz", "time_s", "displacement_m", "velocity_m_s", "force_n"],
            r.loops.iter().flat_map(|l| {
                (0..l.time_s.len()).map(move |i| {
                    vec![
                        l.command,
                        l.freq_hz,
                        l.time_s[i],
                        l.displacement_m[i],
                        l.velocity_m_s[i],
                        l.force_n[i],
                    ]
                })
            }),
        )?;
        write_csv(
            &dir.join("damper_peaks.csv"),
            &[r.command_signal, "freq_hz", "peak_velocity_m_s", "peak_force_n", "loop_energy_j"],
            r.peaks
                .iter()
                .map(|p| vec![p.command, p.freq_hz, p.peak_velocity_m_s, p.peak_force_n, p.loop_energy_j]),
        )?;
        write_csv(
            &dir.join("damper_levels.csv"),
            &[r.command_signal, "freq_hz", "force_min_n", "force_max_n"],
            r.levels.iter().map(|l| vec![l.command, l.freq_hz, l.force_min_n, l.force_max_n]),
        )?;
        let f_top = r.loops.iter().map(|l| l.freq_hz).fold(0.0, f64::max);
        let mut fx = Figure::new(
            format!("Damper force loops at {f_top} Hz, ±{} mm", r.amplitude_m * 1e3),
            "piston displacement (m)",
            "damper force (N)",
        );
        let mut fv = Figure::new(
            format!("Damper force against velocity at {f_top} Hz"),
            "piston velocity (m/s)",
            "damper force (N)",
        );
        for l in r.loops.iter().filter(|l| l.freq_hz == f_top) {
            let label = label(r, l.command);
            fx = fx.with(Series::line(label.clone(), crate::plot::points(&l.displacement_m, &l.force_n)));
            fv = fv.with(Series::line(label, crate::plot::points(&l.velocity_m_s, &l.force_n)));
        }
        fx.save(dir, "damper_force_displacement")?;
        fv.save(dir, "damper_force_velocity")?;
        let mut fp = Figure::new(
            "Peak damper force against peak piston velocity (Fig. 2b)",
            "peak piston velocity (m/s)",
            "peak damper force (N)",
        );
        for c in &r.controllable_force_n {
            let pts = r
                .peaks
                .iter()
                .filter(|p| p.command == c.command)
                .map(|p| (p.peak_velocity_m_s, p.peak_force_n))
                .collect();
            fp = fp.with(Series::line(label(r, c.command), pts));
        }
        fp.save(dir, "damper_peak_force")?;
        // The field's share, which the total hides (F_ER is small beside the viscous force): the peak
        // force at E less the peak force with the field off at the same frequency.
        let off = |freq: f64| r.peaks.iter().find(|p| p.command == 0.0 && p.freq_hz == freq);
        if r.peaks.iter().any(|p| p.command == 0.0) {
            let unit = r.command_unit;
            let mut fd = Figure::new(
                format!("Peak force the command adds, F − F(0 {unit}) (Fig. 2b)"),
                "peak piston velocity (m/s)",
                format!("peak force − peak force at 0 {unit} (N)"),
            );
            for c in r.controllable_force_n.iter().filter(|c| c.command != 0.0) {
                let pts = r
                    .peaks
                    .iter()
                    .filter(|p| p.command == c.command)
                    .filter_map(|p| {
                        off(p.freq_hz).map(|o| (p.peak_velocity_m_s, p.peak_force_n - o.peak_force_n))
                    })
                    .collect();
                fd = fd.with(Series::line(label(r, c.command), pts));
            }
            fd.save(dir, "damper_field_force")?;
        }
    }
    Ok(())
}

pub fn table(model: &str, r: &DamperTestResult) -> String {
    let mut o = String::new();
    let unit = r.command_unit;
    let _ = writeln!(
        o,
        "{model} damper: linear part {} N/m, {} N·s/m; preload {} N; amplitude {} m",
        r.linear_stiffness_n_m, r.linear_damping_ns_m, r.preload_n, r.amplitude_m
    );
    let _ = writeln!(o, "{:>14} {:>16}", format!("command ({unit})"), "controllable (N)");
    for c in &r.controllable_force_n {
        let _ = writeln!(o, "{:>14.2} {:>16.2}", c.command, c.force_n);
    }
    let _ = writeln!(
        o,
        "{:>14} {:>8} {:>12} {:>12} {:>12} {:>12} {:>10}",
        format!("command ({unit})"),
        "f (Hz)",
        "v_peak (m/s)",
        "F_min (N)",
        "F_max (N)",
        "F_peak (N)",
        "loop (J)"
    );
    for (p, l) in r.peaks.iter().zip(&r.levels) {
        let _ = writeln!(
            o,
            "{:>14.2} {:>8.2} {:>12.4} {:>12.2} {:>12.2} {:>12.2} {:>10.4}",
            p.command,
            p.freq_hz,
            p.peak_velocity_m_s,
            l.force_min_n,
            l.force_max_n,
            p.peak_force_n,
            p.loop_energy_j
        );
    }
    o
}
