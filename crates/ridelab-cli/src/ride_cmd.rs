//! `ridelab ride`: the truck ride on a road, judged against ISO 2631 (Fig. 11).

use crate::common::{write_columns, ControlArgs, OutputArgs, RoadArgs, ScenarioArgs};
use crate::plot::{Figure, Series};
use anyhow::{bail, Result};
use ridelab::comfort::fdp::{Boundary, FdpLimit};
use ridelab::control::ControllerKind;
use ridelab::ride::{RideConfig, RideResult, RideSummary};
use ridelab::road::{MeasuredProfile, RoadSpec};
use ridelab::table_file::Table;
use ridelab_app::commands::ride::Ride;
use std::fmt::Write;
use std::path::Path;

/// Drive the truck with the seat over a road and evaluate the cushion acceleration.
#[derive(clap::Args, Debug)]
#[command(after_help = "Roads: asphalt and paved (the paper's Gaussian roads: exponential correlation, \
roughness α, variance σ², each with the paper's speed), iso8608:A..H (ISO 8608 class, spatial PSD in cycles/m \
with the class's geometric-mean Gd(n0) at n0 = 0.1 cycles/m, sum of sinusoids with random phases over \
0.011-2.83 cycles/m), sine:AMP_M:WAVELENGTH_M, step:HEIGHT_M, bump:HEIGHT_M:LENGTH_M (half-sine), \
haversine:HEIGHT_M:LENGTH_M, pothole:DEPTH_M:LENGTH_M, file:PATH (CSV with distance_m,elevation_m).\n\n\
The FDP limit drawn over the PSD is the withdrawn ISO 2631 fatigue-decreased proficiency boundary (commonly quoted \
values; no public copy of the table was found).\n\nExamples:\n  ridelab ride --road asphalt --controller smc --compare passive\n  \
ridelab ride --road paved --driver-mass 65 --duration 120 --seed 7 --out results/paved --json\n  \
ridelab ride --road asphalt --controller passive --prediction --json   # beside the frequency-domain prediction\n  \
ridelab ride --road iso8608:C --speed 15 --controller skyhook")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    #[command(flatten)]
    ride: RoadArgs,
    /// A second controller on the same road, for the comparison plot and block.
    #[arg(long, value_name = "NAME", value_parser = |s: &str| s.parse::<ControllerKind>().map_err(|e| e.to_string()))]
    compare: Option<ControllerKind>,
    /// The y-range of the PSD plot, (m/s²)²/Hz, as LO:HI (default: five decades below the largest value).
    #[arg(long, value_name = "LO:HI", value_parser = parse_range)]
    psd_range: Option<(f64, f64)>,
    /// Keep every N-th step in history_CONTROLLER.csv (with --out). Default 1: every step, the full
    /// rate ISO 2631 analysis needs (Wk reaches 80 Hz); N > 1 keeps 1/(N·dt) samples a second and
    /// loses everything above half of that; 0 writes no history.
    #[arg(long, value_name = "N")]
    history: Option<usize>,
    /// Add `passive_prediction_rms_m_s2`: the passive linear seat's cushion r.m.s. on the paper's
    /// Gaussian roads from the frequency domain (20 000 frequencies, ≈ 45 ms), a check of the ride.
    #[arg(long)]
    prediction: bool,
    #[command(flatten)]
    output: OutputArgs,
}

fn parse_range(s: &str) -> std::result::Result<(f64, f64), String> {
    let bad = || format!("--psd-range must be LO:HI with 0 < LO < HI, got \"{s}\"");
    let (a, b) = s.split_once(':').ok_or_else(bad)?;
    let (lo, hi): (f64, f64) = (a.trim().parse().map_err(|_| bad())?, b.trim().parse().map_err(|_| bad())?);
    if lo > 0.0 && hi > lo && hi.is_finite() {
        Ok((lo, hi))
    } else {
        Err(bad())
    }
}

/// Loads `file:PATH` roads.
pub fn load_profile(spec: &RoadSpec) -> Result<Option<MeasuredProfile>> {
    let RoadSpec::File(path) = spec else { return Ok(None) };
    let t = Table::read(Path::new(path))?;
    let (d, z) = (t.column("distance_m")?.to_vec(), t.column("elevation_m")?.to_vec());
    if d.len() < 2 {
        bail!("{}: a profile needs at least 2 rows", t.path);
    }
    for i in 1..d.len() {
        if d[i] <= d[i - 1] {
            bail!("{}:{}: distance_m does not increase ({} after {})", t.path, t.line_of(i), d[i], d[i - 1]);
        }
    }
    Ok(Some(MeasuredProfile { distance_m: d, elevation_m: z }))
}

pub fn run(args: Args) -> Result<()> {
    let history = args.output.out.as_ref().map(|_| args.history.unwrap_or(1));
    let report = Ride {
        control: args.control.request(),
        road: args.ride.request(),
        compare: args.compare,
        history_decimation: history,
        prediction: args.prediction,
    }
    .run(&args.scenario.input()?, &|spec| load_profile(spec).map_err(|e| format!("{e:#}")))?;
    let (main, other) = (&report.main, report.compare.as_ref());
    if let Some(dir) = args.output.dir()? {
        write_outputs(dir, &report.config, main, other, args.psd_range)?;
    }
    args.output.finish(&report, || table(&main.summary, other.map(|o| &o.summary)))
}

pub fn write_outputs(
    dir: &Path,
    cfg: &RideConfig,
    main: &RideResult,
    other: Option<&RideResult>,
    psd_range: Option<(f64, f64)>,
) -> Result<()> {
    let limit = FdpLimit::new(cfg.fdp_exposure_h, Boundary::Fdp)?;
    let conv = cfg.fdp_psd_conversion;
    let f = &main.cushion_psd.freq_hz;
    let lim: Vec<f64> = f.iter().map(|&f| limit.psd_limit(f, conv).unwrap_or(f64::NAN)).collect();
    let name = |r: &RideResult| format!("{}_cushion_psd_m2_s4_hz", r.summary.controller);
    let (n_main, n_other) = (name(main), other.map(name).unwrap_or_default());
    let mut cols: Vec<(&str, &[f64])> = vec![("freq_hz", f), (&n_main, &main.cushion_psd.density)];
    if let Some(o) = other {
        cols.push((&n_other, &o.cushion_psd.density));
    }
    cols.push(("fdp_limit_m2_s4_hz", &lim));
    write_columns(&dir.join("cushion_psd.csv"), &cols)?;
    let pts = |r: &RideResult| -> Vec<(f64, f64)> {
        r.cushion_psd
            .freq_hz
            .iter()
            .zip(&r.cushion_psd.density)
            .filter(|(f, _)| **f >= 0.5 && **f <= 80.0)
            .map(|(a, b)| (*a, *b))
            .collect()
    };
    let s = &main.summary;
    // The band that matters unless given: from five decades below the largest PSD value to twice the
    // larger of that value and the limit's lowest point in the plotted band (where the limit bites).
    let top = std::iter::once(main).chain(other).flat_map(pts).map(|p| p.1).fold(0.0, f64::max);
    let in_band = f.iter().zip(&lim).filter(|(f, l)| (0.5..=80.0).contains(*f) && l.is_finite());
    let lim_low = in_band.map(|(_, l)| *l).fold(f64::INFINITY, f64::min);
    let hi = 2.0 * if lim_low.is_finite() { top.max(lim_low) } else { top };
    let (lo, hi) = psd_range.unwrap_or((top * 1e-5, hi));
    let mut fig = Figure::new(
        format!(
            "Cushion acceleration PSD, {} at {} m/s, driver {} kg (Fig. 11)",
            s.road.spec, s.road.speed_m_s, s.driver_mass_kg
        ),
        "frequency (Hz)",
        "acceleration PSD ((m/s²)²/Hz)",
    )
    .log_x()
    .log_y()
    .y_within(lo, hi);
    if let Some(o) = other {
        fig = fig.with(Series::line(o.summary.controller.to_string(), pts(o)));
    }
    fig = fig.with(Series::line(s.controller.to_string(), pts(main)));
    let lim_pts: Vec<(f64, f64)> = (0..=200)
        .map(|i| 10f64.powf(i as f64 / 100.0 * 1.903))
        .filter_map(|f| limit.psd_limit(f, conv).map(|l| (f, l)))
        .collect();
    fig = fig.with(Series::line(format!("ISO 2631 FDP {} h limit (withdrawn)", cfg.fdp_exposure_h), lim_pts));
    fig.save(dir, "cushion_psd")?;
    for r in std::iter::once(main).chain(other) {
        if let Some(h) = &r.history {
            write_columns(&dir.join(format!("history_{}.csv", r.summary.controller)), &h.columns())?;
        }
    }
    Ok(())
}

fn table(s: &RideSummary, other: Option<&RideSummary>) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Ride: {} at {} m/s, {} s, seed {}, driver {} kg",
        s.road.spec, s.road.speed_m_s, s.duration_s, s.seed, s.driver_mass_kg
    );
    let _ = writeln!(
        o,
        "{:>14} {:>9} {:>9} {:>10} {:>9} {:>9} {:>6} {:>9} {:>9}",
        "controller", "a_w", "r.m.s.", "VDV", "floor a_w", "travel", "hits", "cmd rms", "FDP ratio"
    );
    for r in std::iter::once(s).chain(other) {
        let _ = writeln!(
            o,
            "{:>14} {:>9.4} {:>9.4} {:>10.4} {:>9.4} {:>9.5} {:>6} {:>9.3} {:>9.3}",
            r.controller.to_string(),
            r.cushion.aw_m_s2,
            r.cushion.rms_m_s2,
            r.cushion.vdv_m_s175,
            r.floor.aw_m_s2,
            r.travel.rms_m,
            r.travel.end_stop_hits,
            r.command.rms,
            r.fdp_1h.max_ratio
        );
    }
    let _ = writeln!(o, "units: m/s² (VDV m/s^1.75), travel r.m.s. m, command {} ({}); FDP ratio = max PSD/limit over 1-80 Hz at {} h", s.command.signal.name, s.command.signal.unit, s.fdp_1h.exposure_h);
    let expected = match s.road.expected_variance_m2 {
        Some(v) => format!("the road's σ² {v:.3e} m²"),
        None => "not one of the paper's Gaussian roads".to_string(),
    };
    let _ = writeln!(o, "road sample variance {:.3e} m² ({expected})", s.road.sample_variance_m2);
    for r in std::iter::once(s).chain(other) {
        let h = &r.hours_to;
        let _ = writeln!(
            o,
            "{}: hours a day of this ride to the EU 2002/44/EC values: A(8) action {:.1} h, limit {:.1} h; VDV action {:.1} h, limit {:.1} h",
            r.controller, h.a8_action_h, h.a8_limit_h, h.vdv_action_h, h.vdv_limit_h
        );
        if let Some(d) = &r.iso2631_5 {
            let _ = writeln!(
                o,
                "{}: ISO 2631-5 D_z {:.4} m/s² ({} peaks), D_zd {:.4} m/s² for 8 h, S_d {:.4} MPa (male){}",
                r.controller,
                d.dose.dz_m_s2.unwrap_or(f64::NAN),
                d.dose.peaks,
                d.dose.dzd_m_s2,
                d.dose.sd_mpa,
                if d.travel_reached_end_stops {
                    "; the travel reached the end stops, which are counted, not modelled: the dose lacks their shocks"
                } else {
                    ""
                }
            );
        }
    }
    o
}
