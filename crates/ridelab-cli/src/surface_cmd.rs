//! `ridelab surface`.

use crate::common::{OutputArgs, ScenarioArgs};
use anyhow::{bail, Result};
use ridelab::experiments::surface::{PoleJson, SurfaceReport};
use ridelab_app::commands::surface::Surface;
use std::fmt::Write;

/// Design and analyse the sliding surface S = C·X (Eqs. 14-15).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "The paper says its printed C places the sliding poles at -10±10i, -60; this command \
designs C for those poles (eigenstructure assignment, C·B = 1) and shows the poles the printed C really gives.\n\n\
Examples:\n  ridelab surface\n  ridelab surface --poles \"-5+5i,-5-5i,-30\" --json\n  \
ridelab surface --c \"-1137.63,739.726,-20,-126.279\" --driver-mass 65"
)]
pub struct Args {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Desired sliding poles, 1/s, three of them, complex ones in conjugate pairs
    /// (overrides control.smc.poles).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    poles: Option<String>,
    /// A surface gradient to analyse and use, "c1,c2,c3,c4" (overrides control.smc.c and surface).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    c: Option<String>,
    /// Use the designed C instead of the printed one (control.smc.surface = "designed").
    #[arg(long)]
    design_surface: bool,
    /// Actual driver mass on the seat, kg, for the poles at that mass (overrides seat.driver_mass_kg).
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    driver_mass: Option<f64>,
    #[command(flatten)]
    output: OutputArgs,
}

fn parse_c(text: &str) -> Result<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|x| {
            x.trim().parse::<f64>().map_err(|_| anyhow::anyhow!("--c: \"{}\" is not a number", x.trim()))
        })
        .collect::<Result<_>>()?;
    if v.len() != 4 || v.iter().any(|x| !x.is_finite()) {
        bail!("--c must be 4 finite numbers c1,c2,c3,c4, got \"{text}\"");
    }
    Ok(v)
}

pub fn run(args: Args) -> Result<()> {
    let c = args.c.as_deref().map(parse_c).transpose()?;
    let report = Surface {
        poles: args.poles.clone(),
        c,
        design_surface: args.design_surface,
        driver_mass_kg: args.driver_mass,
    }
    .run(&args.scenario.input()?)?;
    args.output.finish(&report, || table(&report.result))
}

fn fmt_poles(p: &[PoleJson]) -> String {
    let v: Vec<String> = p
        .iter()
        .map(|p| if p.im.abs() < 1e-9 { format!("{:.3}", p.re) } else { format!("{:.3}{:+.3}i", p.re, p.im) })
        .collect();
    v.join(", ")
}

fn fmt_c(c: &[f64; 4]) -> String {
    let v: Vec<String> = c.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", v.join(", "))
}

fn table(r: &SurfaceReport) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "Requested sliding poles:   {}", fmt_poles(&r.poles_requested));
    let _ = writeln!(o, "Designed C (C·B = 1):      {}", fmt_c(&r.c_designed));
    let _ = writeln!(o, "  its sliding poles:       {}", fmt_poles(&r.poles_designed));
    let _ = writeln!(o, "C in use ({}):        {}", r.c_source, fmt_c(&r.c_used));
    let _ = writeln!(o, "  C·B = {:.6}", r.cb_used);
    let _ = writeln!(
        o,
        "  sliding poles, m2 = {} kg (nominal): {}",
        r.nominal_driver_mass_kg,
        fmt_poles(&r.poles_used)
    );
    let _ = writeln!(
        o,
        "  sliding poles, m2 = {} kg (actual):  {}",
        r.actual_driver_mass_kg,
        fmt_poles(&r.poles_used_actual)
    );
    let _ = writeln!(o, "Paper: {}", r.paper_claim);
    let _ = writeln!(
        o,
        "Uncertainty ({}): Ā row 4 = {}, φ = {:.3}; γ_u of the actual mass = {:.3}",
        r.uncertainty_source,
        fmt_c(&r.a_bar_row4),
        r.phi,
        r.gamma_actual
    );
    if r.gamma_actual.abs() > r.phi {
        let _ = writeln!(
            o,
            "  warning: |γ_u| > φ: the actual mass is outside the bound the proof of Eq. 17 assumes"
        );
    }
    let _ = writeln!(
        o,
        "K in use {:.2}; bound |C·D̄| of Eq. 16 for ψ1 = {} m, ψ2 = {} m/s: {:.2}",
        r.k, r.psi1_m, r.psi2_m_s, r.k_bound
    );
    o
}
