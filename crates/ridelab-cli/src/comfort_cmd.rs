//! `ridelab comfort` and `ridelab weighting`: ISO 2631 evaluation of measured accelerations.

use crate::common::{write_csv, OutputArgs};
use crate::plot::{Figure, Series};
use crate::table_input::Table;
use anyhow::{bail, Result};
use ridelab::comfort::assess::{assess, AssessOptions, Assessment, Axis};
use ridelab::comfort::fdp::Boundary;
use ridelab::comfort::{nominal_third_octaves, Weighting};
use serde_json::json;
use std::fmt::Write;
use std::path::PathBuf;

fn parse_weighting(s: &str) -> std::result::Result<Weighting, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

fn parse_axis(s: &str) -> std::result::Result<Axis, String> {
    match s {
        "x" => Ok(Axis::X),
        "y" => Ok(Axis::Y),
        "z" => Ok(Axis::Z),
        _ => Err(format!("axis must be x, y or z, got \"{s}\"")),
    }
}

fn parse_boundary(s: &str) -> std::result::Result<Boundary, String> {
    match s {
        "fdp" => Ok(Boundary::Fdp),
        "exposure-limit" => Ok(Boundary::ExposureLimit),
        "reduced-comfort" => Ok(Boundary::ReducedComfort),
        _ => Err(format!("boundary must be fdp, exposure-limit or reduced-comfort, got \"{s}\"")),
    }
}

/// Evaluate a measured (or simulated) acceleration per ISO 2631-1.
#[derive(clap::Args, Debug)]
#[command(after_help = "FILE is a CSV with a header row: `time_s` (uniformly sampled) and one to three of \
`accel_x_m_s2`, `accel_y_m_s2`, `accel_z_m_s2` (or any column named with --column). Axes take the seat-surface \
weightings (x, y: Wd; z: Wk) unless --weighting is given with a single axis or column.\n\n\
Examples:\n  ridelab comfort cushion.csv\n  ridelab comfort cab.csv --axis z --weighting Wk --exposure-h 6 --json\n  \
ridelab comfort run.csv --column accel_m_s2 --out results/comfort")]
pub struct ComfortArgs {
    /// The CSV file.
    file: PathBuf,
    /// Weighting of the single axis or column: Wk, Wd, Wf, Wc, We, Wj or Wb.
    #[arg(long, value_parser = parse_weighting)]
    weighting: Option<Weighting>,
    /// Evaluate only this axis (x, y or z).
    #[arg(long, value_parser = parse_axis)]
    axis: Option<Axis>,
    /// Evaluate this column as the vertical (z) axis instead of accel_*_m_s2.
    #[arg(long, value_name = "NAME")]
    column: Option<String>,
    /// Daily exposure for A(8), hours.
    #[arg(long, value_name = "H", default_value_t = 8.0, allow_hyphen_values = true)]
    exposure_h: f64,
    /// Exposure time of the withdrawn ISO 2631 boundary, hours: 8, 4, 2.5, 1, 0.4167, 0.2667 or 0.01667.
    #[arg(long, value_name = "H", default_value_t = 1.0, allow_hyphen_values = true)]
    fdp_exposure_h: f64,
    /// Which withdrawn boundary: fdp, exposure-limit (×2) or reduced-comfort (÷3.15).
    #[arg(long, value_parser = parse_boundary, default_value = "fdp")]
    fdp_boundary: Boundary,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run_comfort(args: ComfortArgs) -> Result<()> {
    let table = Table::read(&args.file)?;
    let fs = table.uniform_rate("time_s")?;
    let mut axes: Vec<(Axis, &[f64], Weighting)> = Vec::new();
    if let Some(col) = &args.column {
        axes.push((Axis::Z, table.column(col)?, args.weighting.unwrap_or(Weighting::Wk)));
    } else {
        for (axis, name) in [(Axis::X, "accel_x_m_s2"), (Axis::Y, "accel_y_m_s2"), (Axis::Z, "accel_z_m_s2")]
        {
            if args.axis.is_some_and(|a| a != axis) || !table.has(name) {
                continue;
            }
            axes.push((axis, table.column(name)?, axis.default_weighting()));
        }
        if axes.is_empty() {
            bail!(
                "{}: no acceleration column (expected accel_x_m_s2, accel_y_m_s2 or accel_z_m_s2, or --column NAME; columns: {})",
                table.path,
                table.headers.join(", ")
            );
        }
        if let Some(w) = args.weighting {
            if axes.len() > 1 {
                bail!("--weighting applies to one axis: choose it with --axis");
            }
            axes[0].2 = w;
        }
    }
    let duration = table.column("time_s")?.len() as f64 / fs;
    if duration < 1.0 {
        bail!(
            "{}: {duration:.3} s of data is too short: the running r.m.s. needs at least τ = 1 s",
            table.path
        );
    }
    let opts = AssessOptions {
        exposure_h: args.exposure_h,
        fdp_exposure_h: args.fdp_exposure_h,
        fdp_boundary: args.fdp_boundary,
    };
    let a = assess(&axes, fs, &opts)?;
    if let Some(dir) = args.output.dir()? {
        write_csv(
            &dir.join("bands.csv"),
            &["freq_hz", "lower_hz", "upper_hz", "rms_m_s2"],
            a.bands.iter().map(|b| vec![b.freq_hz, b.lower_hz, b.upper_hz, b.rms]),
        )?;
        let mut fig = Figure::new(
            "One-third-octave band r.m.s. of the vertical acceleration",
            "frequency (Hz)",
            "band r.m.s. (m/s²)",
        )
        .log_x()
        .log_y()
        .with(Series::markers("measured", a.bands.iter().map(|b| (b.freq_hz, b.rms)).collect()));
        if let Some(f) = &a.fdp {
            fig = fig.with(Series::line(
                format!("ISO 2631 (withdrawn) {} {} h", boundary_name(f.boundary), f.exposure_h),
                f.bands.iter().map(|b| (b.freq_hz, b.limit_m_s2)).collect(),
            ));
        }
        fig.save(dir, "bands")?;
    }
    let summary = summary(&a, fs);
    args.output.finish(&summary, || table_text(&a, fs))
}

fn boundary_name(b: Boundary) -> &'static str {
    match b {
        Boundary::Fdp => "FDP",
        Boundary::ExposureLimit => "exposure limit",
        Boundary::ReducedComfort => "reduced comfort",
    }
}

fn summary(a: &Assessment, fs: f64) -> serde_json::Value {
    let main = a.axes.iter().find(|r| r.axis == Axis::Z).unwrap_or(&a.axes[0]);
    let r = &main.report;
    json!({
        "sample_rate_hz": fs,
        "axis": main.axis,
        "weighting": r.weighting,
        "method": r.method,
        "aw_m_s2": r.aw_m_s2,
        "rms_m_s2": r.rms_m_s2,
        "mtvv_m_s2": r.mtvv_m_s2,
        "vdv_m_s175": r.vdv_m_s175,
        "crest_factor": r.crest_factor,
        "comfort": a.comfort.join(" / "),
        "warnings": r.warnings,
        "a8": a.daily_exposure,
        "vibration_total_value_comfort_m_s2": a.vibration_total_value_comfort_m_s2,
        "vibration_total_value_health_m_s2": a.vibration_total_value_health_m_s2,
        "fdp": a.fdp.as_ref().map(|f| json!({
            "source": f.source, "exposure_h": f.exposure_h, "boundary": f.boundary,
            "max_ratio": f.max_ratio, "max_ratio_freq_hz": f.max_ratio_freq_hz, "exceeded_bands_hz": f.exceeded_bands_hz,
        })),
        "axes": a.axes,
    })
}

fn table_text(a: &Assessment, fs: f64) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "ISO 2631-1:1997, sample rate {fs:.1} Hz");
    let _ = writeln!(
        o,
        "{:>5} {:>4} {:>10} {:>10} {:>10} {:>12} {:>7}  method",
        "axis", "W", "a_w", "r.m.s.", "MTVV", "VDV", "crest"
    );
    for r in &a.axes {
        let p = &r.report;
        let _ = writeln!(
            o,
            "{:>5} {:>4} {:>10.4} {:>10.4} {:>10.4} {:>12.4} {:>7.2}  {}",
            format!("{:?}", r.axis).to_lowercase(),
            p.weighting.name(),
            p.aw_m_s2,
            p.rms_m_s2,
            p.mtvv_m_s2,
            p.vdv_m_s175,
            p.crest_factor,
            match p.method {
                ridelab::comfort::WeightingMethod::TimeDomain => "time-domain filter",
                ridelab::comfort::WeightingMethod::FrequencyDomain => "frequency domain (exact W(f))",
            }
        );
        for w in &p.warnings {
            let _ = writeln!(o, "      warning: {w}");
        }
    }
    let _ = writeln!(o, "units: m/s² (VDV m/s^1.75)");
    let _ = writeln!(
        o,
        "vibration total value: comfort {:.4}, health {:.4} m/s²",
        a.vibration_total_value_comfort_m_s2, a.vibration_total_value_health_m_s2
    );
    let _ = writeln!(o, "comfort reaction (Annex C): {}", a.comfort.join(" / "));
    let e = &a.daily_exposure;
    let _ = writeln!(
        o,
        "daily exposure {} h → A(8) = {:.4} m/s² (EU 2002/44/EC action {} / limit {}){}",
        e.exposure_h,
        e.a8_m_s2,
        e.action_value_m_s2,
        e.limit_value_m_s2,
        if e.above_limit {
            ": ABOVE THE LIMIT VALUE"
        } else if e.above_action {
            ": above the action value"
        } else {
            ""
        }
    );
    if let Some(f) = &a.fdp {
        let _ = writeln!(
            o,
            "withdrawn ISO 2631 {} {} h boundary: largest band ratio {:.3} at {} Hz; exceeded in {} band(s)",
            boundary_name(f.boundary),
            f.exposure_h,
            f.max_ratio,
            f.max_ratio_freq_hz,
            f.exceeded_bands_hz.len()
        );
        let _ = writeln!(o, "  ({})", f.source);
    }
    o
}

/// The weighting factor at the nominal one-third-octave frequencies, and a plot of |W(f)|.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  ridelab weighting Wk\n  ridelab weighting Wd --json --out results/")]
pub struct WeightingArgs {
    /// Wk, Wd, Wf, Wc, We, Wj or Wb.
    #[arg(value_parser = parse_weighting)]
    name: Weighting,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run_weighting(args: WeightingArgs) -> Result<()> {
    let w = args.name;
    let (lo, hi) = if w == Weighting::Wf { (0.02, 4.0) } else { (0.1, 400.0) };
    let rows: Vec<(f64, f64)> = nominal_third_octaves()
        .into_iter()
        .filter(|&(_, f)| f >= lo && f <= hi)
        .map(|(_, f)| (f, w.factor(f)))
        .collect();
    if let Some(dir) = args.output.dir()? {
        write_csv(
            &dir.join(format!("weighting_{}.csv", w.name())),
            &["freq_hz", "factor"],
            rows.iter().map(|&(f, k)| vec![f, k]),
        )?;
        let curve: Vec<(f64, f64)> =
            (0..=400).map(|i| lo * (hi / lo).powf(i as f64 / 400.0)).map(|f| (f, w.factor(f))).collect();
        Figure::new(format!("ISO 2631-1 frequency weighting {}", w.name()), "frequency (Hz)", "|W(f)|")
            .log_x()
            .log_y()
            .with(Series::line("analog |W(f)|", curve))
            .with(Series::markers("nominal one-third-octave frequencies", rows.clone()))
            .save(dir, &format!("weighting_{}", w.name()))?;
    }
    let summary = json!({
        "weighting": w,
        "freq_hz": rows.iter().map(|r| r.0).collect::<Vec<_>>(),
        "factor": rows.iter().map(|r| r.1).collect::<Vec<_>>(),
    });
    args.output.finish(&summary, || {
        let mut o = format!("{:>10} {:>10}\n", "f (Hz)", w.name());
        for (f, k) in &rows {
            let _ = writeln!(o, "{f:>10} {k:>10.4}");
        }
        o
    })
}
