//! The response at resonance (the paper's Fig. 7): time histories of the driver displacement,
//! acceleration and field, uncontrolled against controlled.

use super::rig::{sine_response, RigTiming};
use crate::comfort::{EndStopMetrics, EndStopTally};
use crate::control::{Controller, ControllerKind};
use crate::damper::Damper;
use crate::error::Result;
use crate::grid::by_command::ByCommand;
use crate::occupant::Occupant;
use crate::scenario::sections::SineTestConfig;
use crate::seat::Seat;
use crate::sim::SinePlatform;
use crate::system::System;
use serde::Serialize;

/// Time histories of one run, decimated to at most ~5000 points.
#[derive(Debug, Clone, Default, Serialize)]
pub struct History {
    /// s.
    pub time_s: Vec<f64>,
    /// Platform, m.
    pub q0_m: Vec<f64>,
    /// Occupant's seat-contact point, m.
    pub q2_m: Vec<f64>,
    /// Its acceleration, m/s².
    pub accel_m_s2: Vec<f64>,
    /// The applied command, in the damper's unit (its signal is `command_signal`).
    pub command: Vec<f64>,
    /// The damper's command signal's name (`field_kv_mm` for ER).
    pub command_signal: &'static str,
}

/// Steady-state summary of one run.
#[derive(Debug, Clone, Serialize)]
pub struct SineSummary {
    /// The controller's name.
    pub controller: String,
    /// Fundamental amplitude of q2, m.
    pub q2_amplitude_m: f64,
    /// Fundamental amplitude of q̈2, m/s².
    pub accel_amplitude_m_s2: f64,
    /// Fundamental amplitude of the head's acceleration, m/s², for occupants with a head.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head_accel_amplitude_m_s2: Option<f64>,
    /// r.m.s. applied command over the fitted periods (`field_rms_kv_mm` for ER).
    #[serde(flatten)]
    pub command_rms: ByCommand<f64>,
    /// Fraction of the fitted periods' samples at which the demand saturated the damper
    /// (`field_saturated_fraction` for ER).
    #[serde(flatten)]
    pub saturated_fraction: ByCommand<f64>,
    /// The time histories.
    #[serde(skip)]
    pub history: History,
    /// How hard the run met the end-stop buffers, over the whole run (their gap `None` where
    /// they are counted only).
    #[serde(skip)]
    pub end_stops: Option<EndStopMetrics>,
}

/// Result of `ridelab sine`.
#[derive(Debug, Clone, Serialize)]
pub struct SineResult {
    /// Platform frequency, Hz.
    pub freq_hz: f64,
    /// Platform amplitude, m.
    pub amplitude_m: f64,
    /// The occupant's mass, kg.
    pub driver_mass_kg: f64,
    /// Field off.
    pub passive: SineSummary,
    /// Under the chosen controller.
    pub controlled: SineSummary,
    /// How hard the two runs met the end-stop buffers (the worse of them), where the buffers
    /// are modelled.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_stops: Option<EndStopMetrics>,
}

/// One run of any seat under any controller.
pub fn one<D: Damper, O: Occupant, C: Controller>(
    seat: Seat<D, O>,
    controller: C,
    timing: RigTiming,
    cfg: &SineTestConfig,
) -> Result<SineSummary> {
    let platform = SinePlatform { amplitude_m: cfg.amplitude_m, freq_hz: cfg.freq_hz };
    let steps = crate::budget::steps("sine.duration_s", cfg.duration_s, "sim.dt_s", timing.dt_s)?;
    let every = (steps / 5000).max(1);
    let mut h = History::default();
    let mut i = 0usize;
    let periods = (cfg.duration_s * cfg.freq_hz / 2.0).floor() as usize;
    let settle = cfg.duration_s - periods as f64 / cfg.freq_hz;
    let name = controller.name().to_string();
    let signal = seat.damper.command_signal();
    h.command_signal = signal.name;
    let mut stops = EndStopTally::new(seat.elements.end_stops.gap_m());
    let r = sine_response(seat, controller, timing, platform, settle, periods, |s| {
        stops.push(s.x[0] - s.platform.q0_m, s.end_stop_force_n);
        if i.is_multiple_of(every) {
            h.time_s.push(s.t_s);
            h.q0_m.push(s.platform.q0_m);
            h.q2_m.push(s.x[1]);
            h.accel_m_s2.push(s.accel_m_s2);
            h.command.push(s.actuation.applied);
        }
        i += 1;
    })?;
    Ok(SineSummary {
        controller: name,
        q2_amplitude_m: r.q2.amplitude,
        accel_amplitude_m_s2: r.accel.amplitude,
        head_accel_amplitude_m_s2: r.head_accel.map(|f| f.amplitude),
        command_rms: ByCommand::new(signal, "rms", r.command_rms),
        saturated_fraction: ByCommand::new(signal, "saturated_fraction", r.saturated_fraction),
        history: h,
        end_stops: stops.metrics(),
    })
}

/// Passive against the built-in controller `kind` at the configured frequency and amplitude.
pub fn run(system: &System, cfg: &SineTestConfig, kind: ControllerKind) -> Result<SineResult> {
    let timing = RigTiming::of(system);
    let passive = crate::with_seat!(system, |seat| one(
        seat,
        system.controller(ControllerKind::Passive)?,
        timing,
        cfg
    ))?;
    let controlled = crate::with_seat!(system, |seat| one(seat, system.controller(kind)?, timing, cfg))?;
    let end_stops = passive.end_stops.zip(controlled.end_stops).map(|(a, b)| EndStopMetrics::worst([a, b]));
    Ok(SineResult {
        freq_hz: cfg.freq_hz,
        amplitude_m: cfg.amplitude_m,
        driver_mass_kg: system.seat.driver_mass_kg,
        passive,
        controlled,
        end_stops,
    })
}
