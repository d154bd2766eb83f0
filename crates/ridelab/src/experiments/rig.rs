//! The seat on the vibration platform under a controller: the paper's rig (Fig. 5) in
//! simulation, shared by the transmissibility, resonance and durability tests.

use crate::control::{Actuation, AnyController, ControllerKind, SemiActiveActuator};
use crate::error::Result;
use crate::scenario::Scenario;
use crate::seat::SeatState;
use crate::signal::{fit_sine, SineFit};
use crate::sim::{ClosedLoop, Plant, PlatformInput, PlatformMotion, SeatOnPlatform, SinePlatform};

/// What one integration step produced.
#[derive(Debug, Clone, Copy)]
pub struct RigSample {
    /// Time at the end of the step, s.
    pub t_s: f64,
    pub x: SeatState,
    /// Driver (cushion) acceleration q̈2, m/s².
    pub accel_m_s2: f64,
    pub platform: PlatformMotion,
    pub actuation: Actuation,
}

/// Builds the closed loop: the actual seat (plant), the controller `kind` (its model nominal).
pub fn sine_rig(
    scenario: &Scenario,
    kind: ControllerKind,
    platform: SinePlatform,
) -> Result<ClosedLoop<SeatOnPlatform<SinePlatform>>> {
    let damper = scenario.damper_model();
    let plant = SeatOnPlatform { seat: scenario.seat_actual(), damper, platform };
    ClosedLoop::new(
        plant,
        AnyController::build(kind, scenario)?,
        SemiActiveActuator::new(damper, scenario.control.field_lag_s),
        scenario.sim.dt_s,
        scenario.control.sample_rate_hz,
    )
}

/// Steps the loop from rest for `duration_s`, calling `on_step` after every step.
pub fn run_rig(
    lp: &mut ClosedLoop<SeatOnPlatform<SinePlatform>>,
    duration_s: f64,
    mut on_step: impl FnMut(&RigSample),
) {
    let dt = lp.dt_s();
    let n = (duration_s / dt).round() as usize;
    let mut x = SeatState::zeros();
    for i in 0..n {
        let t = i as f64 * dt;
        x = lp.step(t, &x);
        let t1 = (i + 1) as f64 * dt;
        let platform = lp.plant.platform.at(t1);
        let accel = lp.plant.derivative(&platform, &x, lp.held_force_n())[3];
        on_step(&RigSample { t_s: t1, x, accel_m_s2: accel, platform, actuation: *lp.actuation() });
    }
}

/// Fundamentals of a steady-state sine response.
#[derive(Debug, Clone, Copy)]
pub struct SineResponse {
    pub q2: SineFit,
    pub accel: SineFit,
    /// r.m.s. of the applied field over the fit window, kV/mm.
    pub field_rms_kv_mm: f64,
    /// Fraction of the fit window's samples at which the demand saturated the field.
    pub field_saturated_fraction: f64,
}

/// Runs the rig at `platform` for `settle_s` plus `measure_periods` whole periods and fits the
/// fundamentals over the measured periods. `history` receives every step.
pub fn sine_response(
    scenario: &Scenario,
    kind: ControllerKind,
    platform: SinePlatform,
    settle_s: f64,
    measure_periods: usize,
    mut history: impl FnMut(&RigSample),
) -> Result<SineResponse> {
    let mut lp = sine_rig(scenario, kind, platform)?;
    let dt = scenario.sim.dt_s;
    let period = 1.0 / platform.freq_hz;
    let settle = (settle_s / period).ceil() * period;
    let total = settle + measure_periods as f64 * period;
    let cap = (measure_periods as f64 * period / dt) as usize + 2;
    let (mut t, mut q2, mut acc) =
        (Vec::with_capacity(cap), Vec::with_capacity(cap), Vec::with_capacity(cap));
    let (mut field_sq, mut saturated) = (0.0, 0usize);
    run_rig(&mut lp, total, |s| {
        history(s);
        if s.t_s > settle + 0.5 * dt {
            t.push(s.t_s);
            q2.push(s.x[1]);
            acc.push(s.accel_m_s2);
            field_sq += s.actuation.field_kv_mm.powi(2);
            saturated += s.actuation.saturated as usize;
        }
    });
    let n = t.len().max(1) as f64;
    let fail = || crate::error::Error::Numerical("sine fit failed: too few samples per period".into());
    Ok(SineResponse {
        q2: fit_sine(&t, &q2, platform.freq_hz).ok_or_else(fail)?,
        accel: fit_sine(&t, &acc, platform.freq_hz).ok_or_else(fail)?,
        field_rms_kv_mm: (field_sq / n).sqrt(),
        field_saturated_fraction: saturated as f64 / n,
    })
}
