//! `ridelab spectrum`: an input spectral class of the seat-test standards, its target PSD and a
//! seeded test signal a rig can replay.

use crate::common::{write_columns, OutputArgs};
use crate::plot::{Figure, Series};
use anyhow::Result;
use ridelab::test_input::{SpectralClass, BAND_LOW_HZ, CLASS_SOURCE};
use ridelab_app::commands::spectrum::Spectrum;
use ridelab_app::Caller;
use std::fmt::Write;
use std::path::PathBuf;

fn parse_class(s: &str) -> std::result::Result<SpectralClass, String> {
    SpectralClass::by_name(s).map_err(|e| e.to_string())
}

/// A seat-test input class (EN ISO 7096 EM1-EM9, EN 13490 IT1-IT4, BS ISO 5007 AG1-AG3): target
/// PSD, tolerance, r.m.s., a_w, and a seeded platform drive signal.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "The target PSD is G(f) = G0·|H(f)|², H the class's Butterworth high- and low-pass; the \
tolerance band is G ± 0.1·max G. The test signal is white noise shaped by H, scaled so that its r.m.s. in the \
band 0.89 Hz - f_top (8-pole edges) meets the class's target, with 0.5 s tapers at both ends. Its displacement, \
velocity and acceleration are one smooth motion that starts and ends at rest (no drift), checked against the \
rig's total stroke.\n\nExamples:\n  ridelab spectrum EM3\n  ridelab spectrum EM7 --json\n  \
ridelab spectrum EM6 --duration 300 --seed 2 --drive-out results/em6_drive.csv --stroke-m 0.2 --out results/em6"
)]
pub struct Args {
    /// The class: EM1..EM9, IT1..IT4 or AG1..AG3.
    #[arg(value_parser = parse_class)]
    class: SpectralClass,
    /// Length of the test signal, s.
    #[arg(long, value_name = "S", default_value_t = Spectrum::DURATION_S, allow_hyphen_values = true)]
    duration: f64,
    /// Sample rate of the test signal, Hz.
    #[arg(long, value_name = "HZ", default_value_t = Spectrum::SAMPLE_RATE_HZ, allow_hyphen_values = true)]
    sample_rate: f64,
    /// Seed of the test signal (same seed, same bytes).
    #[arg(long, default_value_t = Spectrum::SEED)]
    seed: u64,
    /// Write the platform's displacement, velocity and acceleration to this CSV.
    #[arg(long, value_name = "FILE.csv")]
    drive_out: Option<PathBuf>,
    /// The rig's total (peak-to-peak) stroke, m; a signal beyond it is refused (an assumed
    /// servo-hydraulic rig of ±75 mm).
    #[arg(long, value_name = "M", default_value_t = Spectrum::STROKE_M, allow_hyphen_values = true)]
    stroke_m: f64,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let report = Spectrum {
        class: args.class,
        duration_s: args.duration,
        sample_rate_hz: args.sample_rate,
        seed: args.seed,
        stroke_m: args.stroke_m,
    }
    .run(Caller::Cli)?;
    let (c, signal, check) = (&report.request.class, &report.signal, &report.check);
    let fs = args.sample_rate;
    let psd = &check.psd;
    if let Some(path) = &args.drive_out {
        let t: Vec<f64> = (0..signal.accel_m_s2.len()).map(|i| i as f64 * signal.dt_s).collect();
        write_columns(
            path,
            &[
                ("time_s", &t),
                ("displacement_m", &signal.displacement_m),
                ("velocity_m_s", &signal.velocity_m_s),
                ("accel_m_s2", &signal.accel_m_s2),
            ],
        )?;
    }
    let (peak_hz, peak) = (c.psd_peak().freq_hz, c.psd_peak().value);
    let tolerance = c.tolerance();
    if let Some(dir) = args.output.dir()? {
        let grid: Vec<f64> = (0..=400).map(|i| 0.2 * (250f64).powf(i as f64 / 400.0)).collect();
        let target: Vec<(f64, f64)> = grid.iter().map(|&f| (f, c.psd(f))).collect();
        let tol = |hi: bool| -> Vec<(f64, f64)> {
            grid.iter().map(|&f| (f, if hi { tolerance(f).1 } else { tolerance(f).0 })).collect()
        };
        Figure::new(
            format!("{} test input: target PSD and the signal's (seed {})", c.name, args.seed),
            "frequency (Hz)",
            "PSD ((m/s²)²/Hz)",
        )
        .log_x()
        .with(Series::line("target G0·|H|²", target))
        .with(Series::line("tolerance +0.1·max G", tol(true)))
        .with(Series::line("tolerance −0.1·max G", tol(false)))
        .with(Series::markers(
            "signal (Welch)",
            psd.freq_hz
                .iter()
                .copied()
                .zip(psd.density.iter().copied())
                .filter(|&(f, _)| (0.2..=50.0).contains(&f))
                .collect(),
        ))
        .save(dir, &format!("spectrum_{}", c.name))?;
        write_columns(
            &dir.join(format!("spectrum_{}.csv", c.name)),
            &[
                ("freq_hz", &psd.freq_hz),
                ("signal_psd_m2_s4_hz", &psd.density),
                ("target_psd_m2_s4_hz", &psd.freq_hz.iter().map(|&f| c.psd(f)).collect::<Vec<_>>()),
            ],
        )?;
    }
    let g0_rms = c.band_rms_of_g0_m_s2();
    args.output.finish(&report, || {
        let mut o = String::new();
        let _ = writeln!(o, "{} ({CLASS_SOURCE})", c.name);
        let _ = writeln!(
            o,
            "  H: {}-pole high-pass at {} Hz, {}-pole low-pass at {} Hz; G0 = {} (m/s²)²/Hz",
            c.high_pass_poles, c.high_pass_hz, c.low_pass_poles, c.low_pass_hz, c.g0_m2_s4_hz
        );
        let _ = writeln!(o, "  PSD peak {peak:.4} (m/s²)²/Hz at {peak_hz:.3} Hz");
        let _ = writeln!(
            o,
            "  r.m.s. target {} m/s² in {BAND_LOW_HZ}-{} Hz; G0 gives {g0_rms:.4} m/s²{}",
            c.rms_target_m_s2,
            c.band_top_hz,
            if c.is_g0_inconsistent() {
                format!(
                    " — INCONSISTENT by {:+.1} %: the signal follows the r.m.s. target (its PSD is {:.3} × G)",
                    100.0 * (c.rms_target_m_s2 / g0_rms - 1.0),
                    c.signal_scale().powi(2)
                )
            } else {
                String::new()
            }
        );
        let _ = writeln!(o, "  a_w (Wk) of a test signal: {:.4} m/s²", c.signal_aw_m_s2());
        let _ = writeln!(
            o,
            "signal: seed {}, {} s at {fs} Hz: a_w {:.4} m/s², peak-to-peak displacement {:.4} m (rig {} m), \
{:.0} % of the PSD bins in {BAND_LOW_HZ}-{} Hz within the tolerance",
            args.seed,
            signal.duration_s(),
            check.aw_m_s2,
            check.stroke_m,
            args.stroke_m,
            100.0 * check.psd_within_tolerance_fraction,
            c.band_top_hz
        );
        o
    })
}
