//! The model's prediction of a measured test (step 2 of [`super`]).

use super::measured::{DrivenFloor, MeasuredTest};
use crate::control::{Controller, ReplayedCommand};
use crate::cosim::SeatBlock;
use crate::damper::Damper;
use crate::error::{Error, Result};
use crate::experiments::rig::run_rig;
use crate::occupant::Occupant;
use crate::seat::Seat;
use crate::sim::Prescribed;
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
    let out = crate::with_seat!(system, |seat| match replay {
        Some(r) => run(seat, r, system, m, floor, per),
        None => run(seat, controller, system, m, floor, per),
    })?;
    Ok(out)
}

fn run<D: Damper, O: Occupant, C: Controller>(
    seat: Seat<D, O>,
    controller: C,
    system: &System,
    m: &MeasuredTest,
    floor: &DrivenFloor,
    per: usize,
) -> Result<Prediction> {
    let base = Prescribed { motion: floor.platform.clone() };
    let mut rig = SeatBlock::new(seat, base, controller, system.dt_s, system.control.sample_rate_hz)?;
    let n = m.len();
    let mut p = Prediction {
        cushion_accel_m_s2: Vec::with_capacity(n),
        travel_m: Vec::with_capacity(n),
        command: Vec::with_capacity(n),
        model_step_s: system.dt_s,
    };
    p.cushion_accel_m_s2.push(0.0);
    p.travel_m.push(0.0);
    p.command.push(rig.lp.actuation().applied);
    let mut step = 0;
    run_rig(&mut rig, (n - 1) as f64 * m.dt_s, |s| {
        step += 1;
        if step % per == 0 {
            p.cushion_accel_m_s2.push(s.accel_m_s2);
            p.travel_m.push(s.x[0] - s.platform.q0_m);
            p.command.push(s.actuation.applied);
        }
    });
    if !rig.lp.is_finite() {
        return Err(Error::Numerical("the model diverged on the measured floor".into()));
    }
    p.cushion_accel_m_s2.resize(n, 0.0);
    p.travel_m.resize(n, 0.0);
    p.command.resize(n, 0.0);
    Ok(p)
}
