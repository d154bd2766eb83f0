//! `ridelab fit`: scenario keys fitted to a measured seat test.

use crate::common::{print_stdout, write_file, OutputArgs};
use crate::validate_cmd::MeasuredArgs;
use anyhow::Result;
use ridelab::experiments::validation::Objective;
use ridelab::optimize::DesignVar;
use ridelab::table_file::Table;
use ridelab_app::commands::fit::{Fit, FitReport};
use ridelab_app::Input;
use std::fmt::Write;
use std::path::PathBuf;

/// Fit scenario keys to a measured seat test (bounded Levenberg-Marquardt), with standard errors.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "MEASURED.csv is as `ridelab validate` reads it. Each --fit KEY=LO:HI is a parameter: any real-valued \
key of `ridelab config` (seat.friction.force_n, damper.ce_ns_m, seat.k2_n_m, seat.end_stops.stiffness_n_m, ...), \
started from the scenario's value, which must lie within its bounds.\n\n\
--objective transmissibility (default): the complex H1 floor -> seat at every other coherent bin (bins two apart \
are nearly independent under Hann windows), each weighted by the inverse variance of the estimate, \
n_d·γ²/((1 - γ²)·|H|²). --objective time: the band-passed cushion acceleration sample by sample, its standard \
errors widened by the residuals' correlation length. Levenberg-Marquardt (MINPACK's, the levenberg-marquardt \
crate) in the transform p = lo + (hi - lo)(1 + sin θ)/2, which keeps every key within its bounds; --starts N more \
starts from a seeded Latin hypercube, the best kept. Standard errors and correlations from the Jacobian at the \
optimum scaled by the residual variance; a key at its bound, or in a direction the data cannot tell (a singular \
value below 1e-3 of the largest: two keys that act only as their sum), is flagged.\n\n\
--emit-toml FILE writes the fitted scenario; `ridelab validate MEASURED.csv --config FILE` shows the fit. --out \
writes summary.json and the validation files of the fitted scenario.\n\n\
Example:\n  ridelab fit examples/data/seat_test_measured.csv --controller passive --set seat.end_stops.model=hunt-crossley \
--set seat.end_stops.gap_m=0.02 --fit seat.friction.force_n=0:150 --fit damper.ce_ns_m=500:2500 --emit-toml results/fitted.toml"
)]
pub struct Args {
    #[command(flatten)]
    measured: MeasuredArgs,
    /// A key to fit and its bounds (repeatable).
    #[arg(long = "fit", value_name = "KEY=LO:HI", value_parser = fit_key, required = true)]
    fit: Vec<DesignVar>,
    /// The residuals: transmissibility or time.
    #[arg(long, value_name = "NAME", default_value = "transmissibility", value_parser = objective)]
    objective: Objective,
    /// Starts beyond the scenario's values, from a seeded Latin hypercube within the bounds.
    #[arg(long, value_name = "N", default_value_t = 0)]
    starts: usize,
    /// The seed of the starts.
    #[arg(long, value_name = "SEED", default_value_t = 1)]
    seed: u64,
    /// Write the fitted scenario (TOML) to this file.
    #[arg(long, value_name = "FILE", value_parser = crate::common::writable_file)]
    emit_toml: Option<PathBuf>,
    #[command(flatten)]
    output: OutputArgs,
}

fn fit_key(s: &str) -> Result<DesignVar, String> {
    DesignVar::parse_for("--fit", s).map_err(|e| e.to_string())
}

fn objective(s: &str) -> Result<Objective, String> {
    s.parse().map_err(|e: ridelab::Error| e.to_string())
}

pub fn run(args: Args) -> Result<()> {
    let input = args.measured.scenario.input()?;
    let table = Table::read(&args.measured.input)?;
    let request = Fit {
        validate: args.measured.request(),
        keys: args.fit.clone(),
        objective: args.objective,
        starts: args.starts,
        seed: args.seed,
    };
    let report = request.run(&input, &table)?;
    let fitted_toml = report.to_toml(&args.measured.input.display().to_string());
    if let Some(path) = &args.emit_toml {
        write_file(path, fitted_toml.as_bytes())?;
    }
    if let Some(dir) = args.output.dir()? {
        let fitted = Input::new(report.fitted.clone(), ridelab_app::Caller::Cli);
        crate::validate_cmd::write(dir, &args.measured.request().run(&fitted, &table)?)?;
        write_file(&dir.join("fitted.toml"), fitted_toml.as_bytes())?;
    }
    if args.output.json || args.output.out.is_some() {
        return args.output.finish(&report, || text(&report));
    }
    print_stdout(&text(&report))
}

/// The fit as text.
fn text(r: &FitReport) -> String {
    let f = &r.result;
    let mut out = format!(
        "fit: {} keys, {} residuals, {} replays over {} starts ({}); residual {:.4e} -> {:.4e}\n",
        f.params.len(),
        f.residuals,
        f.evaluations,
        f.starts,
        f.termination,
        f.residual_before,
        f.residual_after
    );
    for p in &f.params {
        let flags = match (p.at_bound, p.identifiable) {
            (_, false) => "  NOT IDENTIFIABLE",
            (true, _) => "  AT ITS BOUND",
            _ => "",
        };
        let _ = writeln!(
            out,
            "  {} = {:.6} ± {:.3} (from {}, bounds {}:{}){flags}",
            p.key, p.value, p.stderr, p.start, p.lo, p.hi
        );
    }
    out
}
