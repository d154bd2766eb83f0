//! Damper characterisation (the paper's Fig. 2b): sinusoidal piston displacement at several
//! frequencies and fields; force against displacement and velocity, peak force against peak
//! velocity.

use crate::damper::{Damper, Stroke};
use crate::error::{require_positive, Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Scenario section `damper_test`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DamperTestConfig {
    /// Piston displacement amplitude, m (paper: 20 mm).
    pub amplitude_m: f64,
    /// Excitation frequencies, Hz (paper: 0.5 to 3.5).
    pub freqs_hz: Vec<f64>,
    /// Fields, kV/mm (paper: 0 to 5).
    pub fields_kv_mm: Vec<f64>,
    /// Samples per cycle of each loop.
    pub samples_per_cycle: usize,
}

impl Default for DamperTestConfig {
    fn default() -> Self {
        Self {
            amplitude_m: 0.02,
            freqs_hz: vec![0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5],
            fields_kv_mm: vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
            samples_per_cycle: 400,
        }
    }
}

impl DamperTestConfig {
    /// Checks the section; `p` is its scenario name, `field_max_kv_mm` the amplifier's limit.
    pub fn validate(&self, p: &str, field_max_kv_mm: f64) -> Result<()> {
        require_positive(&format!("{p}.amplitude_m"), self.amplitude_m)?;
        if self.freqs_hz.is_empty() || self.fields_kv_mm.is_empty() {
            return Err(Error::invalid(format!("{p}.freqs_hz / fields_kv_mm"), "non-empty", "[]"));
        }
        for (i, f) in self.freqs_hz.iter().enumerate() {
            require_positive(&format!("{p}.freqs_hz[{i}]"), *f)?;
        }
        for (i, e) in self.fields_kv_mm.iter().enumerate() {
            if !(e.is_finite() && (0.0..=field_max_kv_mm).contains(e)) {
                return Err(Error::invalid(
                    format!("{p}.fields_kv_mm[{i}]"),
                    format!("in [0, {field_max_kv_mm}]"),
                    e,
                ));
            }
        }
        if self.samples_per_cycle < 16 {
            return Err(Error::invalid(format!("{p}.samples_per_cycle"), ">= 16", self.samples_per_cycle));
        }
        let loops = (self.fields_kv_mm.len() * self.freqs_hz.len()) as u64;
        crate::budget::count(
            &format!("{p}.samples_per_cycle"),
            self.samples_per_cycle as u64,
            crate::budget::MAX_SAMPLES / loops.max(1),
        )?;
        Ok(())
    }
}

/// One force loop over a cycle.
#[derive(Debug, Clone, Serialize)]
pub struct DamperLoop {
    /// The command (field, kV/mm).
    pub field_kv_mm: f64,
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// s.
    pub time_s: Vec<f64>,
    /// Piston displacement, m.
    pub displacement_m: Vec<f64>,
    /// Piston velocity, m/s.
    pub velocity_m_s: Vec<f64>,
    /// Damper force, N.
    pub force_n: Vec<f64>,
}

/// A row of the peak table.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PeakRow {
    /// The command (field, kV/mm).
    pub field_kv_mm: f64,
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// Peak piston velocity, m/s.
    pub peak_velocity_m_s: f64,
    /// Peak |force|, N.
    pub peak_force_n: f64,
    /// ∮F dx over the cycle, J.
    pub loop_energy_j: f64,
}

/// F_ER at a field.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FieldForce {
    /// The command (field, kV/mm).
    pub field_kv_mm: f64,
    /// Its controllable force at a positive stroke velocity, N.
    pub force_n: f64,
}

/// Result of `ridelab damper`.
#[derive(Debug, Clone, Serialize)]
pub struct DamperTestResult {
    /// Piston amplitude, m.
    pub amplitude_m: f64,
    /// The damper's passive stiffness (k_e), N/m.
    pub ke_n_m: f64,
    /// The damper's passive damping (c_e), N·s/m.
    pub ce_ns_m: f64,
    /// The controllable force of each command.
    pub controllable_force_n: Vec<FieldForce>,
    /// Per command and frequency.
    pub peaks: Vec<PeakRow>,
    /// The force loops.
    #[serde(skip)]
    pub loops: Vec<DamperLoop>,
}

/// Long enough for any damper's command dynamics to settle, s.
const SETTLE_S: f64 = 1.0e3;

/// Runs the characterisation of `damper`: each command held, the piston driven by a sine.
pub fn run<D: Damper>(damper: &D, cfg: &DamperTestConfig) -> Result<DamperTestResult> {
    // The command line may have set the fields after the scenario was checked: check them
    // against this damper, and every size against the budget, before anything is allocated.
    cfg.validate("damper_test", damper.command_range().1)?;
    let x0 = cfg.amplitude_m;
    let mut loops = Vec::new();
    let mut peaks = Vec::new();
    for &e in &cfg.fields_kv_mm {
        for &f in &cfg.freqs_hz {
            let w = 2.0 * PI * f;
            let n = cfg.samples_per_cycle;
            let mut lp = DamperLoop {
                field_kv_mm: e,
                freq_hz: f,
                time_s: vec![],
                displacement_m: vec![],
                velocity_m_s: vec![],
                force_n: vec![],
            };
            let mut state = damper.initial_state();
            damper.hold(&mut state, e);
            // The characterisation is at a settled command: any command dynamics run out first.
            damper.begin_step(&mut state, SETTLE_S);
            for i in 0..=n {
                let t = i as f64 / (n as f64 * f);
                let (x, v) = (x0 * (w * t).sin(), x0 * w * (w * t).cos());
                lp.time_s.push(t);
                lp.displacement_m.push(x);
                lp.velocity_m_s.push(v);
                lp.force_n.push(damper.force_n(&state, Stroke { x_m: x, v_m_s: v }));
            }
            // ∮F dx = ∫F·v dt by the trapezoid rule.
            let energy: f64 = (0..n)
                .map(|i| {
                    0.5 * (lp.force_n[i] * lp.velocity_m_s[i] + lp.force_n[i + 1] * lp.velocity_m_s[i + 1])
                        * (lp.time_s[i + 1] - lp.time_s[i])
                })
                .sum();
            peaks.push(PeakRow {
                field_kv_mm: e,
                freq_hz: f,
                peak_velocity_m_s: x0 * w,
                peak_force_n: lp.force_n.iter().fold(0.0f64, |m, v| m.max(v.abs())),
                loop_energy_j: energy,
            });
            loops.push(lp);
        }
    }
    let lin = damper.linear();
    let rest = damper.initial_state();
    let forward = Stroke { x_m: 0.0, v_m_s: 1.0 };
    Ok(DamperTestResult {
        amplitude_m: x0,
        ke_n_m: lin.stiffness_n_m,
        ce_ns_m: lin.damping_ns_m,
        controllable_force_n: cfg
            .fields_kv_mm
            .iter()
            .map(|&e| FieldForce { field_kv_mm: e, force_n: damper.controllable_force_n(&rest, forward, e) })
            .collect(),
        peaks,
        loops,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn loop_energy_is_viscous_plus_coulomb() {
        // One cycle of x = X·sin(ωt): ∮F dx = π·c_e·ω·X² + 4·F_ER·X (the gas spring stores none).
        let cfg = DamperTestConfig { samples_per_cycle: 20_000, ..Default::default() };
        let d = crate::system::System::default().damper;
        let r = run(&d, &cfg).unwrap();
        for p in &r.peaks {
            let w = 2.0 * PI * p.freq_hz;
            let x = r.amplitude_m;
            let expected =
                PI * d.ce_ns_m * w * x * x + 4.0 * d.controllable_force_magnitude_n(p.field_kv_mm) * x;
            assert_relative_eq!(p.loop_energy_j, expected, max_relative = 1e-4);
        }
    }
}
