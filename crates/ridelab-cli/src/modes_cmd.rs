//! `ridelab modes`.

use crate::common::{write_csv, OutputArgs, ScenarioArgs};
use anyhow::Result;
use ridelab::experiments::modes::{ModesReport, TruckModes};
use ridelab::linear::Mode;
use ridelab_app::commands::modes::Modes;
use std::fmt::Write;

/// Natural frequencies and damping of the seat and the truck (field off).
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  ridelab modes\n  ridelab modes --driver-mass 65 --json\n  \
                        ridelab modes --out results/   # also writes the passive transmissibility CSV")]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Actual driver mass on the seat, kg (overrides seat.driver_mass_kg).
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    driver_mass: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

pub fn run(args: Args) -> Result<()> {
    let report = Modes { driver_mass_kg: args.driver_mass }.run(&args.scenario.input()?)?;
    if let Some(dir) = args.output.dir()? {
        let rows = (0..=400).map(|i| {
            let f = 0.1 * 1000f64.powf(i as f64 / 400.0);
            let h = report.seat.transmissibility(f);
            vec![f, h.norm(), h.arg().to_degrees()]
        });
        write_csv(
            &dir.join("seat_transmissibility_passive.csv"),
            &["freq_hz", "displacement_ratio", "phase_deg"],
            rows,
        )?;
    }
    args.output.finish(&report, || table(&report.result))
}

fn mode_lines(out: &mut String, modes: &[Mode]) {
    for m in modes {
        if m.oscillatory {
            let _ = writeln!(out, "    {:9.3} Hz   ζ = {:6.3}", m.freq_hz, m.damping_ratio);
        } else {
            let _ = writeln!(out, "    real pole at {:.3} 1/s (corner {:.3} Hz)", m.re, m.freq_hz);
        }
    }
}

fn truck_lines(out: &mut String, name: &str, t: &TruckModes) {
    let _ = writeln!(out, "{name} ({} coupling)", t.coupling);
    let f: Vec<String> = t.undamped_freqs_hz.iter().map(|f| format!("{f:.3}")).collect();
    let _ = writeln!(out, "  undamped natural frequencies, Hz: {}", f.join(", "));
    let _ = writeln!(out, "  damped modes:");
    mode_lines(out, &t.modes);
}

fn table(r: &ModesReport) -> String {
    let mut out = String::new();
    let s = &r.seat;
    let _ = writeln!(out, "Seat suspension, driver mass {} kg, field off", s.driver_mass_kg);
    let f: Vec<String> = s.undamped_freqs_hz.iter().map(|f| format!("{f:.3}")).collect();
    let _ = writeln!(out, "  undamped natural frequencies, Hz: {}", f.join(", "));
    let _ = writeln!(out, "  damped modes:");
    mode_lines(&mut out, &s.modes);
    let _ = writeln!(
        out,
        "  passive transmissibility |q2/q0| peak: {:.3} at {:.3} Hz",
        s.transmissibility_peak.value, s.transmissibility_peak.freq_hz
    );
    let _ = writeln!(
        out,
        "  paper: natural frequency {} Hz; rigid-cushion 1-DOF value √(k1/(m1+m2))/2π = {:.3} Hz",
        s.paper_natural_freq_hz, s.rigid_cushion_freq_hz
    );
    truck_lines(&mut out, "Truck", &r.truck);
    truck_lines(&mut out, "Truck, for comparison", &r.truck_two_way);
    let _ = writeln!(out, "RK4 step {} s; largest stable step {:.3e} s", r.dt_s, r.max_stable_dt_s);
    out
}
