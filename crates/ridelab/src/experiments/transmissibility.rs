//! Transmissibility by stepped sine (the paper's Fig. 6): at each frequency the rig runs to
//! steady state and the fundamentals of q2 and q̈2 are fitted over whole periods.

use super::rig::{sine_response, RigTiming};
use crate::control::{Controller, ControllerKind};
use crate::damper::Damper;
use crate::error::Result;
use crate::grid::by_command::ByCommand;
use crate::linear::Peak;
use crate::occupant::Occupant;
use crate::scenario::sections::TransmissibilityConfig;
use crate::seat::Seat;
use crate::sim::SinePlatform;
use crate::system::System;
use serde::Serialize;
use std::f64::consts::PI;

/// A transmissibility curve of one controller.
#[derive(Debug, Clone, Serialize)]
pub struct Curve {
    /// The controller's name.
    pub controller: String,
    /// The frequencies, Hz.
    pub freq_hz: Vec<f64>,
    /// |q2|/|q0| of the fundamentals.
    pub displacement: Vec<f64>,
    /// |q̈2|/|q̈0| of the fundamentals.
    pub acceleration: Vec<f64>,
    /// |q̈_head|/|q̈0| of the fundamentals, for occupants with a head.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head_acceleration: Option<Vec<f64>>,
    /// r.m.s. command at each frequency (`field_rms_kv_mm` for ER).
    #[serde(flatten)]
    pub command_rms: ByCommand<Vec<f64>>,
    /// The largest displacement transmissibility on the grid.
    pub peak: Peak,
}

/// Result of `ridelab transmissibility`.
#[derive(Debug, Clone, Serialize)]
pub struct TransmissibilityResult {
    /// Platform amplitude, m.
    pub amplitude_m: f64,
    /// The occupant's mass, kg.
    pub driver_mass_kg: f64,
    /// The controller's model's driver mass, kg.
    pub nominal_driver_mass_kg: f64,
    /// The passive (field-off) seat's analytic |q2/q0| on the same grid.
    pub analytic_passive: Vec<f64>,
    /// Field off.
    pub passive: Curve,
    /// The chosen controller (absent when it is `passive`).
    pub controlled: Option<Curve>,
}

/// The stepped-sine curve of any seat under any controller (`controller` makes a fresh one
/// for each frequency); `progress` is called after each frequency.
pub fn curve_with<D: Damper + Clone, O: Occupant + Clone, C: Controller>(
    seat: &Seat<D, O>,
    mut controller: impl FnMut() -> Result<C>,
    timing: RigTiming,
    cfg: &TransmissibilityConfig,
    progress: &(dyn Fn() + Sync),
) -> Result<Curve> {
    // The longest run is at the lowest frequency: every point within it bounds the whole sweep.
    let per_point = cfg.settle_s + cfg.measure_periods as f64 / cfg.f_min_hz;
    crate::budget::steps(
        "transmissibility.points × (settle_s + measure_periods / f_min_hz)",
        per_point * cfg.points as f64,
        "sim.dt_s",
        timing.dt_s,
    )?;
    let freqs = cfg.grid();
    let (mut d, mut a, mut e, mut head) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut name = String::new();
    for &f in &freqs {
        let platform = SinePlatform { amplitude_m: cfg.amplitude_m, freq_hz: f };
        let c = controller()?;
        name = c.name().to_string();
        let r = sine_response(seat.clone(), c, timing, platform, cfg.settle_s, cfg.measure_periods, |_| {})?;
        let w = 2.0 * PI * f;
        d.push(r.q2.amplitude / cfg.amplitude_m);
        a.push(r.accel.amplitude / (cfg.amplitude_m * w * w));
        e.push(r.command_rms);
        if let Some(h) = r.head_accel {
            head.push(h.amplitude / (cfg.amplitude_m * w * w));
        }
        progress();
    }
    let k = (0..d.len()).max_by(|&i, &j| d[i].total_cmp(&d[j])).unwrap_or(0);
    Ok(Curve {
        controller: name,
        peak: Peak { freq_hz: freqs[k], value: d[k] },
        freq_hz: freqs,
        displacement: d,
        acceleration: a,
        head_acceleration: (!head.is_empty()).then_some(head),
        command_rms: ByCommand::new(seat.damper.command_signal(), "rms", e),
    })
}

/// The stepped-sine curve of the built-in controller `kind` on the system's seat.
pub fn curve(
    system: &System,
    cfg: &TransmissibilityConfig,
    kind: ControllerKind,
    progress: &(dyn Fn() + Sync),
) -> Result<Curve> {
    crate::with_seat!(system, |seat| curve_with(
        &seat,
        || system.controller(kind),
        RigTiming::of(system),
        cfg,
        progress
    ))
}

/// Passive and `kind` curves with the analytic passive curve.
pub fn run(
    system: &System,
    cfg: &TransmissibilityConfig,
    kind: ControllerKind,
    progress: &(dyn Fn() + Sync),
) -> Result<TransmissibilityResult> {
    let grid = cfg.grid();
    let analytic = crate::with_seat!(system, |seat| grid
        .iter()
        .map(|&f| seat.floor_transmissibility(f).norm())
        .collect());
    Ok(TransmissibilityResult {
        amplitude_m: cfg.amplitude_m,
        driver_mass_kg: system.seat.driver_mass_kg,
        nominal_driver_mass_kg: system.seat.nominal_driver_mass_kg,
        analytic_passive: analytic,
        passive: curve(system, cfg, ControllerKind::Passive, progress)?,
        controlled: if kind == ControllerKind::Passive {
            None
        } else {
            Some(curve(system, cfg, kind, progress)?)
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passive_stepped_sine_equals_the_analytic_response() {
        let cfg = TransmissibilityConfig { points: 12, ..Default::default() };
        let r = run(&System::default(), &cfg, ControllerKind::Passive, &|| {}).unwrap();
        for (i, f) in r.passive.freq_hz.iter().enumerate() {
            let (sim, exact) = (r.passive.displacement[i], r.analytic_passive[i]);
            assert!((sim / exact - 1.0).abs() < 0.005, "{f} Hz: {sim} vs {exact}");
            // For a sinusoid the acceleration ratio equals the displacement ratio.
            assert!((r.passive.acceleration[i] / exact - 1.0).abs() < 0.005, "{f} Hz accel");
        }
    }

    #[test]
    fn with_a_biodynamic_occupant_the_simulated_curve_is_the_linear_one() {
        let cfg = TransmissibilityConfig { points: 8, ..Default::default() };
        for occupant in
            [crate::occupant::OccupantModel::FairleyGriffin, crate::occupant::OccupantModel::WanSchimmels]
        {
            let mut s = crate::scenario::Scenario::default();
            s.seat.occupant = occupant;
            let r = run(&s.system().unwrap(), &cfg, ControllerKind::Passive, &|| {}).unwrap();
            for (i, f) in r.passive.freq_hz.iter().enumerate() {
                let (sim, exact) = (r.passive.displacement[i], r.analytic_passive[i]);
                assert!((sim / exact - 1.0).abs() < 0.005, "{occupant} at {f} Hz: {sim} vs {exact}");
            }
            assert_eq!(
                r.passive.head_acceleration.is_some(),
                occupant == crate::occupant::OccupantModel::WanSchimmels
            );
        }
    }

    #[test]
    fn smc_lowers_the_resonance_peak() {
        let cfg = TransmissibilityConfig { points: 6, f_min_hz: 1.0, f_max_hz: 2.5, ..Default::default() };
        let r = run(&System::default(), &cfg, ControllerKind::Smc, &|| {}).unwrap();
        let c = r.controlled.unwrap();
        assert!(c.peak.value < r.passive.peak.value, "{} vs {}", c.peak.value, r.passive.peak.value);
    }
}
