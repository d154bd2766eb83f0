//! Durability (the paper's Fig. 8): a long resonance excitation (1.6 Hz, ±20 mm, 30 min) while the
//! fluid heats. The lumped [`ThermalModel`](crate::damper::thermal::ThermalModel) takes the power
//! the damper dissipates; the viscosity falls with temperature (fluid.viscosity_temp_coeff_per_k),
//! so c_e falls, and the yield stress may change too (fluid.yield_temp_coeff_per_k). The
//! controller's model keeps the nominal c_e: it does not know the temperature.
//!
//! Memory stays bounded: one record per excitation cycle, not per step.

use super::rig::{sine_rig, RigTiming};
use crate::control::{Controller, ControllerKind};
use crate::damper::ErDamper;
use crate::error::{Error, Result};
use crate::occupant::Occupant;
use crate::scenario::sections::DurabilityConfig;
use crate::seat::Seat;
use crate::sim::{PlatformInput, SinePlatform};
use crate::system::System;
use serde::Serialize;

/// One excitation cycle.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CycleRecord {
    /// End of the cycle, s.
    pub time_s: f64,
    /// (max − min)/2 of the driver displacement q2 over the cycle, m.
    pub q2_amplitude_m: f64,
    /// (max − min)/2 of the suspension travel q1 − q0, m.
    pub travel_amplitude_m: f64,
    /// Fluid temperature at the end of the cycle, °C.
    pub temp_c: f64,
    /// c_e at that temperature, N·s/m.
    pub ce_ns_m: f64,
    /// Mean dissipated power over the cycle, W.
    pub power_w: f64,
    /// r.m.s. field over the cycle, kV/mm.
    pub field_rms_kv_mm: f64,
}

/// One controller's durability run.
#[derive(Debug, Clone, Serialize)]
pub struct DurabilityRun {
    /// The controller's name.
    pub controller: String,
    /// q2 amplitude of the first complete cycle after 10 s and of the last cycle, m.
    pub q2_amplitude_start_m: f64,
    /// q2 amplitude of the last cycle, m.
    pub q2_amplitude_end_m: f64,
    /// Relative change of the q2 amplitude from start to end, %.
    pub q2_amplitude_change_percent: f64,
    /// Fluid temperature at the end, °C.
    pub temp_end_c: f64,
    /// c_e at the end, N·s/m.
    pub ce_end_ns_m: f64,
    /// Every cycle.
    #[serde(skip)]
    pub cycles: Vec<CycleRecord>,
}

/// Result of `ridelab durability`.
#[derive(Debug, Clone, Serialize)]
pub struct DurabilityResult {
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// Excitation amplitude, m.
    pub amplitude_m: f64,
    /// Test length, s.
    pub duration_s: f64,
    /// C/G of the thermal model, s.
    pub thermal_time_constant_s: f64,
    /// Field off.
    pub passive: DurabilityRun,
    /// Under the chosen controller.
    pub controlled: DurabilityRun,
}

/// Runs one controller on the system's seat with its ER damper warmed by the thermal model;
/// `progress(fraction)` is called once per cycle.
pub fn run_one<C: Controller>(
    system: &System,
    cfg: &DurabilityConfig,
    controller: C,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<DurabilityRun> {
    let platform = SinePlatform { amplitude_m: cfg.amplitude_m, freq_hz: cfg.freq_hz };
    let name = controller.name().to_string();
    if system.damper.kind() != crate::damper::DamperModel::Er {
        return Err(Error::invalid(
            "damper.model",
            "er for the durability test (it heats the ER fluid)",
            format!("\"{}\"", system.damper.kind()),
        ));
    }
    let damper = system.er_damper.with_thermal(cfg.thermal);
    crate::with_occupant!(system.occupant(), |occupant| {
        run_seat(
            Seat::new(&system.seat, &system.elements, damper, occupant),
            system,
            cfg,
            controller,
            platform,
            name,
            progress,
        )
    })
}

/// [`run_one`] on `seat`.
fn run_seat<O: Occupant, C: Controller>(
    seat: Seat<ErDamper, O>,
    system: &System,
    cfg: &DurabilityConfig,
    controller: C,
    platform: SinePlatform,
    name: String,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<DurabilityRun> {
    let mut rig = sine_rig(seat, controller, platform, RigTiming::of(system))?;
    let dt = system.dt_s;
    crate::budget::steps("durability.duration_s", cfg.duration_s, "sim.dt_s", dt)?;
    let n = (cfg.duration_s / dt).round() as usize;
    let period = 1.0 / cfg.freq_hz;
    let mut cycles = Vec::with_capacity((cfg.duration_s / period) as usize + 1);
    let (mut q2_lo, mut q2_hi, mut tr_lo, mut tr_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    let (mut energy, mut field_sq, mut samples, mut cycle_start, mut next_end) =
        (0.0, 0.0, 0usize, 0.0, period);
    for _ in 0..n {
        let start = rig.advance();
        let t1 = rig.lp.time_s();
        let field = start.damper.field_kv_mm;
        let p = rig.lp.plant.base.motion.at(t1);
        let seat = &rig.lp.plant.seat;
        let x = seat.paper_state(&rig.lp.state().seat);
        // The power the step dissipated, as the thermal model took it: the state held over the
        // step at the velocity of its end.
        let power = seat.damper.dissipated_power_w(&start.damper, x[2] - p.v0_m_s);
        let warm = *rig.lp.damper_state();
        q2_lo = q2_lo.min(x[1]);
        q2_hi = q2_hi.max(x[1]);
        let travel = x[0] - p.q0_m;
        tr_lo = tr_lo.min(travel);
        tr_hi = tr_hi.max(travel);
        energy += power * dt;
        field_sq += field * field;
        samples += 1;
        if t1 + 0.5 * dt >= next_end {
            cycles.push(CycleRecord {
                time_s: t1,
                q2_amplitude_m: 0.5 * (q2_hi - q2_lo),
                travel_amplitude_m: 0.5 * (tr_hi - tr_lo),
                temp_c: warm.temp_c,
                ce_ns_m: warm.ce_ns_m,
                power_w: energy / (t1 - cycle_start),
                field_rms_kv_mm: (field_sq / samples as f64).sqrt(),
            });
            (q2_lo, q2_hi, tr_lo, tr_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
            (energy, field_sq, samples, cycle_start) = (0.0, 0.0, 0, t1);
            next_end += period;
            progress(t1 / cfg.duration_s);
        }
    }
    let start =
        cycles.iter().find(|c| c.time_s >= 10.0).or(cycles.first()).map(|c| c.q2_amplitude_m).unwrap_or(0.0);
    let end = cycles.last().map(|c| c.q2_amplitude_m).unwrap_or(0.0);
    let last = *rig.lp.damper_state();
    Ok(DurabilityRun {
        controller: name,
        q2_amplitude_start_m: start,
        q2_amplitude_end_m: end,
        q2_amplitude_change_percent: if start > 0.0 { 100.0 * (end / start - 1.0) } else { 0.0 },
        temp_end_c: last.temp_c,
        ce_end_ns_m: last.ce_ns_m,
        cycles,
    })
}

/// Passive against the built-in controller `kind`.
pub fn run(
    system: &System,
    cfg: &DurabilityConfig,
    kind: ControllerKind,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<DurabilityResult> {
    Ok(DurabilityResult {
        freq_hz: cfg.freq_hz,
        amplitude_m: cfg.amplitude_m,
        duration_s: cfg.duration_s,
        thermal_time_constant_s: cfg.thermal.time_constant_s(),
        passive: run_one(system, cfg, system.controller(ControllerKind::Passive)?, &|f| progress(0.5 * f))?,
        controlled: run_one(system, cfg, system.controller(kind)?, &|f| progress(0.5 + 0.5 * f))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_a_temperature_law_the_amplitude_stays_flat() {
        let mut s = System::default();
        s.er_damper.fluid.viscosity_temp_coeff_per_k = 0.0;
        s.er_damper.fluid.yield_temp_coeff_per_k = 0.0;
        let cfg = DurabilityConfig { duration_s: 120.0, ..Default::default() };
        let r = run_one(&s, &cfg, s.controller(ControllerKind::Passive).unwrap(), &|_| {}).unwrap();
        let late: Vec<f64> = r.cycles.iter().filter(|c| c.time_s > 10.0).map(|c| c.q2_amplitude_m).collect();
        let (lo, hi) = late.iter().fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
        assert!((hi - lo) / hi < 1e-6, "amplitude moved: {lo} .. {hi}");
        assert!(r.temp_end_c > cfg.thermal.initial_temp_c, "the damper still warms");
    }

    #[test]
    fn heated_passive_amplitude_follows_the_warm_linear_seat() {
        // The fluid warms slowly against the seat's dynamics, so the passive amplitude at any
        // time is the linear steady state with the c_e of that temperature.
        let s = System::default();
        let cfg = DurabilityConfig { duration_s: 600.0, ..Default::default() };
        let r = run_one(&s, &cfg, s.controller(ControllerKind::Passive).unwrap(), &|_| {}).unwrap();
        assert!(
            r.ce_end_ns_m < s.er_damper.ce_ns_m && r.temp_end_c > 30.0,
            "{} {}",
            r.ce_end_ns_m,
            r.temp_end_c
        );
        let mut warm = s.linear_seat();
        warm.c1 = r.ce_end_ns_m;
        let expected = cfg.amplitude_m * warm.transmissibility(cfg.freq_hz).norm();
        let got = r.q2_amplitude_end_m;
        assert!((got / expected - 1.0).abs() < 2e-3, "{got} vs {expected}");
    }
}
