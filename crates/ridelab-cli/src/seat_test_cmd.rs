//! `ridelab seat-test`: SEAT and the damping test of the seat-test standards.

use crate::common::{write_columns, ControlArgs, OutputArgs, ScenarioArgs};
use crate::plot::{points, Figure, Series};
use anyhow::Result;
use ridelab::experiments::seat_test::{Acceptance, SeatTestResult};
use ridelab::test_input::SpectralClass;
use ridelab_app::commands::seat_test::SeatTest;
use std::fmt::Write;

fn parse_class(s: &str) -> std::result::Result<SpectralClass, String> {
    SpectralClass::by_name(s).map_err(|e| e.to_string())
}

/// SEAT (ISO 10326-1) on a class's test input for the light and heavy test persons, three seeded
/// runs each, and the damping test at resonance (ISO 7096 5.5; 5.5.3 with the control operating).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "The seat stands on a platform that replays the class's test signal (see `ridelab spectrum`); \
SEAT = a_w(cushion)/a_w(platform) with Wk, for seat_test.light_mass_kg and seat_test.heavy_mass_kg (55 and 98 kg: \
the test persons of ISO 7096 / ISO 10326-1) as the occupant's mass, seat_test.runs runs with the seeds --seed, \
--seed + 1, …, checked against the ±5 % rule of the runs. Beside each mass: the passive seat and the linear \
prediction from the PSD. The damping test loads the seat with a 75 kg inert mass and sweeps a sine over 0.5-2 × its \
resonance at 40 % of the seat's stroke. --driver-mass KG runs one test person of that mass instead of the two. \
The standards' acceptance values are not public here: give them with \
--seat-limit and --damping-limit to print pass/fail.\n\nExamples:\n  ridelab seat-test --class EM3\n  \
ridelab seat-test --class EM3 --controller skyhook --json\n  \
ridelab seat-test --class EM6 --occupant wan-schimmels --driver-mass 75 --seat-limit 0.8 --out results/em6"
)]
pub struct Args {
    /// The input class: EM1..EM9, IT1..IT4 or AG1..AG3.
    #[arg(long, value_parser = parse_class)]
    class: SpectralClass,
    #[command(flatten)]
    scenario: ScenarioArgs,
    #[command(flatten)]
    control: ControlArgs,
    /// Length of each run, s (overrides seat_test.duration_s).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    /// Seed of the first run (default ride.seed).
    #[arg(long)]
    seed: Option<u64>,
    /// Acceptance value of SEAT: every test person's SEAT must not exceed it.
    #[arg(long, value_name = "SEAT", allow_hyphen_values = true)]
    seat_limit: Option<f64>,
    /// Acceptance value of the damping test's peak transmissibility.
    #[arg(long, value_name = "H", allow_hyphen_values = true)]
    damping_limit: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let report = SeatTest {
        class: args.class,
        control: args.control.request(),
        duration_s: args.duration,
        seed: args.seed,
        seat_limit: args.seat_limit,
        damping_limit: args.damping_limit,
    }
    .run(&args.scenario.input()?)?;
    if let Some(dir) = args.output.dir()? {
        write(dir, &report.result)?;
    }
    args.output.finish(&report, || table(&report.result, &report.acceptance))
}

fn write(dir: &std::path::Path, r: &SeatTestResult) -> Result<()> {
    let mut mass = Vec::new();
    let mut run = Vec::new();
    let (mut chosen, mut passive) = (Vec::new(), Vec::new());
    for m in &r.masses {
        for (i, v) in m.seat.runs.iter().enumerate() {
            mass.push(m.driver_mass_kg);
            run.push(i as f64 + 1.0);
            chosen.push(*v);
            passive.push(m.passive.as_ref().map_or(*v, |p| p.runs[i]));
        }
    }
    write_columns(
        &dir.join("seat_runs.csv"),
        &[("driver_mass_kg", &mass), ("run", &run), ("seat", &chosen), ("passive_seat", &passive)],
    )?;
    let mut fig = Figure::new(
        format!("SEAT on {} ({})", r.input.class, r.controller),
        "test person (kg)",
        "SEAT = a_w(cushion)/a_w(platform)",
    )
    .with(Series::markers(format!("{} runs", r.controller), points(&mass, &chosen)))
    .with(Series::markers(
        "linear passive prediction",
        r.masses.iter().map(|m| (m.driver_mass_kg, m.seat_value_linear_prediction)).collect(),
    ));
    if r.masses.iter().any(|m| m.passive.is_some()) {
        fig = fig.with(Series::markers("passive runs", points(&mass, &passive)));
    }
    fig.save(dir, "seat")?;
    let d = &r.damping_test;
    let mut cols: Vec<(&str, &[f64])> =
        vec![("freq_hz", &d.curve.freq_hz), ("acceleration_ratio", &d.curve.acceleration)];
    if let Some(p) = &d.passive {
        cols.push(("passive_acceleration_ratio", &p.acceleration));
    }
    write_columns(&dir.join("damping_test.csv"), &cols)?;
    let mut fig = Figure::new(
        format!("Damping test, {} kg inert mass, ±{:.1} mm", d.mass_kg, 1000.0 * d.amplitude_m),
        "frequency (Hz)",
        "|q̈2|/|q̈0|",
    )
    .log_x()
    .with(Series::line(r.controller.clone(), points(&d.curve.freq_hz, &d.curve.acceleration)));
    if let Some(p) = &d.passive {
        fig = fig.with(Series::line("passive", points(&p.freq_hz, &p.acceleration)));
    }
    fig.save(dir, "damping_test")?;
    Ok(())
}

fn table(r: &SeatTestResult, a: &Acceptance) -> String {
    let mut o = String::new();
    let i = &r.input;
    let _ = writeln!(
        o,
        "{} input: band r.m.s. {:.4} m/s², a_w {:.4} m/s², {} runs of {} s (seeds {:?}), platform stroke {:.4} m",
        i.class,
        i.rms_m_s2,
        i.aw_m_s2,
        i.seeds.len(),
        i.duration_s,
        i.seeds,
        i.stroke_m
    );
    let _ = writeln!(o, "controller {}, occupant {}", r.controller, r.occupant);
    let _ = writeln!(
        o,
        "{:>8} {:>8} {:>8} {:>8} {:>10} {:>10} {:>8}  runs",
        "mass kg", "SEAT", "passive", "linear", "±5 % ok", "travel m", "stops"
    );
    for m in &r.masses {
        let _ = writeln!(
            o,
            "{:>8.1} {:>8.4} {:>8} {:>8.4} {:>10} {:>10.4} {:>8}  {}",
            m.driver_mass_kg,
            m.seat.seat_value,
            m.passive.as_ref().map_or("-".into(), |p| format!("{:.4}", p.seat_value)),
            m.seat_value_linear_prediction,
            if m.seat.runs_within_tolerance { "yes" } else { "NO" },
            m.seat.max_travel_m,
            m.seat.end_stop_hits,
            m.seat.runs.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join(" ")
        );
    }
    if r.masses.iter().any(|m| m.seat.end_stop_hits > 0) {
        let _ = writeln!(o, "note: the travel reached the end stops, which are counted, not modelled");
    }
    let verdict = |pass: bool| if pass { "PASS" } else { "FAIL" };
    if let (Some(l), Some(pass)) = (a.seat_limit, a.seat_pass) {
        let _ = writeln!(o, "SEAT limit {l}: {}", verdict(pass));
    }
    let d = &r.damping_test;
    let _ = writeln!(
        o,
        "damping test ({} kg, ±{:.1} mm, linear resonance {:.3} Hz): peak {:.4} at {:.3} Hz{}",
        d.mass_kg,
        1000.0 * d.amplitude_m,
        d.linear_resonance_hz,
        d.peak_transmissibility,
        d.peak_hz,
        d.passive.as_ref().map_or(String::new(), |p| format!(
            "; passive {:.4} at {:.3} Hz",
            p.peak_transmissibility, p.peak_hz
        ))
    );
    if let (Some(l), Some(pass)) = (a.damping_limit, a.damping_pass) {
        let _ = writeln!(o, "damping limit {l}: {}", verdict(pass));
    }
    o
}
