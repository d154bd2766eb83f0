//! `ridelab validate`: the scenario's seat against a measured seat test.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs};
use crate::plot::{points, Figure, Series};
use anyhow::Result;
use ridelab::table_file::Table;
use ridelab_app::commands::validate::{Validate, ValidateReport};
use std::path::{Path, PathBuf};

/// Compare the model with a measured seat test: transmissibility, coherence, SEAT, PSDs, error in time.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "MEASURED.csv has the columns time_s (uniform), floor_accel_m_s2 and cushion_accel_m_s2 (the \
platform's and the seat's vertical accelerations, as ISO 10326-1 records them); optional floor_m (a measured floor \
displacement, used instead of integrating the acceleration), travel_m (the suspension travel q1 - q0) and the \
damper's command column (its signal name: field_kv_mm, coil_voltage_v, current_a), which is then replayed instead of \
running the controller. Lines starting with # are comments.\n\n\
The floor acceleration is integrated drift-free in the frequency domain through a zero-phase high-pass at \
--highpass-hz (validate.highpass_hz, 0.3 Hz); the model is driven with that floor interpolated at its RK4 stage \
times from rest; the measured and predicted cushion go through the same high-pass, and the first validate.settle_s \
(2 s) are left out. The transmissibility floor -> seat is the H1 estimate G_xy/G_xx with its coherence (Welch, \
Hann, 50 % overlap, segments of --segment-s); bins whose coherence is below --min-coherence are shown, not scored. \
The sample interval must be a whole number of sim.dt_s.\n\n\
Files (--out): validate_transmissibility.csv, validate_psd.csv, validate_time.csv; figures \
validate_transmissibility, validate_phase, validate_coherence, validate_psd, validate_time (SVG and PNG).\n\n\
Examples:\n  ridelab validate examples/data/seat_test_measured.csv --controller passive\n  \
ridelab validate examples/data/seat_test_measured.csv --controller passive --set seat.friction.force_n=45 \
--set damper.ce_ns_m=1100 --out results/validate --json"
)]
pub struct Args {
    #[command(flatten)]
    measured: MeasuredArgs,
    #[command(flatten)]
    output: OutputArgs,
}

/// The measured test, the scenario, the controller and how the two are compared (`validate`
/// and `fit`).
#[derive(clap::Args, Debug, Clone)]
pub struct MeasuredArgs {
    /// The measured seat test (time_s, floor_accel_m_s2, cushion_accel_m_s2, optional floor_m, travel_m, command).
    #[arg(value_name = "MEASURED.csv")]
    pub input: PathBuf,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// Corner of the zero-phase high-pass, Hz (overrides validate.highpass_hz).
    #[arg(long, value_name = "HZ")]
    highpass_hz: Option<f64>,
    /// Welch segment length, s (overrides validate.segment_s).
    #[arg(long, value_name = "S")]
    segment_s: Option<f64>,
    /// Coherence below which a bin is shown but not scored (overrides validate.min_coherence).
    #[arg(long, value_name = "GAMMA2")]
    min_coherence: Option<f64>,
}

impl MeasuredArgs {
    /// The request of the application layer.
    pub fn request(&self) -> Validate {
        Validate {
            control: self.control.request(),
            highpass_hz: self.highpass_hz,
            segment_s: self.segment_s,
            min_coherence: self.min_coherence,
        }
    }
}

pub fn run(args: Args) -> Result<()> {
    let input = args.measured.scenario.input()?;
    let table = Table::read(&args.measured.input)?;
    let report = args.measured.request().run(&input, &table)?;
    if let Some(dir) = args.output.dir()? {
        write(dir, &report)?;
    }
    args.output.finish(&report, || text(&report))
}

/// The summary as text.
fn text(r: &ValidateReport) -> String {
    let c = &r.comparison;
    let t = &c.transmissibility;
    let scored = t.scored.iter().filter(|s| **s).count();
    format!(
        "validate: {} samples at {} Hz, the seat under {} (floor from {})\n\
         transmissibility: {scored} of {} bins scored (coherence >= {}), relative error r.m.s. {:.3}\n\
         SEAT (Wk): measured {:.3}, predicted {:.3}\n\
         cushion a_w: measured {:.3}, predicted {:.3} m/s²; VDV {:.3} / {:.3} m/s^1.75; peak {:.2} / {:.2} m/s²\n\
         time: nrmse {:.3}, correlation {:.3}{}\n",
        c.samples,
        r.measured.fs_hz(),
        r.controller(),
        r.floor,
        t.freq_hz.len(),
        r.cfg.min_coherence,
        t.relative_error_rms,
        c.seat_value.measured,
        c.seat_value.predicted,
        c.cushion.measured.aw_m_s2,
        c.cushion.predicted.aw_m_s2,
        c.cushion.measured.vdv_m_s175,
        c.cushion.predicted.vdv_m_s175,
        c.cushion.measured.peak_m_s2,
        c.cushion.predicted.peak_m_s2,
        c.nrmse,
        c.correlation,
        c.travel_nrmse.map_or(String::new(), |e| format!("; travel nrmse {e:.3}")),
    )
}

/// Writes the data and figures into `dir`.
pub fn write(dir: &Path, r: &ValidateReport) -> Result<()> {
    let t = &r.comparison.transmissibility;
    let scored: Vec<f64> = t.scored.iter().map(|&s| s as u8 as f64).collect();
    write_columns(
        &dir.join("validate_transmissibility.csv"),
        &[
            ("freq_hz", &t.freq_hz),
            ("measured", &t.measured),
            ("predicted", &t.predicted),
            ("measured_phase_deg", &t.measured_phase_deg),
            ("predicted_phase_deg", &t.predicted_phase_deg),
            ("coherence", &t.coherence),
            ("scored", &scored),
        ],
    )?;
    let psd = &r.comparison.psd;
    write_columns(
        &dir.join("validate_psd.csv"),
        &[
            ("freq_hz", &psd.freq_hz),
            ("measured_cushion_psd_m2_s4_hz", &psd.measured),
            ("predicted_cushion_psd_m2_s4_hz", &psd.predicted),
        ],
    )?;
    let time: Vec<f64> = (0..r.measured.len()).map(|k| k as f64 * r.measured.dt_s).collect();
    let predicted = &r.comparison.predicted_band_m_s2;
    write_columns(
        &dir.join("validate_time.csv"),
        &[
            ("time_s", &time),
            ("floor_accel_m_s2", &r.driven.accel_m_s2),
            ("measured_cushion_accel_m_s2", &r.driven.cushion_m_s2),
            ("predicted_cushion_accel_m_s2", predicted),
            ("predicted_travel_m", &r.prediction.travel_m),
        ],
    )?;
    let scored_points = |y: &[f64]| -> Vec<(f64, f64)> {
        t.freq_hz.iter().zip(y).zip(&t.scored).filter(|(_, s)| **s).map(|((f, v), _)| (*f, *v)).collect()
    };
    let frequency = "frequency (Hz)";
    Figure::new("Transmissibility floor → seat (H1)", frequency, "|H1| cushion/floor acceleration")
        .log_y()
        .with(Series::line("measured", points(&t.freq_hz, &t.measured)))
        .with(Series::line("predicted", points(&t.freq_hz, &t.predicted)))
        .with(Series::markers("measured, scored bins", scored_points(&t.measured)))
        .save(dir, "validate_transmissibility")?;
    Figure::new("Transmissibility phase floor → seat", frequency, "phase of H1 (degrees)")
        .with(Series::line("measured", points(&t.freq_hz, &t.measured_phase_deg)))
        .with(Series::line("predicted", points(&t.freq_hz, &t.predicted_phase_deg)))
        .save(dir, "validate_phase")?;
    let threshold = vec![r.cfg.min_coherence; t.freq_hz.len()];
    Figure::new("Measured coherence floor → seat", frequency, "coherence γ²")
        .y_within(0.0, 1.0)
        .with(Series::line("measured", points(&t.freq_hz, &t.coherence)))
        .with(Series::line("min_coherence (scored above)", points(&t.freq_hz, &threshold)))
        .save(dir, "validate_coherence")?;
    Figure::new("Cushion acceleration PSD", frequency, "PSD ((m/s²)²/Hz)")
        .log_y()
        .with(Series::line("measured", points(&psd.freq_hz[1..], &psd.measured[1..])))
        .with(Series::line("predicted", points(&psd.freq_hz[1..], &psd.predicted[1..])))
        .save(dir, "validate_psd")?;
    let start = (r.cfg.settle_s / r.measured.dt_s) as usize;
    let end = (start + (10.0 / r.measured.dt_s) as usize).min(time.len());
    Figure::new("Cushion acceleration, 10 s after the settling", "time (s)", "cushion acceleration (m/s²)")
        .with(Series::line("measured", points(&time[start..end], &r.driven.cushion_m_s2[start..end])))
        .with(Series::line("predicted", points(&time[start..end], &predicted[start..end])))
        .save(dir, "validate_time")?;
    Ok(())
}
