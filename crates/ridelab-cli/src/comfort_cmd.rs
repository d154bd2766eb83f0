//! `ridelab comfort` and `ridelab weighting`: ISO 2631 evaluation of measured accelerations.

use crate::common::{write_csv, OutputArgs};
use crate::plot::{Figure, Series};
use anyhow::{anyhow, bail, Result};
use ridelab::comfort::assess::{Assessment, Axis};
use ridelab::comfort::fdp::Boundary;
use ridelab::comfort::{EuExposure, Sex, SpineDose, SpinePerson, Weighting};
use ridelab::table_file::Table;
use ridelab_app::commands::comfort::{Comfort, ComfortRecord};
use ridelab_app::commands::weighting::WeightingTable;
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

/// Evaluate a measured (or simulated) acceleration per ISO 2631-1, and per ISO 2631-5 for shocks.
#[derive(clap::Args, Debug)]
#[command(after_help = "FILE is a CSV with a header row: `time_s` (uniformly sampled) and one to three of \
`accel_x_m_s2`, `accel_y_m_s2`, `accel_z_m_s2` (or any column named with --column). Axes take the seat-surface \
weightings (x, y: Wd; z: Wk) unless --weighting is given with a single axis or column.\n\n\
A working day of several partial exposures: give each record as FILE.csv:HOURS; A(8) = (Σ a_w²·T/8 h)^½ and the daily \
VDV = (Σ VDV⁴·T/t_meas)^¼ (ISO 2631-1, EU 2002/44/EC) are judged against the action and limit values \
(0.5 / 1.15 m/s², 9.1 / 21 m/s^1.75) and the ISO 2631-1 Annex B caution zone; the table and plots are of the first \
record. --iso2631-5 adds the spine dose of ISO 2631-5:2018 (for records with shocks) and, with --start-age, --years \
and --days-per-year, the Annex C risk factor R and the probability of injury.\n\n\
Examples:\n  ridelab comfort cushion.csv\n  ridelab comfort cab.csv --axis z --weighting Wk --exposure-h 6 --json\n  \
ridelab comfort haul.csv:5 loading.csv:2.5 --json\n  \
ridelab comfort bumps.csv --iso2631-5 --exposure-h 8 --sex male --start-age 20 --years 30 --days-per-year 240\n  \
ridelab comfort run.csv --column accel_m_s2 --out results/comfort")]
pub struct ComfortArgs {
    /// The CSV file, or FILE.csv:HOURS for each part of a working day.
    #[arg(required = true, num_args = 1.., value_name = "FILE[:HOURS]")]
    files: Vec<String>,
    /// Weighting of the single axis or column: Wk, Wd, Wf, Wc, We, Wj or Wb.
    #[arg(long, value_parser = parse_weighting)]
    weighting: Option<Weighting>,
    /// Evaluate only this axis (x, y or z).
    #[arg(long, value_parser = parse_axis)]
    axis: Option<Axis>,
    /// Evaluate this column as the vertical (z) axis instead of accel_*_m_s2.
    #[arg(long, value_name = "NAME")]
    column: Option<String>,
    /// Daily exposure to a single record, hours (default 8; several records take FILE:HOURS).
    #[arg(long, value_name = "H", allow_hyphen_values = true)]
    exposure_h: Option<f64>,
    /// Exposure time of the withdrawn ISO 2631 boundary, hours: 8, 4, 2.5, 1, 0.4167, 0.2667 or 0.01667.
    #[arg(long, value_name = "H", default_value_t = 1.0, allow_hyphen_values = true)]
    fdp_exposure_h: f64,
    /// Which withdrawn boundary: fdp, exposure-limit (×2) or reduced-comfort (÷3.15).
    #[arg(long, value_parser = parse_boundary, default_value = "fdp")]
    fdp_boundary: Boundary,
    /// ISO 2631-5:2018: the lumbar spine's acceleration dose D_z, the daily dose and stress.
    #[arg(long = "iso2631-5")]
    iso2631_5: bool,
    /// The person of ISO 2631-5 Annex C: male or female (m_z, S_age, α, β).
    #[arg(long, value_parser = parse_sex, default_value = "male")]
    sex: Sex,
    /// Age at the start of the exposure, years (Annex C's b; with --years and --days-per-year).
    #[arg(long, value_name = "Y", allow_hyphen_values = true)]
    start_age: Option<f64>,
    /// Years of exposure (Annex C's n).
    #[arg(long, value_name = "N")]
    years: Option<u32>,
    /// Exposure days a year (Annex C's N).
    #[arg(long, value_name = "D", allow_hyphen_values = true)]
    days_per_year: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

fn parse_sex(s: &str) -> std::result::Result<Sex, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

/// `FILE` or `FILE:HOURS`: the hours after the last colon when they are a number.
fn split_hours(entry: &str) -> Result<(PathBuf, Option<f64>)> {
    if let Some((path, hours)) = entry.rsplit_once(':') {
        if let Ok(h) = hours.parse::<f64>() {
            if !(h.is_finite() && h > 0.0) {
                bail!("{entry}: the exposure hours must be > 0, got {hours}");
            }
            return Ok((PathBuf::from(path), Some(h)));
        }
    }
    Ok((PathBuf::from(entry), None))
}

/// The records with their daily hours.
fn records(args: &ComfortArgs) -> Result<Vec<(PathBuf, f64)>> {
    let parsed = args.files.iter().map(|f| split_hours(f)).collect::<Result<Vec<_>>>()?;
    if let [(path, hours)] = parsed.as_slice() {
        if hours.is_some() && args.exposure_h.is_some() {
            bail!("give the exposure either as FILE:HOURS or with --exposure-h, not both");
        }
        let h = hours.or(args.exposure_h).unwrap_or(8.0);
        if !(h.is_finite() && h > 0.0) {
            bail!("--exposure-h: must be > 0, got {h}");
        }
        return Ok(vec![(path.clone(), h)]);
    }
    if args.exposure_h.is_some() {
        bail!("--exposure-h applies to a single record: give each of several as FILE.csv:HOURS");
    }
    parsed
        .into_iter()
        .map(|(p, h)| {
            h.map(|h| (p.clone(), h))
                .ok_or_else(|| anyhow!("{}: give its daily hours as {}:HOURS", p.display(), p.display()))
        })
        .collect()
}

/// The Annex C person, when any of its flags is given (then all are needed).
fn person(args: &ComfortArgs) -> Result<Option<SpinePerson>> {
    match (args.start_age, args.years, args.days_per_year) {
        (None, None, None) => Ok(None),
        (Some(b), Some(n), Some(d)) => {
            Ok(Some(SpinePerson { sex: args.sex, start_age_y: b, years: n, days_per_year: d }))
        }
        _ => bail!("the ISO 2631-5 risk factor needs all of --start-age, --years and --days-per-year"),
    }
}

/// One record's axes: (axis, samples, weighting).
fn axes<'t>(table: &'t Table, args: &ComfortArgs) -> Result<Vec<(Axis, &'t [f64], Weighting)>> {
    let mut axes: Vec<(Axis, &[f64], Weighting)> = Vec::new();
    if let Some(col) = &args.column {
        axes.push((Axis::Z, table.column(col)?, args.weighting.unwrap_or(Weighting::Wk)));
        return Ok(axes);
    }
    for (axis, name) in [(Axis::X, "accel_x_m_s2"), (Axis::Y, "accel_y_m_s2"), (Axis::Z, "accel_z_m_s2")] {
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
    Ok(axes)
}

pub fn run_comfort(args: ComfortArgs) -> Result<()> {
    let tables = records(&args)?
        .into_iter()
        .map(|(path, hours)| Ok((Table::read(&path)?, path, hours)))
        .collect::<Result<Vec<_>>>()?;
    let records = tables
        .iter()
        .map(|(table, path, hours)| {
            Ok(ComfortRecord {
                source: path.display().to_string(),
                exposure_h: *hours,
                sample_rate_hz: table.uniform_rate("time_s")?,
                axes: axes(table, &args)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let spine = if args.iso2631_5 {
        Some((args.sex, person(&args)?))
    } else {
        if person(&args)?.is_some() {
            bail!("--start-age, --years and --days-per-year belong to --iso2631-5");
        }
        None
    };
    let report =
        Comfort { records, fdp_exposure_h: args.fdp_exposure_h, fdp_boundary: args.fdp_boundary, spine }
            .run()?;
    let (records, day, spine) = (&report.records, &report.day, &report.spine);
    let (a, fs) = (&records[0].assessment, records[0].sample_rate_hz);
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
    args.output.finish(&report, || {
        let mut o = table_text(a, fs, day);
        if records.len() > 1 {
            for r in records {
                let p = &r.assessment.exposure_part;
                let _ = writeln!(
                    o,
                    "  part {}: {} h at a_w {:.4} m/s², VDV {:.4} m/s^1.75 over {:.1} s",
                    r.source, p.exposure_h, p.aw_m_s2, p.vdv_m_s175, p.measured_s
                );
            }
        }
        if let Some(d) = spine {
            o.push_str(&spine_text(d));
        }
        o
    })
}

fn spine_text(d: &SpineDose) -> String {
    let dz = match (d.dz_m_s2, &d.records_dz_m_s2[..]) {
        (Some(dz), _) => format!("D_z {dz:.4} m/s²"),
        (None, parts) => {
            let each: Vec<String> = parts.iter().map(|v| format!("{v:.4}")).collect();
            format!("D_z of the records {} m/s²", each.join(", "))
        }
    };
    let mut o = format!(
        "ISO 2631-5:2018: {dz} ({} peaks, largest {:.3} m/s²), D_zd {:.4} m/s² for {} h, S_d {:.4} MPa ({:?})\n",
        d.peaks, d.peak_m_s2, d.dzd_m_s2, d.exposure_h, d.sd_mpa, d.sex
    );
    if let (Some(r), Some(p)) = (d.r_factor, d.injury_probability) {
        let _ = writeln!(o, "  Annex C: R = {r:.4}, probability of injury {:.2} %", 100.0 * p);
    }
    o
}

fn boundary_name(b: Boundary) -> &'static str {
    match b {
        Boundary::Fdp => "FDP",
        Boundary::ExposureLimit => "exposure limit",
        Boundary::ReducedComfort => "reduced comfort",
    }
}

fn table_text(a: &Assessment, fs: f64, e: &EuExposure) -> String {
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
    let verdict = |above_limit: bool, above_action: bool| {
        if above_limit {
            ": ABOVE THE LIMIT VALUE"
        } else if above_action {
            ": above the action value"
        } else {
            ""
        }
    };
    let _ = writeln!(
        o,
        "daily exposure {} h → A(8) = {:.4} m/s² (EU 2002/44/EC action {} / limit {}){}",
        e.exposure_h,
        e.a8_m_s2,
        e.action_value_m_s2,
        e.limit_value_m_s2,
        verdict(e.above_limit, e.above_action)
    );
    let _ = writeln!(
        o,
        "  daily VDV = {:.4} m/s^1.75 (action {} / limit {}){}; ISO 2631-1 Annex B caution zone: {:?} (A(8)), {:?} (VDV)",
        e.vdv_day_m_s175,
        e.vdv_action_value_m_s175,
        e.vdv_limit_value_m_s175,
        verdict(e.vdv_above_limit, e.vdv_above_action),
        e.hgcz,
        e.hgcz_vdv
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
    let report = WeightingTable { weighting: args.name }.run();
    let (w, (lo, hi), rows) = (report.weighting, report.band_hz, &report.rows);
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
    args.output.finish(&report, || {
        let mut o = format!("{:>10} {:>10}\n", "f (Hz)", w.name());
        for (f, k) in rows {
            let _ = writeln!(o, "{f:>10} {k:>10.4}");
        }
        o
    })
}
