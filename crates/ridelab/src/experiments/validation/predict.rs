//! The model's prediction of a measured test (step 2 of [`super`]).

use super::measured::{DrivenFloor, MeasuredTest};
use crate::control::{Actuation, Controller, ReplayedCommand};
use crate::cosim::SeatBlock;
use crate::error::{Error, Result};
use crate::experiments::rig::{run_rig, RigSample};
use crate::sim::{PlatformInput, Prescribed};
use crate::system::System;

/// What the model predicts at the measurement's samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    /// The cushion acceleration, m/s² (0 at the first sample: the model starts at rest).
    pub cushion_accel_m_s2: Vec<f64>,
    /// The suspension travel q1 − q0, m.
    pub travel_m: Vec<f64>,
    /// The damper's command, in its unit.
    pub command: Vec<f64>,
    /// The model's integration step, s.
    pub model_step_s: f64,
}

/// The integration steps per sample interval `dt_s` (of the column `what`): a whole number of
/// `sim.dt_s`.
pub(super) fn steps_per_sample(system: &System, dt_s: f64, what: &str) -> Result<usize> {
    let ratio = dt_s / system.dt_s;
    let n = ratio.round();
    if n >= 1.0 && (ratio - n).abs() <= 1e-6 * ratio {
        return Ok(n as usize);
    }
    let per = ratio.ceil().max(1.0);
    Err(Error::invalid(
        what,
        format!(
            "a sample interval that is a whole number of sim.dt_s = {} s (e.g. --set sim.dt_s={} --set control.sample_rate_hz={})",
            system.dt_s,
            dt_s / per,
            per / dt_s
        ),
        format!("{dt_s} s"),
    ))
}

/// The model's prediction of `m` on `floor` (step 2 of the module's doc): the scenario's seat
/// under `controller`, or under `m`'s logged command when it has one.
pub fn predict<C: Controller>(
    system: &System,
    controller: C,
    m: &MeasuredTest,
    floor: &DrivenFloor,
) -> Result<Prediction> {
    let per = steps_per_sample(system, m.dt_s, "time_s")?;
    let replay = match &m.command {
        Some((column, c)) => {
            Some(ReplayedCommand::new(column, m.dt_s, c.clone(), system.damper.command_range())?)
        }
        None => None,
    };
    let n = m.len();
    let mut p = Prediction {
        cushion_accel_m_s2: Vec::with_capacity(n),
        travel_m: Vec::with_capacity(n),
        command: Vec::with_capacity(n),
        model_step_s: system.dt_s,
    };
    // At rest at t = 0, the command the closed loop starts from.
    p.cushion_accel_m_s2.push(0.0);
    p.travel_m.push(0.0);
    p.command.push(Actuation::default().applied);
    let mut record = |s: &RigSample| {
        p.cushion_accel_m_s2.push(s.accel_m_s2);
        p.travel_m.push(s.x[0] - s.platform.q0_m);
        p.command.push(s.actuation.applied);
    };
    let (samples, diverged) = (n - 1, "the model diverged on the measured floor");
    match replay {
        Some(r) => sampled_run(system, r, &floor.platform, per, samples, diverged, &mut record)?,
        None => sampled_run(system, controller, &floor.platform, per, samples, diverged, &mut record)?,
    }
    p.cushion_accel_m_s2.resize(n, 0.0);
    p.travel_m.resize(n, 0.0);
    p.command.resize(n, 0.0);
    Ok(p)
}

/// The seat of `system` (its damper, occupant and elements) under `controller` on the platform
/// `motion`, from rest at t = 0, for `samples` sample intervals of `per` integration steps:
/// `on_sample` sees the rig at the end of each interval. A run that diverges is the error
/// `diverged`. The prediction of a measured test and the making of a synthetic one both run so.
pub(super) fn sampled_run<P: PlatformInput + Clone, C: Controller>(
    system: &System,
    controller: C,
    motion: &P,
    per: usize,
    samples: usize,
    diverged: &str,
    mut on_sample: impl FnMut(&RigSample),
) -> Result<()> {
    let (dt_s, rate_hz) = (system.dt_s, system.control.sample_rate_hz);
    crate::with_seat!(system, |seat| {
        let mut rig = SeatBlock::new(seat, Prescribed { motion: motion.clone() }, controller, dt_s, rate_hz)?;
        let mut step = 0;
        run_rig(&mut rig, (samples * per) as f64 * dt_s, |s| {
            step += 1;
            if step % per == 0 {
                on_sample(s);
            }
        });
        if rig.lp.is_finite() {
            Ok(())
        } else {
            Err(Error::Numerical(diverged.into()))
        }
    })
}
