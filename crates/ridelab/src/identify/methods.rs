//! The identification methods and their result.

use super::lsq::fit;
use crate::damper::ErDamper;
use crate::error::{Error, Result};
use crate::signal::fit_sine;
use serde::Serialize;
use std::f64::consts::PI;

/// An identified parameter.
#[derive(Debug, Clone, Serialize)]
pub struct Param {
    /// The scenario key (`seat.k2_n_m`).
    pub key: String,
    /// The estimate, in the key's unit.
    pub value: f64,
    /// Its standard error.
    pub stderr: f64,
}

/// An identification whose every estimate, standard error and R² is finite: otherwise the data
/// could not determine it, and an error says which (never a NaN in a result or an --emit-toml).
pub(super) fn checked(id: Identification) -> Result<Identification> {
    if !id.r2.is_finite() {
        return Err(Error::Numerical(format!(
            "the {} fit's R² is not finite: the data do not determine it",
            id.kind
        )));
    }
    for p in &id.params {
        if !(p.value.is_finite() && p.stderr.is_finite()) {
            return Err(Error::Numerical(format!(
                "the data do not determine {} (estimate {}, standard error {})",
                p.key, p.value, p.stderr
            )));
        }
    }
    Ok(id)
}

pub(super) fn param(key: &str, value: f64, stderr: f64) -> Param {
    Param { key: key.into(), value, stderr }
}

/// Data against fit, for the plot: x, measured y, fitted y, and the series' label. The points
/// are in the order the fitted line is drawn (ascending x for a line fit; time order for a loop).
#[derive(Debug, Clone, Serialize)]
pub struct FitCurve {
    /// The series' label.
    pub label: String,
    /// x of each point.
    pub x: Vec<f64>,
    /// Measured y.
    pub measured: Vec<f64>,
    /// Fitted y.
    pub fitted: Vec<f64>,
}

impl FitCurve {
    /// A line fit's points in ascending x.
    fn sorted(label: String, x: Vec<f64>, measured: Vec<f64>, fitted: Vec<f64>) -> Self {
        let mut idx: Vec<usize> = (0..x.len()).collect();
        idx.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
        let pick = |v: &[f64]| idx.iter().map(|&i| v[i]).collect();
        Self { label, x: pick(&x), measured: pick(&measured), fitted: pick(&fitted) }
    }
}

/// The result of an identification.
#[derive(Debug, Clone, Serialize)]
pub struct Identification {
    /// `fluid`, `spring`, `cushion` or `damper`.
    pub kind: &'static str,
    /// The identified parameters.
    pub params: Vec<Param>,
    /// R² of the main fit.
    pub r2: f64,
    /// Notes on the method (e.g. the Eq. 20 amplitude convention).
    pub notes: Vec<String>,
    /// Extra rows (per-field results).
    pub table: Vec<serde_json::Value>,
    /// Data against fit, for plots.
    #[serde(skip)]
    pub curves: Vec<FitCurve>,
    /// The plots' x label.
    #[serde(skip)]
    pub x_label: String,
    /// The plots' y label.
    #[serde(skip)]
    pub y_label: String,
}

impl Identification {
    /// The scenario fragment with the identified values, to paste into a config.
    pub fn to_toml(&self) -> String {
        let mut sections: Vec<(String, Vec<String>)> = Vec::new();
        for p in &self.params {
            let Some((section, key)) = p.key.rsplit_once('.') else { continue };
            let line = format!("{key} = {}  # ± {:.3e} (standard error)", p.value, p.stderr);
            match sections.iter_mut().find(|(s, _)| s == section) {
                Some((_, lines)) => lines.push(line),
                None => sections.push((section.to_string(), vec![line])),
            }
        }
        let mut out = format!("# identified by ridelab identify {} (R² = {:.5})\n", self.kind, self.r2);
        if self.kind.starts_with("mr-") {
            out.push_str(&format!("[damper]\nmodel = \"{}\"\n", self.kind));
        }
        for (s, lines) in sections {
            out.push_str(&format!("[{s}]\n"));
            for l in lines {
                out.push_str(&l);
                out.push('\n');
            }
        }
        out
    }

    /// A parameter by key.
    pub fn get(&self, key: &str) -> Option<&Param> {
        self.params.iter().find(|p| p.key == key)
    }
}

fn need(n: usize, min: usize, what: &str) -> Result<()> {
    if n < min {
        return Err(Error::invalid(format!("number of {what}"), format!(">= {min}"), n));
    }
    Ok(())
}

/// Distinct values of a column, in order of appearance, with the rows of each.
fn groups(values: &[f64]) -> Vec<(f64, Vec<usize>)> {
    let mut out: Vec<(f64, Vec<usize>)> = Vec::new();
    for (i, &v) in values.iter().enumerate() {
        match out.iter_mut().find(|(g, _)| *g == v) {
            Some((_, rows)) => rows.push(i),
            None => out.push((v, vec![i])),
        }
    }
    out
}

/// The fit of y = α·E^χ.
struct PowerLaw {
    alpha: f64,
    se_alpha: f64,
    chi: f64,
    se_chi: f64,
    r2: f64,
}

/// α and χ of y = α·E^χ by weighted nonlinear least squares (Gauss–Newton from the log-log
/// line), weights 1/σ_i² from the standard errors of the y_i; fields ≤ 0 are left out. The
/// standard errors are scaled by the reduced χ² of the fit.
fn power_law(fields: &[f64], values: &[f64], stderrs: &[f64]) -> Result<PowerLaw> {
    let pts: Vec<(f64, f64, f64)> = fields
        .iter()
        .zip(values)
        .zip(stderrs)
        .filter(|((e, v), _)| **e > 0.0 && **v > 0.0)
        .map(|((e, v), s)| (*e, *v, 1.0 / s.max(1e-12).powi(2)))
        .collect();
    need(pts.len(), 3, "fields with E > 0 and a positive yield stress/force")?;
    let lx: Vec<f64> = pts.iter().map(|p| p.0.ln()).collect();
    let ly: Vec<f64> = pts.iter().map(|p| p.1.ln()).collect();
    let start = fit(&[vec![1.0; lx.len()], lx], &["ln α", "χ"], "ln of the yield stress or force", &ly)?;
    let (mut a, mut c) = (start.coef[0].exp(), start.coef[1]);
    let mut cov = nalgebra::Matrix2::zeros();
    for _ in 0..100 {
        let (mut jtj, mut jtr) = (nalgebra::Matrix2::zeros(), nalgebra::Vector2::zeros());
        for &(e, y, w) in &pts {
            let m = a * e.powf(c);
            let j = nalgebra::Vector2::new(e.powf(c), m * e.ln());
            jtj += j * j.transpose() * w;
            jtr += j * (y - m) * w;
        }
        cov = jtj.try_inverse().ok_or_else(|| Error::Numerical("singular power-law fit".into()))?;
        let step = cov * jtr;
        a += step[0];
        c += step[1];
        if step[0].abs() < 1e-12 * a.abs() && step[1].abs() < 1e-12 {
            break;
        }
    }
    let n = pts.len() as f64;
    let chi2: f64 = pts.iter().map(|&(e, y, w)| w * (y - a * e.powf(c)).powi(2)).sum();
    let red = chi2 / (n - 2.0);
    let mean = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let tss: f64 = pts.iter().map(|p| (p.1 - mean).powi(2)).sum();
    let rss: f64 = pts.iter().map(|&(e, y, _)| (y - a * e.powf(c)).powi(2)).sum();
    Ok(PowerLaw {
        alpha: a,
        se_alpha: (cov[(0, 0)] * red).sqrt(),
        chi: c,
        se_chi: (cov[(1, 1)] * red).sqrt(),
        r2: 1.0 - rss / tss,
    })
}

/// Fluid: per field, shear stress = η·γ̇ + τ_y (the intercept at zero shear rate); then
/// τ_y = α·E^χ over the fields (Section 2.1).
pub fn fluid(field_kv_mm: &[f64], shear_rate_1_s: &[f64], stress_pa: &[f64]) -> Result<Identification> {
    let g = groups(field_kv_mm);
    if g.len() < 2 {
        return Err(Error::invalid("number of distinct fields in field_kv_mm", ">= 3", g.len()));
    }
    let (mut fields, mut tau, mut tau_se, mut table, mut curves, mut etas, mut r2s) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for (e, rows) in &g {
        need(rows.len(), 3, &format!("points at {e} kV/mm"))?;
        let x: Vec<f64> = rows.iter().map(|&i| shear_rate_1_s[i]).collect();
        let y: Vec<f64> = rows.iter().map(|&i| stress_pa[i]).collect();
        let f = fit(
            &[x.clone(), vec![1.0; x.len()]],
            &["the viscosity (slope in shear_rate_1_s)", "the yield stress (intercept)"],
            &format!("shear_stress_pa at {e} kV/mm"),
            &y,
        )?;
        table.push(serde_json::json!({
            "field_kv_mm": e, "viscosity_pa_s": f.coef[0], "viscosity_stderr": f.stderr[0],
            "yield_stress_pa": f.coef[1], "yield_stress_stderr": f.stderr[1], "r2": f.r2,
        }));
        fields.push(*e);
        tau.push(f.coef[1]);
        tau_se.push(f.stderr[1]);
        etas.push((f.coef[0], f.stderr[0]));
        r2s.push(f.r2);
        curves.push(FitCurve::sorted(format!("E = {e} kV/mm"), x, y, f.fitted));
    }
    let pl = power_law(&fields, &tau, &tau_se)?;
    let w: f64 = etas.iter().map(|(_, s)| 1.0 / (s * s).max(1e-300)).sum();
    let eta = etas.iter().map(|(v, s)| v / (s * s).max(1e-300)).sum::<f64>() / w;
    checked(Identification {
        kind: "fluid",
        params: vec![
            param("fluid.alpha_pa", pl.alpha, pl.se_alpha),
            param("fluid.chi", pl.chi, pl.se_chi),
            param("fluid.viscosity_pa_s", eta, w.sqrt().recip()),
        ],
        r2: pl.r2,
        notes: vec![
            "yield stress = intercept at zero shear rate of a line per field (Bingham, Eq. 1)".into(),
            "α, χ by weighted nonlinear least squares of τ_y = α·E^χ; viscosity = inverse-variance mean over the fields".into(),
            format!("R² is that of the power-law fit; per-field line fits have R² from {:.5} to {:.5}", r2s.iter().cloned().fold(1.0, f64::min), r2s.iter().cloned().fold(0.0, f64::max)),
        ],
        table,
        curves,
        x_label: "shear rate (1/s)".into(),
        y_label: "shear stress (Pa)".into(),
    })
}

/// Spring: force = k_s·deflection + F0 by least squares (Section 4.1, Fig. 4a).
pub fn spring(deflection_m: &[f64], force_n: &[f64]) -> Result<Identification> {
    need(deflection_m.len(), 3, "points")?;
    let f = fit(
        &[deflection_m.to_vec(), vec![1.0; deflection_m.len()]],
        &["k_s (slope in deflection_m)", "the preload (intercept)"],
        "force_n",
        force_n,
    )?;
    checked(Identification {
        kind: "spring",
        params: vec![param("seat.ks_n_m", f.coef[0], f.stderr[0])],
        r2: f.r2,
        notes: vec![format!("intercept (preload) {:.4} ± {:.4} N", f.coef[1], f.stderr[1])],
        table: vec![],
        curves: vec![FitCurve::sorted("force".into(), deflection_m.to_vec(), force_n.to_vec(), f.fitted)],
        x_label: "deflection (m)".into(),
        y_label: "force (N)".into(),
    })
}

/// The dominant frequency of a sampled sine: the frequency whose least-squares sine fit leaves
/// the smallest residual, over a scan of frequencies with at least two periods in the record,
/// refined by golden section.
pub fn find_frequency(t: &[f64], x: &[f64]) -> Result<f64> {
    if t.len() < 16 {
        return Err(Error::invalid("number of samples", ">= 16", t.len()));
    }
    let span = t[t.len() - 1] - t[0];
    let dt = span / (t.len() - 1) as f64;
    let (lo, hi) = (2.0 / span, 0.25 / dt);
    let explained = |f: f64| {
        let Some(s) = fit_sine(t, x, f) else { return f64::NEG_INFINITY };
        let w = 2.0 * PI * f;
        -t.iter()
            .zip(x)
            .map(|(&ti, &xi)| (xi - s.offset - s.amplitude * (w * ti + s.phase_rad).sin()).powi(2))
            .sum::<f64>()
    };
    Ok(crate::linear::peak(lo, hi, explained).freq_hz)
}

/// Whole periods of `freq` in the record: the sample range [start, end).
fn whole_periods(t: &[f64], freq: f64) -> Result<(usize, usize, usize)> {
    let span = t[t.len() - 1] - t[0];
    let periods = (span * freq).floor() as usize;
    if periods < 2 {
        return Err(Error::invalid("number of whole periods in the record", ">= 2", periods));
    }
    let end_t = t[0] + periods as f64 / freq;
    let end = t.partition_point(|&v| v <= end_t + 1e-9 * span);
    Ok((0, end, periods))
}

/// ∮F dx over `periods` whole periods (trapezoid), per period, J.
fn loop_areas(t: &[f64], x: &[f64], f: &[f64], freq: f64, periods: usize) -> Vec<f64> {
    let mut areas = vec![0.0; periods];
    for i in 1..t.len() {
        let k = ((0.5 * (t[i] + t[i - 1]) - t[0]) * freq).floor() as usize;
        if k < periods {
            areas[k] += 0.5 * (f[i] + f[i - 1]) * (x[i] - x[i - 1]);
        }
    }
    areas
}

/// Cushion: from a sinusoidal force–displacement record, k2 from the in-phase part (the loop's
/// slope) and c2 from the loop's area, Eq. 20 with X the displacement *amplitude*:
/// c2 = Area/(π·ω·X²). (The paper's text calls X the peak-to-peak displacement; the energy of a
/// viscous loop is π·c·ω·X² with X the amplitude, so the text's reading would be 4× off.)
pub fn cushion(
    t: &[f64],
    displacement_m: &[f64],
    force_n: &[f64],
    freq_hz: Option<f64>,
) -> Result<Identification> {
    need(t.len(), 16, "samples")?;
    let freq = match freq_hz {
        Some(f) => f,
        None => find_frequency(t, displacement_m)?,
    };
    let (a, b, periods) = whole_periods(t, freq)?;
    let (t, x, f) = (&t[a..b], &displacement_m[a..b], &force_n[a..b]);
    let sx =
        fit_sine(t, x, freq).ok_or_else(|| Error::Numerical("sine fit of the displacement failed".into()))?;
    if !(sx.amplitude > 0.0 && sx.amplitude.is_finite()) {
        return Err(Error::Numerical(
            "displacement_m does not vary over the record: no sine to identify k2 and c2 from".into(),
        ));
    }
    let w = 2.0 * PI * freq;
    let unit_in: Vec<f64> = t.iter().map(|&ti| (w * ti + sx.phase_rad).sin()).collect();
    let unit_q: Vec<f64> = t.iter().map(|&ti| (w * ti + sx.phase_rad).cos()).collect();
    // F ≈ F0 + A_in·sin(ωt + φ) + A_q·cos(ωt + φ): k2 = A_in/X, and A_q/(ωX) is c2 from the fit.
    let lf = fit(
        &[unit_in, unit_q, vec![1.0; t.len()]],
        &["the in-phase force (k2)", "the quadrature force (c2)", "the offset"],
        "force_n",
        f,
    )?;
    let k2 = lf.coef[0] / sx.amplitude;
    // ∮k2·x dx vanishes on a closed loop; subtracting it keeps a record that does not close
    // exactly (a frequency found to finite precision) from biasing the area.
    let dissipative: Vec<f64> = f.iter().zip(x).map(|(fi, xi)| fi - k2 * xi).collect();
    let areas = loop_areas(t, x, &dissipative, freq, periods);
    let mean_area = areas.iter().sum::<f64>() / periods as f64;
    let sd =
        (areas.iter().map(|a| (a - mean_area).powi(2)).sum::<f64>() / (periods.max(2) - 1) as f64).sqrt();
    let c2 = mean_area / (PI * w * sx.amplitude * sx.amplitude);
    let se_c2 = sd / (periods as f64).sqrt() / (PI * w * sx.amplitude * sx.amplitude);
    checked(Identification {
        kind: "cushion",
        params: vec![param("seat.k2_n_m", k2, lf.stderr[0] / sx.amplitude), param("seat.c2_ns_m", c2, se_c2)],
        r2: lf.r2,
        notes: vec![
            format!("frequency {freq:.4} Hz ({}), {periods} whole periods, displacement amplitude {:.5} m", if freq_hz.is_some() { "given" } else { "found" }, sx.amplitude),
            "Eq. 20 with X the displacement amplitude (the text's 'peak to peak' would make c2 4× too small)".into(),
            format!("c2 from the quadrature part of the fit: {:.4} N·s/m (agrees with the area when the loop is an ellipse)", lf.coef[1] / (w * sx.amplitude)),
        ],
        table: vec![serde_json::json!({"freq_hz": freq, "amplitude_m": sx.amplitude, "periods": periods, "loop_area_j": mean_area})],
        curves: vec![FitCurve { label: "force".into(), x: x.to_vec(), measured: f.to_vec(), fitted: lf.fitted }],
        x_label: "displacement (m)".into(),
        y_label: "force (N)".into(),
    })
}

/// Damper: force loops at several fields; a joint fit
/// F = k_e·x + c_e·v + Σ_j F_ER,j·sgn(v)·[E = E_j] + F0, with v from the sine fit of each field's displacement; then the effective α and χ of
/// F_ER = 2(A_p − A_r)(L/h)·α·E^χ, beside the prediction of Eq. 8 for `damper`.
pub fn damper(
    t: &[f64],
    field_kv_mm: &[f64],
    displacement_m: &[f64],
    force_n: &[f64],
    model: &ErDamper,
) -> Result<Identification> {
    let g = groups(field_kv_mm);
    if g.len() < 2 {
        return Err(Error::invalid(
            "number of distinct fields in field_kv_mm",
            ">= 4 (3 of them > 0)",
            g.len(),
        ));
    }
    let n = t.len();
    let (v, freqs) = sine_velocity_and_freqs(t, displacement_m, &g, "kV/mm")?;
    let mut cols = vec![displacement_m.to_vec(), v.clone()];
    for (_, rows) in &g {
        let mut c = vec![0.0; n];
        for &i in rows {
            c[i] = v[i].signum();
        }
        cols.push(c);
    }
    cols.push(vec![1.0; n]);
    let mut names = vec!["k_e (displacement_m)".to_string(), "c_e (velocity)".to_string()];
    names.extend(g.iter().map(|(e, _)| format!("F_ER at {e} kV/mm")));
    names.push("the offset".into());
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let lf = fit(&cols, &names, "force_n", force_n)?;
    let fields: Vec<f64> = g.iter().map(|(e, _)| *e).collect();
    let fer: Vec<f64> = (0..g.len()).map(|j| lf.coef[2 + j]).collect();
    let geom =
        2.0 * model.geometry.annulus_area_m2() * model.geometry.electrode_length_m / model.geometry.gap_m;
    let fer_over_geom: Vec<f64> = fer.iter().map(|f| f / geom).collect();
    let se_over_geom: Vec<f64> = (0..g.len()).map(|j| lf.stderr[2 + j] / geom).collect();
    let pl = power_law(&fields, &fer_over_geom, &se_over_geom)?;
    let table = g
        .iter()
        .enumerate()
        .map(|(j, (e, _))| {
            serde_json::json!({
                "field_kv_mm": e, "freq_hz": freqs[j], "controllable_force_n": fer[j], "stderr_n": lf.stderr[2 + j],
                "eq8_prediction_n": model.controllable_force_magnitude_n(*e),
            })
        })
        .collect();
    checked(Identification {
        kind: "damper",
        params: vec![
            param("damper.ke_n_m", lf.coef[0], lf.stderr[0]),
            param("damper.ce_ns_m", lf.coef[1], lf.stderr[1]),
            param("fluid.alpha_pa", pl.alpha, pl.se_alpha),
            param("fluid.chi", pl.chi, pl.se_chi),
        ],
        r2: lf.r2,
        notes: vec![
            "velocity from the sine fit of each field's displacement (no numerical differentiation)".into(),
            format!("effective α, χ from F_ER = 2(A_p − A_r)(L/h)·α·E^χ with the scenario's geometry (power-law R² {:.5}); Eq. 8 with the scenario's fluid: α = {}, χ = {}", pl.r2, model.fluid.alpha_pa, model.fluid.chi),
        ],
        table,
        curves: vec![FitCurve { label: "force".into(), x: v, measured: force_n.to_vec(), fitted: lf.fitted }],
        x_label: "piston velocity (m/s)".into(),
        y_label: "damper force (N)".into(),
    })
}

/// The held command levels of `values` with their rows, at least `min` of them (a dyno's
/// coil-voltage levels).
pub(super) fn voltage_groups(values: &[f64], min: usize) -> Result<Vec<(f64, Vec<usize>)>> {
    let g = groups(values);
    if g.len() < min {
        return Err(Error::invalid(
            "number of distinct voltages in coil_voltage_v",
            format!(">= {min}"),
            g.len(),
        ));
    }
    Ok(g)
}

/// The piston velocity of each level's record from the sine fit of its displacement (no
/// numerical differentiation); `unit` names the levels in errors.
pub(super) fn sine_velocity(
    t: &[f64],
    x: &[f64],
    groups: &[(f64, Vec<usize>)],
    unit: &str,
) -> Result<Vec<f64>> {
    sine_velocity_and_freqs(t, x, groups, unit).map(|(v, _)| v)
}

fn sine_velocity_and_freqs(
    t: &[f64],
    x: &[f64],
    groups: &[(f64, Vec<usize>)],
    unit: &str,
) -> Result<(Vec<f64>, Vec<f64>)> {
    let mut v = vec![0.0; t.len()];
    let mut freqs = Vec::new();
    for (e, rows) in groups {
        need(rows.len(), 16, &format!("samples at {e} {unit}"))?;
        let tt: Vec<f64> = rows.iter().map(|&i| t[i]).collect();
        let xx: Vec<f64> = rows.iter().map(|&i| x[i]).collect();
        let f = find_frequency(&tt, &xx)?;
        whole_periods(&tt, f).map_err(|e2| Error::Parse(format!("at {e} {unit}: {e2}")))?;
        let s = fit_sine(&tt, &xx, f).ok_or_else(|| Error::Numerical("sine fit failed".into()))?;
        let w = 2.0 * PI * f;
        for &i in rows {
            v[i] = s.amplitude * w * (w * t[i] + s.phase_rad).cos();
        }
        freqs.push(f);
    }
    Ok((v, freqs))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pure_viscous_loop_gives_c2_from_its_area_exactly() {
        let (f0, x0, c) = (2.0, 0.01, 150.0);
        let w = 2.0 * PI * f0;
        let t: Vec<f64> = (0..=4000).map(|i| i as f64 * 1e-3).collect();
        let x: Vec<f64> = t.iter().map(|&t| x0 * (w * t).sin()).collect();
        let f: Vec<f64> = t.iter().map(|&t| c * x0 * w * (w * t).cos()).collect();
        let r = cushion(&t, &x, &f, Some(f0)).unwrap();
        assert!((r.get("seat.c2_ns_m").unwrap().value / c - 1.0).abs() < 1e-4);
        assert!(r.get("seat.k2_n_m").unwrap().value.abs() < 1e-3);
    }

    #[test]
    fn the_frequency_is_found() {
        let t: Vec<f64> = (0..3000).map(|i| i as f64 * 2e-3).collect();
        let x: Vec<f64> = t.iter().map(|&t| 0.02 * (2.0 * PI * 1.37 * t + 0.4).sin()).collect();
        assert!((find_frequency(&t, &x).unwrap() - 1.37).abs() < 1e-3);
    }

    #[test]
    fn too_few_periods_and_one_field_are_errors() {
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 1e-3).collect();
        let x: Vec<f64> = t.iter().map(|&t| (2.0 * PI * 2.0 * t).sin()).collect();
        let e = cushion(&t, &x, &x, Some(2.0)).unwrap_err().to_string();
        assert!(e.contains("whole periods"), "{e}");
        let e = fluid(&[1.0; 5], &[1.0, 2.0, 3.0, 4.0, 5.0], &[1.0; 5]).unwrap_err().to_string();
        assert!(e.contains("field_kv_mm"), "{e}");
    }
}
