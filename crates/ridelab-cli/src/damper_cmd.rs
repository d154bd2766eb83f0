//! `ridelab damper`: the damper characterisation of Fig. 2b.

use crate::common::{write_csv, OutputArgs, ScenarioArgs};
use crate::plot::{Figure, Series};
use anyhow::Result;
use ridelab::experiments::damper_test::{self, DamperTestResult};
use std::fmt::Write;

/// Sinusoidal piston displacement at several frequencies and fields (Fig. 2b).
#[derive(clap::Args, Debug)]
#[command(after_help = "Grids and amplitude: [damper_test] in the scenario (ridelab config).\n\n\
Examples:\n  ridelab damper\n  ridelab damper --out results/damper --json")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let scenario = args.scenario.load()?;
    let r = damper_test::run(&crate::common::built(&scenario)?.damper, &scenario.damper_test)?;
    if let Some(dir) = args.output.dir()? {
        write(dir, &r)?;
    }
    args.output.finish(&r, || table(&r))
}

/// Writes the data and figures of a damper characterisation into `dir`.
pub fn write(dir: &std::path::Path, r: &DamperTestResult) -> Result<()> {
    {
        write_csv(
            &dir.join("damper_loops.csv"),
            &["field_kv_mm", "freq_hz", "time_s", "displacement_m", "velocity_m_s", "force_n"],
            r.loops.iter().flat_map(|l| {
                (0..l.time_s.len()).map(move |i| {
                    vec![
                        l.field_kv_mm,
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
            &["field_kv_mm", "freq_hz", "peak_velocity_m_s", "peak_force_n", "loop_energy_j"],
            r.peaks.iter().map(|p| {
                vec![p.field_kv_mm, p.freq_hz, p.peak_velocity_m_s, p.peak_force_n, p.loop_energy_j]
            }),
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
            let label = format!("E = {} kV/mm", l.field_kv_mm);
            fx = fx.with(Series::line(label.clone(), crate::common::points(&l.displacement_m, &l.force_n)));
            fv = fv.with(Series::line(label, crate::common::points(&l.velocity_m_s, &l.force_n)));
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
                .filter(|p| p.field_kv_mm == c.field_kv_mm)
                .map(|p| (p.peak_velocity_m_s, p.peak_force_n))
                .collect();
            fp = fp.with(Series::line(format!("E = {} kV/mm", c.field_kv_mm), pts));
        }
        fp.save(dir, "damper_peak_force")?;
        // The field's share, which the total hides (F_ER is small beside the viscous force): the peak
        // force at E less the peak force with the field off at the same frequency.
        let off = |freq: f64| r.peaks.iter().find(|p| p.field_kv_mm == 0.0 && p.freq_hz == freq);
        if r.peaks.iter().any(|p| p.field_kv_mm == 0.0) {
            let mut fd = Figure::new(
                "Peak force the field adds, F − F(0 kV/mm) (Fig. 2b)",
                "peak piston velocity (m/s)",
                "peak force − peak force at 0 kV/mm (N)",
            );
            for c in r.controllable_force_n.iter().filter(|c| c.field_kv_mm != 0.0) {
                let pts = r
                    .peaks
                    .iter()
                    .filter(|p| p.field_kv_mm == c.field_kv_mm)
                    .filter_map(|p| {
                        off(p.freq_hz).map(|o| (p.peak_velocity_m_s, p.peak_force_n - o.peak_force_n))
                    })
                    .collect();
                fd = fd.with(Series::line(format!("E = {} kV/mm", c.field_kv_mm), pts));
            }
            fd.save(dir, "damper_field_force")?;
        }
    }
    Ok(())
}

pub fn table(r: &DamperTestResult) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "ER damper, Eq. 7: k_e = {} N/m, c_e = {} N·s/m, amplitude {} m",
        r.ke_n_m, r.ce_ns_m, r.amplitude_m
    );
    let _ = writeln!(o, "{:>12} {:>16}", "E (kV/mm)", "F_ER (N)");
    for c in &r.controllable_force_n {
        let _ = writeln!(o, "{:>12.2} {:>16.2}", c.field_kv_mm, c.force_n);
    }
    let _ = writeln!(
        o,
        "{:>12} {:>10} {:>14} {:>14} {:>14}",
        "E (kV/mm)", "f (Hz)", "v_peak (m/s)", "F_peak (N)", "loop (J)"
    );
    for p in &r.peaks {
        let _ = writeln!(
            o,
            "{:>12.2} {:>10.2} {:>14.4} {:>14.2} {:>14.4}",
            p.field_kv_mm, p.freq_hz, p.peak_velocity_m_s, p.peak_force_n, p.loop_energy_j
        );
    }
    o
}
