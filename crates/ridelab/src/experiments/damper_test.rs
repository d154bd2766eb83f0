//! Damper characterisation (the paper's Fig. 2b): sinusoidal piston displacement at several
//! frequencies and commands (fields for ER, coil voltages for MR); force against displacement
//! and velocity, peak force against peak velocity. Every damper is driven through its own
//! dynamics ([`Damper::begin_step`], [`Damper::end_step`]) for several cycles; the last cycle is
//! the loop, the last two give the force range of each level. Forces are what a dyno measures:
//! a damper's preload ([`Damper::preload_n`]) included.

use crate::damper::{Damper, Stroke};
use crate::error::Result;
use crate::scenario::sections::DamperTestConfig;
use serde::Serialize;
use std::f64::consts::PI;

/// One force loop over the last cycle.
#[derive(Debug, Clone, Serialize)]
pub struct DamperLoop {
    /// The command, in the damper's unit.
    pub command: f64,
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// Time within the cycle, s.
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
    /// The command, in the damper's unit.
    pub command: f64,
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// Peak piston velocity, m/s.
    pub peak_velocity_m_s: f64,
    /// Peak |force| over the last cycle, N.
    pub peak_force_n: f64,
    /// ∮F dx over the last cycle, J.
    pub loop_energy_j: f64,
}

/// The force range of one level over the last two cycles.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Level {
    /// The command, in the damper's unit.
    pub command: f64,
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// The smallest force, N.
    pub force_min_n: f64,
    /// The largest force, N.
    pub force_max_n: f64,
}

/// The controllable force of a command.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CommandForce {
    /// The command, in the damper's unit.
    pub command: f64,
    /// The force it adds to the minimum command's at the start of the last cycle at the highest
    /// frequency (x = 0, the peak velocity; F_ER for the ER damper), N.
    pub force_n: f64,
}

/// Result of `ridelab damper`.
#[derive(Debug, Clone, Serialize)]
pub struct DamperTestResult {
    /// The damper's command signal (`field_kv_mm`, `coil_voltage_v`).
    pub command_signal: &'static str,
    /// Its unit.
    pub command_unit: &'static str,
    /// Piston amplitude, m.
    pub amplitude_m: f64,
    /// The damper's passive linear stiffness (k_e for ER), N/m.
    pub linear_stiffness_n_m: f64,
    /// The damper's passive linear damping (c_e for ER), N·s/m.
    pub linear_damping_ns_m: f64,
    /// The constant force at rest included in every force below (an accumulator's), N.
    pub preload_n: f64,
    /// The controllable force of each command.
    pub controllable_force_n: Vec<CommandForce>,
    /// Per command and frequency.
    pub peaks: Vec<PeakRow>,
    /// Per command and frequency: the force range over the last two cycles.
    pub levels: Vec<Level>,
    /// The force loops.
    #[serde(skip)]
    pub loops: Vec<DamperLoop>,
}

/// Long enough for any damper's command dynamics to settle, s.
const SETTLE_S: f64 = 1.0e3;

/// Runs the characterisation of `damper` with the levels of `cfg` in its command's unit: each
/// command held, the piston driven by a sine for `cfg.cycles` cycles.
pub fn run<D: Damper>(damper: &D, cfg: &DamperTestConfig) -> Result<DamperTestResult> {
    let signal = damper.command_signal();
    let (key, commands) = cfg.commands(signal.unit, damper.command_range());
    // The command line may have set the levels after the scenario was checked: check them
    // against this damper, and every size against the budget, before anything is allocated.
    cfg.validate("damper_test", key, &commands, damper.command_range())?;
    let (x0, n, preload) = (cfg.amplitude_m, cfg.samples_per_cycle, damper.preload_n());
    let f_top = cfg.freqs_hz.iter().copied().fold(0.0, f64::max);
    let (mut loops, mut peaks, mut levels, mut at_top) = (vec![], vec![], vec![], vec![]);
    for &e in &commands {
        for &f in &cfg.freqs_hz {
            let w = 2.0 * PI * f;
            let dt = 1.0 / (n as f64 * f);
            let stroke = |i: usize| {
                let t = (i % n) as f64 * dt;
                Stroke { x_m: x0 * (w * t).sin(), v_m_s: x0 * w * (w * t).cos() }
            };
            let mut lp = DamperLoop {
                command: e,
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
            let (last, two) = ((cfg.cycles - 1) * n, (cfg.cycles - 2) * n);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for i in 0..=cfg.cycles * n {
                let s = stroke(i);
                damper.begin_step(&mut state, dt);
                let force = damper.force_n(&state, s) + preload;
                if i >= two {
                    (lo, hi) = (lo.min(force), hi.max(force));
                }
                if i == last && f == f_top {
                    at_top.push((e, state));
                }
                if i >= last {
                    lp.time_s.push((i - last) as f64 * dt);
                    lp.displacement_m.push(s.x_m);
                    lp.velocity_m_s.push(s.v_m_s);
                    lp.force_n.push(force);
                }
                damper.end_step(&mut state, s, stroke(i + 1), dt);
            }
            // ∮F dx = ∫F·v dt by the trapezoid rule.
            let energy: f64 = (0..n)
                .map(|i| {
                    0.5 * (lp.force_n[i] * lp.velocity_m_s[i] + lp.force_n[i + 1] * lp.velocity_m_s[i + 1])
                        * (lp.time_s[i + 1] - lp.time_s[i])
                })
                .sum();
            peaks.push(PeakRow {
                command: e,
                freq_hz: f,
                peak_velocity_m_s: x0 * w,
                peak_force_n: lp.force_n.iter().fold(0.0f64, |m, v| m.max(v.abs())),
                loop_energy_j: energy,
            });
            levels.push(Level { command: e, freq_hz: f, force_min_n: lo, force_max_n: hi });
            loops.push(lp);
        }
    }
    let lin = damper.linear();
    let min_command = damper.command_range().0;
    let forward = Stroke { x_m: 0.0, v_m_s: x0 * 2.0 * PI * f_top };
    Ok(DamperTestResult {
        command_signal: signal.name,
        command_unit: signal.unit,
        amplitude_m: x0,
        linear_stiffness_n_m: lin.stiffness_n_m,
        linear_damping_ns_m: lin.damping_ns_m,
        preload_n: preload,
        controllable_force_n: at_top
            .iter()
            .map(|(e, s)| CommandForce {
                command: *e,
                force_n: damper.controllable_force_n(s, forward, *e)
                    - damper.controllable_force_n(s, forward, min_command),
            })
            .collect(),
        peaks,
        levels,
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
        let d = crate::system::System::default().er_damper;
        let r = run(&d, &cfg).unwrap();
        for p in &r.peaks {
            let w = 2.0 * PI * p.freq_hz;
            let x = r.amplitude_m;
            let expected = PI * d.ce_ns_m * w * x * x + 4.0 * d.controllable_force_magnitude_n(p.command) * x;
            assert_relative_eq!(p.loop_energy_j, expected, max_relative = 1e-4);
        }
    }
}
