//! The seat on the vibration platform under a controller: the paper's rig (Fig. 5) in
//! simulation, shared by the transmissibility, resonance and durability tests.

use crate::control::{Actuation, Controller};
use crate::cosim::SeatBlock;
use crate::damper::Damper;
use crate::error::Result;
use crate::occupant::Occupant;
use crate::seat::{PaperState, Seat};
use crate::signal::{fit_sine, SineFit};
use crate::sim::{PlatformInput, PlatformMotion, Prescribed, SinePlatform};
use crate::system::System;

/// The seat block on a sine platform.
pub type SineRig<D, O, C> = Rig<SinePlatform, D, O, C>;

/// What one integration step produced.
#[derive(Debug, Clone, Copy)]
pub struct RigSample {
    /// Time at the end of the step, s.
    pub t_s: f64,
    /// The paper's X = [q1, q2, q̇1, q̇2] at that time.
    pub x: PaperState,
    /// Cushion (seat-contact) acceleration q̈2, m/s².
    pub accel_m_s2: f64,
    /// Head acceleration, m/s² (NaN for an occupant without a head).
    pub head_m_s2: f64,
    /// The platform at that time.
    pub platform: PlatformMotion,
    /// What the stage did at the last sample.
    pub actuation: Actuation,
    /// The end-stop buffers' force on the platform, N (0 where they are not modelled).
    pub end_stop_force_n: f64,
}

/// How a rig test is run: the integration step and the controller's rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigTiming {
    /// RK4 step, s.
    pub dt_s: f64,
    /// Controller sample rate, Hz.
    pub sample_rate_hz: f64,
}

impl RigTiming {
    /// The system's step and controller rate.
    pub fn of(system: &System) -> Self {
        Self { dt_s: system.dt_s, sample_rate_hz: system.control.sample_rate_hz }
    }
}

/// The seat on a sine platform under `controller`.
pub fn sine_rig<D: Damper, O: Occupant, C: Controller>(
    seat: Seat<D, O>,
    controller: C,
    platform: SinePlatform,
    timing: RigTiming,
) -> Result<SineRig<D, O, C>> {
    SeatBlock::new(seat, Prescribed { motion: platform }, controller, timing.dt_s, timing.sample_rate_hz)
}

/// The seat block on any prescribed platform.
pub type Rig<P, D, O, C> = SeatBlock<Prescribed<P>, D, O, C>;

/// Steps the rig from rest for `duration_s`, calling `on_step` after every step.
pub fn run_rig<P: PlatformInput, D: Damper, O: Occupant, C: Controller>(
    rig: &mut Rig<P, D, O, C>,
    duration_s: f64,
    mut on_step: impl FnMut(&RigSample),
) {
    let n = (duration_s / rig.lp.dt_s()).round() as usize;
    for _ in 0..n {
        rig.advance();
        let t1 = rig.lp.time_s();
        let platform = rig.lp.plant.base.motion.at(t1);
        let seat = &rig.lp.plant.seat;
        let slope = rig.lp.slope_now();
        let accel = seat.cushion_accel(&rig.lp.state().seat, &slope.seat);
        let head = seat.occupant.head_accel(&slope.seat.occupant).unwrap_or(f64::NAN);
        let x = seat.paper_state(&rig.lp.state().seat);
        let stroke = seat.stroke(&rig.lp.state().seat, platform.q0_m, platform.v0_m_s);
        on_step(&RigSample {
            end_stop_force_n: seat.elements.end_stops.force_n(stroke),
            t_s: t1,
            x,
            accel_m_s2: accel,
            head_m_s2: head,
            platform,
            actuation: *rig.lp.actuation(),
        });
    }
}

/// Fundamentals of a steady-state sine response.
#[derive(Debug, Clone, Copy)]
pub struct SineResponse {
    /// Of q2.
    pub q2: SineFit,
    /// Of q̈2.
    pub accel: SineFit,
    /// Of the head's acceleration, for occupants that have a head.
    pub head_accel: Option<SineFit>,
    /// r.m.s. of the applied command over the fit window, in the damper's unit.
    pub command_rms: f64,
    /// Fraction of the fit window's samples at which the demand saturated the damper.
    pub saturated_fraction: f64,
}

/// Runs the rig at `platform` for `settle_s` plus `measure_periods` whole periods and fits the
/// fundamentals over the measured periods. `history` receives every step.
#[allow(clippy::too_many_arguments)]
pub fn sine_response<D: Damper, O: Occupant, C: Controller>(
    seat: Seat<D, O>,
    controller: C,
    timing: RigTiming,
    platform: SinePlatform,
    settle_s: f64,
    measure_periods: usize,
    mut history: impl FnMut(&RigSample),
) -> Result<SineResponse> {
    let mut rig = sine_rig(seat, controller, platform, timing)?;
    let dt = timing.dt_s;
    let period = 1.0 / platform.freq_hz;
    let settle = (settle_s / period).ceil() * period;
    let total = settle + measure_periods as f64 * period;
    let cap = (measure_periods as f64 * period / dt) as usize + 2;
    let (mut t, mut q2, mut acc, mut head) =
        (Vec::with_capacity(cap), Vec::with_capacity(cap), Vec::with_capacity(cap), Vec::with_capacity(cap));
    let (mut field_sq, mut saturated) = (0.0, 0usize);
    run_rig(&mut rig, total, |s| {
        history(s);
        if s.t_s > settle + 0.5 * dt {
            t.push(s.t_s);
            q2.push(s.x[1]);
            acc.push(s.accel_m_s2);
            head.push(s.head_m_s2);
            field_sq += s.actuation.applied.powi(2);
            saturated += s.actuation.saturated as usize;
        }
    });
    let n = t.len().max(1) as f64;
    let fail = || crate::error::Error::Numerical("sine fit failed: too few samples per period".into());
    Ok(SineResponse {
        q2: fit_sine(&t, &q2, platform.freq_hz).ok_or_else(fail)?,
        accel: fit_sine(&t, &acc, platform.freq_hz).ok_or_else(fail)?,
        head_accel: if head.iter().all(|h| h.is_finite()) {
            fit_sine(&t, &head, platform.freq_hz)
        } else {
            None
        },
        command_rms: (field_sq / n).sqrt(),
        saturated_fraction: saturated as f64 / n,
    })
}
