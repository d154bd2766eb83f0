//! The sliding surface report (`ridelab surface`): designed against printed C, their sliding
//! poles, the uncertainty bound and K against its bound.

use crate::control::smc::{SmcDesign, SurfaceChoice, UncertaintyChoice};
use crate::control::surface::Pole;
use crate::error::Result;
use crate::system::System;
use nalgebra::Vector4;
use serde::Serialize;

/// A pole as `{re, im}`, 1/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PoleJson {
    /// Real part, 1/s.
    pub re: f64,
    /// Imaginary part, rad/s.
    pub im: f64,
}

fn poles(p: &[Pole]) -> Vec<PoleJson> {
    p.iter().map(|p| PoleJson { re: p.re, im: p.im }).collect()
}

/// Result of `ridelab surface`.
#[derive(Debug, Clone, Serialize)]
pub struct SurfaceReport {
    /// The requested sliding poles.
    pub poles_requested: Vec<PoleJson>,
    /// C designed from them (C·B = 1).
    pub c_designed: [f64; 4],
    /// C in use.
    pub c_used: [f64; 4],
    /// Where the C in use comes from: `printed`, `designed` or `given`.
    pub c_source: String,
    /// C·B of the C in use.
    pub cb_used: f64,
    /// Sliding poles on the nominal model (driver mass m20).
    pub poles_designed: Vec<PoleJson>,
    /// Sliding poles of the C in use on the nominal model.
    pub poles_used: Vec<PoleJson>,
    /// Sliding poles of the C in use with the actual driver mass.
    pub poles_used_actual: Vec<PoleJson>,
    /// m20, kg.
    pub nominal_driver_mass_kg: f64,
    /// m2, kg.
    pub actual_driver_mass_kg: f64,
    /// Ā row 4 and φ in use, and where they come from (`printed` or `mass-range`).
    pub a_bar_row4: [f64; 4],
    /// φ in use.
    pub phi: f64,
    /// `printed` or `mass-range`.
    pub uncertainty_source: String,
    /// γ_u of Eq. 12 for the actual driver mass; |γ_u| ≤ φ is what the proof of Eq. 17 needs.
    pub gamma_actual: f64,
    /// K in use.
    pub k: f64,
    /// The bound |C·D̄| of Eq. 16.
    pub k_bound: f64,
    /// ψ1, m.
    pub psi1_m: f64,
    /// ψ2, m/s.
    pub psi2_m_s: f64,
    /// The paper's claim: the printed C places the poles at −10 ± 10i, −60.
    pub paper_claim: String,
}

fn arr(v: &Vector4<f64>) -> [f64; 4] {
    [v[0], v[1], v[2], v[3]]
}

/// Builds the report; `c_given` replaces the C in use.
pub fn run(system: &System, c_given: Option<Vector4<f64>>) -> Result<SurfaceReport> {
    let cfg = &system.control.smc;
    let nominal = system.nominal_seat();
    let actual = system.linear_seat();
    let d: SmcDesign = cfg.design(&nominal, &actual, c_given)?;
    let c_source = match (c_given, cfg.surface) {
        (Some(_), _) => "given",
        (None, SurfaceChoice::Printed) => "printed",
        (None, SurfaceChoice::Designed) => "designed",
    }
    .to_string();
    Ok(SurfaceReport {
        poles_requested: poles(&d.poles_requested),
        c_designed: arr(&d.c_designed),
        c_used: arr(&d.c_used),
        c_source,
        cb_used: d.cb_used,
        poles_designed: poles(&d.poles_designed),
        poles_used: poles(&d.poles_used),
        poles_used_actual: poles(&d.poles_used_actual),
        nominal_driver_mass_kg: nominal.m2,
        actual_driver_mass_kg: actual.m2,
        a_bar_row4: [d.a_bar[(3, 0)], d.a_bar[(3, 1)], d.a_bar[(3, 2)], d.a_bar[(3, 3)]],
        phi: d.phi,
        uncertainty_source: match cfg.uncertainty {
            UncertaintyChoice::Printed => "printed".into(),
            UncertaintyChoice::MassRange => "mass-range".into(),
        },
        gamma_actual: nominal.m2 / actual.m2 - 1.0,
        k: d.k,
        k_bound: d.k_bound,
        psi1_m: cfg.psi1_m,
        psi2_m_s: cfg.psi2_m_s,
        paper_claim: "C = [-1137.63, 739.726, -20, -126.279] places the sliding poles at -10±10i, -60".into(),
    })
}
