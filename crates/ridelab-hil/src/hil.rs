//! The hardware-in-the-loop run: the truck model in real time, its cabin floor sent to a seat
//! rig, the rig's sensors through the state estimate into the controller, and the field back.

use crate::error::{HilError, HilOption};
use crate::estimator::SeatEstimator;
use crate::executive::{pin_to_core, set_realtime_priority, Executive, Percentiles};
use crate::protocol::{status, Command, RigLimits, Sample};
use crate::rig::{damper_quantity, FaultCounters, Rig};
use ridelab::comfort::{RideMetrics, RideSample};
use ridelab::control::{actuate, Controller, Observation};
use ridelab::damper::{Damper, Stroke};
use ridelab::ride::{self, RideConfig, RideSummary};
use ridelab::road::MeasuredProfile;
use ridelab::seat::PaperState;
use ridelab::sim::{rk4_step_with_inputs, Base, TruckOnRoad};
use ridelab::truck::{self, TruckState};
use ridelab::System;
use serde::Serialize;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// What the controller is given as X.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StateSource {
    /// The Kalman estimate from the LVDT and the accelerometer (what a real rig allows).
    Estimate,
    /// The simulated rig's true state (for checks against `ridelab ride`).
    Truth,
}

/// Settings of a run.
#[derive(Debug, Clone, Copy)]
pub struct HilOptions {
    /// Loop rate, Hz.
    pub rate_hz: f64,
    /// Run the same loop without waiting for the deadlines.
    pub as_fast_as_possible: bool,
    /// Periods without a valid sample after which the loop goes fail-safe.
    pub watchdog_periods: u32,
    /// Time to ramp the held platform command to rest in the fail-safe stop, s.
    pub ramp_s: f64,
    /// What the controller is given as X.
    pub state: StateSource,
    /// Pin the loop thread to this CPU.
    pub pin_cpu: Option<usize>,
    /// Run the loop thread under SCHED_FIFO at this priority (1–99; Linux, needs privileges).
    pub rt_priority: Option<i32>,
    /// How long to wait for a sample when running as fast as possible.
    pub reply_timeout: Duration,
    /// LVDT noise variance the estimator assumes, m².
    pub lvdt_var_m2: f64,
    /// Accelerometer noise variance the estimator assumes, (m/s²)².
    pub accel_var: f64,
    /// The estimator's process noise, m/s².
    pub accel_process_m_s2: f64,
}

impl Default for HilOptions {
    fn default() -> Self {
        Self {
            rate_hz: 1000.0,
            as_fast_as_possible: false,
            watchdog_periods: 50,
            ramp_s: 1.0,
            state: StateSource::Estimate,
            pin_cpu: None,
            rt_priority: None,
            reply_timeout: Duration::from_millis(200),
            lvdt_var_m2: 1e-10,
            accel_var: 1e-4,
            accel_process_m_s2: 5.0,
        }
    }
}

/// The fastest loop accepted, Hz (a 50 µs period: a UDP round trip on loopback takes ≈ 13 µs).
pub const MAX_RATE_HZ: f64 = 20_000.0;
/// The longest watchdog accepted, s: a fail-safe that waits longer than this is none.
pub const MAX_WATCHDOG_S: f64 = 1.0;
/// The most ticks of a run (its timing statistics keep two numbers per tick): 2^26, 18.6 h at 1 kHz.
pub const MAX_TICKS: u64 = 1 << 26;

impl HilOptions {
    /// Checks the options before anything runs or is written: rate, watchdog, priority range
    /// and that the CPU to pin to exists.
    pub fn validate(&self) -> Result<(), HilError> {
        if !(self.rate_hz.is_finite() && self.rate_hz > 0.0 && self.rate_hz <= MAX_RATE_HZ) {
            return Err(HilError::option(
                HilOption::RateHz,
                format!("must be > 0 and at most {MAX_RATE_HZ} Hz, got {:?}", self.rate_hz),
            ));
        }
        let most = (MAX_WATCHDOG_S * self.rate_hz).floor().max(1.0) as u32;
        if self.watchdog_periods == 0 || self.watchdog_periods > most {
            return Err(HilError::option(
                HilOption::WatchdogPeriods,
                format!(
                    "must be 1 to {most} periods ({MAX_WATCHDOG_S} s at {} Hz), got {}",
                    self.rate_hz, self.watchdog_periods
                ),
            ));
        }
        if let Some(p) = self.rt_priority {
            crate::executive::check_priority(p)
                .map_err(|e| HilError::option(HilOption::RtPriority, format!("{p}: {e}")))?;
        }
        if let Some(c) = self.pin_cpu {
            crate::executive::check_core(c)
                .map_err(|e| HilError::option(HilOption::PinCpu, format!("{c}: {e}")))?;
        }
        Ok(())
    }
}

/// One line of the per-tick log.
#[derive(Debug, Clone, Copy, Default)]
pub struct TickLog {
    /// The tick.
    pub tick: u64,
    /// Its time in the simulation, s.
    pub time_s: f64,
    /// Wake-up after the deadline, µs.
    pub jitter_us: f64,
    /// Work of the tick, µs.
    pub compute_us: f64,
    /// Platform command (the cabin floor), m.
    pub platform_cmd_m: f64,
    /// The damper command sent, in the damper's unit (field kV/mm for ER, coil voltage V for MR).
    pub command: f64,
    /// The LVDT of the sample used this tick (NaN when none arrived), m.
    pub lvdt_m: f64,
    /// The accelerometer of that sample, m/s².
    pub accel_m_s2: f64,
    /// The measured platform of that sample, m.
    pub platform_m: f64,
    /// The state estimate X̂.
    pub estimate: PaperState,
    /// The simulated rig's true state (NaN for a real rig).
    pub truth: PaperState,
    /// The tick is part of the fail-safe stop.
    pub failsafe: bool,
}

/// Timing statistics of a run.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Timing {
    /// Loop rate, Hz.
    pub rate_hz: f64,
    /// Whether the loop waited for its deadlines.
    pub real_time: bool,
    /// The CPU the loop was pinned to.
    pub pinned_cpu: Option<usize>,
    /// SCHED_FIFO priority of the loop thread, if it ran under it.
    pub rt_priority: Option<i32>,
    /// Wake-up after the deadline, µs.
    pub period_jitter_us: Percentiles,
    /// Work per tick, µs.
    pub compute_us: Percentiles,
    /// Ticks whose work overran the next deadline.
    pub deadline_misses: u64,
}

/// Result of a run.
#[derive(Debug, Clone, Serialize)]
pub struct HilReport {
    /// Ticks run (before any fail-safe stop).
    pub ticks: u64,
    /// The controller's name.
    pub controller: String,
    /// What the controller was given as X.
    pub state_source: StateSource,
    /// Timing statistics.
    pub timing: Timing,
    /// What went wrong on the link.
    pub faults: FaultCounters,
    /// Whether the run ended in the fail-safe stop.
    pub failsafe: bool,
    /// Why.
    pub failsafe_reason: Option<String>,
    /// The same comfort summary as `ridelab ride` (absent when the run ended in its run-in).
    pub ride: Option<RideSummary>,
    /// r.m.s. of estimate − truth for q1, q2 (m), q̇1, q̇2 (m/s), simulated rig only.
    pub estimation_error_rms: Option<[f64; 4]>,
}

/// The ride the loop runs: its configuration and, for `file:` roads, the measured profile.
#[derive(Debug, Clone, Copy)]
pub struct RideInput<'a> {
    /// Road, speed, durations, seed.
    pub cfg: &'a RideConfig,
    /// The measured profile of a `file:` road.
    pub profile: Option<&'a MeasuredProfile>,
}

impl<'a> From<&'a RideConfig> for RideInput<'a> {
    fn from(cfg: &'a RideConfig) -> Self {
        Self { cfg, profile: None }
    }
}

/// The rig at rest, before the first answer.
const REST: Sample = Sample { lvdt_m: 0.0, accel_m_s2: 0.0, platform_m: 0.0, status: status::OK };
/// What the log shows for a tick without a sample.
const NO_SAMPLE: Sample = Sample { lvdt_m: f64::NAN, accel_m_s2: f64::NAN, platform_m: f64::NAN, status: 0 };

/// Runs the loop against `rig` until the ride's run-in plus ride time is over, the watchdog
/// fires or `interrupt` is set: the system's truck in real time on the road of `ride`, the
/// controller on the state estimate through the semi-active stage for the system's damper.
/// `log` receives every tick. On a fault the report comes back with `failsafe` set together with
/// the error.
pub fn run<'r, C: Controller, R: Rig + ?Sized>(
    system: &System,
    ride: impl Into<RideInput<'r>>,
    controller: C,
    rig: &mut R,
    opts: &HilOptions,
    interrupt: &AtomicBool,
    log: &mut dyn FnMut(&TickLog),
) -> Result<(HilReport, Option<HilError>), HilError> {
    let ride = ride.into();
    ridelab::with_damper!(system.damper, |damper| {
        run_with(damper, system, ride, controller, rig, opts, interrupt, log)
    })
}

/// [`run`] with the host's model of the seat's damper, `damper`.
#[allow(clippy::too_many_arguments)]
fn run_with<C: Controller, R: Rig + ?Sized, D: Damper>(
    damper: D,
    system: &System,
    ride: RideInput<'_>,
    mut controller: C,
    rig: &mut R,
    opts: &HilOptions,
    interrupt: &AtomicBool,
    log: &mut dyn FnMut(&TickLog),
) -> Result<(HilReport, Option<HilError>), HilError> {
    if system.truck.feels_seat() {
        return Err(HilError::Config(
            "truck.coupling = \"two-way\" cannot run in the loop: the rig's seat does not load the simulated cabin (use one-way)".into(),
        ));
    }
    opts.validate()?;
    let RideInput { cfg: ride_cfg, profile } = ride;
    let dt = 1.0 / opts.rate_hz;
    let ticks = ((ride_cfg.warmup_s + ride_cfg.duration_s) * opts.rate_hz).round();
    if ticks.is_nan() || ticks > MAX_TICKS as f64 {
        return Err(HilError::Config(format!(
            "ride.warmup_s + ride.duration_s = {} s at {} Hz needs {ticks} ticks; the most accepted is {MAX_TICKS} ({} s)",
            ride_cfg.warmup_s + ride_cfg.duration_s,
            opts.rate_hz,
            MAX_TICKS as f64 / opts.rate_hz
        )));
    }
    let limits = rig.limits();
    let quantity = damper_quantity(&damper)?;
    if quantity != limits.quantity {
        return Err(HilError::Config(format!(
            "the damper's command is in {} but the rig's damper takes {}",
            quantity.unit(),
            limits.quantity.unit()
        )));
    }
    let eigs = ridelab::linear::eigenvalues(&truck::state_matrix(&system.truck));
    ridelab::sim::check_step("truck (loop period)", dt, &eigs)?;
    if let Some(c) = opts.pin_cpu {
        pin_to_core(c).map_err(|e| HilError::option(HilOption::PinCpu, format!("{c}: {e}")))?;
    }
    if let Some(p) = opts.rt_priority {
        set_realtime_priority(p).map_err(|e| HilError::option(HilOption::RtPriority, format!("{p}: {e}")))?;
    }
    let (spec, road) = ride::RideRoad::sample(system, ride_cfg, profile)?;
    let (_, speed) = ride_cfg.road_and_speed(&system.roads)?;
    // The host's model of the damper: the semi-active stage inverts it and the estimator
    // predicts with it; the damper itself is on the rig.
    let mut damper_state = damper.initial_state();
    let mut estimator = SeatEstimator::new(
        &system.nominal_seat(),
        dt,
        opts.lvdt_var_m2,
        opts.accel_var,
        opts.accel_process_m_s2,
    );
    let base = TruckOnRoad { truck: system.truck, road: &road };
    let warm = (ride_cfg.warmup_s / dt).round() as u64;
    let n = (ride_cfg.duration_s / dt).round() as u64;
    let mut metrics = RideMetrics::new(ride::metrics_config(ride_cfg, dt, None), n as usize)?;
    let mut exec = Executive::new(Duration::from_secs_f64(dt), opts.as_fast_as_possible);
    let (mut jitter, mut compute) =
        (Vec::with_capacity((warm + n) as usize), Vec::with_capacity((warm + n) as usize));
    let (mut misses, mut silent, mut err_sq, mut err_n) = (0u64, 0u32, [0.0f64; 4], 0u64);
    let mut z = TruckState::zeros();
    let mut last_cmd = 0.0;
    let mut last_stroke: Option<Stroke> = None;
    let mut failure: Option<HilError> = None;
    let mut held = REST;
    let mut last_valid: Option<(u64, Sample)> = None;
    let (mut status_faults, mut implausible) = (0u64, 0u64);
    let mut tick = 0u64;
    while tick < warm + n {
        let timing = exec.wait();
        let work = Instant::now();
        let t = tick as f64 * dt;
        if interrupt.load(Ordering::Relaxed) {
            failure = Some(HilError::Interrupted);
            break;
        }
        let sample: Option<Sample> = if tick == 0 {
            Some(REST)
        } else {
            let wait = if opts.as_fast_as_possible { opts.reply_timeout } else { Duration::ZERO };
            let got = rig.receive((tick - 1) as u32, wait)?;
            status_faults += u64::from(got.is_some_and(|s| s.status != status::OK));
            let ok = got.filter(|s| s.status == status::OK);
            let fine = ok.filter(|s| plausible(s, last_valid.as_ref(), tick, dt, &limits));
            implausible += u64::from(ok.is_some() && fine.is_none());
            fine
        };
        let truth = rig.truth();
        match sample {
            Some(s) => {
                silent = 0;
                last_valid = Some((tick, s));
                estimator.correct(s.lvdt_m, s.accel_m_s2, s.platform_m);
            }
            None => {
                silent += 1;
                if silent >= opts.watchdog_periods {
                    failure = Some(HilError::Watchdog { periods: silent, tick });
                    break;
                }
            }
        }
        let inputs = [base.input(t), base.input(t + 0.5 * dt), base.input(t + dt)];
        let (q0, v0) = base.floor(&inputs[0], &z);
        let x = match (opts.state, truth) {
            (StateSource::Truth, Some(tr)) => tr,
            _ => estimator.state(),
        };
        if let Some(tr) = truth {
            let est = estimator.state();
            for i in 0..4 {
                err_sq[i] += (est[i] - tr[i]).powi(2);
            }
            err_n += 1;
        }
        let obs = Observation { t_s: t, x, q0, v0 };
        // The host's model of the damper follows the stroke it observes (the internal variables
        // of an MR damper, the temperature of a heated ER damper) over the last period.
        let stroke = obs.stroke();
        damper.end_step(&mut damper_state, last_stroke.unwrap_or(stroke), stroke, dt);
        last_stroke = Some(stroke);
        let demand = controller.demand(&obs);
        let act = actuate(&damper, &mut damper_state, obs.stroke(), demand);
        damper.begin_step(&mut damper_state, dt);
        let applied = damper.applied_command(&damper_state);
        let cmd = Command { platform_m: q0, platform_velocity_m_s: v0, command: act.command, quantity };
        if let Some(why) = limits.refuse(&cmd) {
            failure = Some(HilError::Limit { tick, why });
            break;
        }
        rig.send(tick as u32, timing.elapsed_us, &cmd)?;
        last_cmd = q0;
        estimator.predict(q0, v0, damper.controllable_force_n(&damper_state, obs.stroke(), applied));
        let (next, dz) = rk4_step_with_inputs(&z, dt, inputs, |r, z| base.derivative(r, z, 0.0));
        if let Some(s) = sample {
            held = s;
        }
        if tick >= warm {
            // A lost sample is held (zero-order) in the metrics; it is counted in `faults.lost`.
            metrics.push(&RideSample {
                cushion_m_s2: held.accel_m_s2,
                floor_m_s2: base.floor_accel(&inputs[0], &z, &dz),
                travel_m: held.lvdt_m,
                command: applied,
                saturated: act.saturated,
                road_m: inputs[0].front_m,
                // The rig measures the cushion, not the occupant's head, nor its buffers' force.
                head_m_s2: f64::NAN,
                end_stop_force_n: 0.0,
            });
        }
        z = next;
        let spent = work.elapsed().as_secs_f64() * 1e6;
        if exec.missed() {
            misses += 1;
        }
        jitter.push(timing.jitter_us);
        compute.push(spent);
        let s = sample.unwrap_or(NO_SAMPLE);
        log(&TickLog {
            tick,
            time_s: t,
            jitter_us: timing.jitter_us,
            compute_us: spent,
            platform_cmd_m: q0,
            command: act.command,
            lvdt_m: s.lvdt_m,
            accel_m_s2: s.accel_m_s2,
            platform_m: s.platform_m,
            estimate: estimator.state(),
            truth: truth.unwrap_or(PaperState::repeat(f64::NAN)),
            failsafe: false,
        });
        tick += 1;
    }
    if failure.is_some() {
        // Fail-safe: the damper at its passive command (field off), the platform command held,
        // then ramped to rest.
        let passive =
            Command { platform_m: 0.0, platform_velocity_m_s: 0.0, command: limits.command_min, quantity };
        let ramp = (opts.ramp_s * opts.rate_hz).round().max(1.0) as u64;
        for i in 0..=ramp {
            let timing = exec.wait();
            let p = last_cmd * (1.0 - i as f64 / ramp as f64);
            let _ = rig.send((tick + i) as u32, timing.elapsed_us, &Command { platform_m: p, ..passive });
            log(&TickLog {
                tick: tick + i,
                time_s: (tick + i) as f64 * dt,
                platform_cmd_m: p,
                command: passive.command,
                failsafe: true,
                lvdt_m: f64::NAN,
                accel_m_s2: f64::NAN,
                platform_m: f64::NAN,
                estimate: PaperState::repeat(f64::NAN),
                truth: PaperState::repeat(f64::NAN),
                ..Default::default()
            });
        }
    }
    rig.stop();
    let name = controller.name().to_string();
    let ride_summary = if tick >= warm + n {
        let report = metrics.finish()?;
        let mass = system.seat.driver_mass_kg;
        Some(ride::summarize(
            &name,
            mass,
            ride_cfg,
            &system.roads,
            &spec,
            speed,
            damper.command_signal(),
            &report,
        ))
    } else {
        None
    };
    let report = HilReport {
        ticks: tick,
        controller: name,
        state_source: opts.state,
        timing: Timing {
            rate_hz: opts.rate_hz,
            real_time: !opts.as_fast_as_possible,
            pinned_cpu: opts.pin_cpu,
            rt_priority: opts.rt_priority,
            period_jitter_us: Percentiles::of(&mut jitter),
            compute_us: Percentiles::of(&mut compute),
            deadline_misses: misses,
        },
        faults: FaultCounters { status_faults, implausible, ..rig.faults() },
        failsafe: failure.is_some(),
        failsafe_reason: failure.as_ref().map(|e| e.to_string()),
        ride: ride_summary,
        estimation_error_rms: (err_n > 0).then(|| err_sq.map(|s| (s / err_n as f64).sqrt())),
    };
    Ok((report, failure))
}

/// Whether a sample is within what the rig's sensors can show: each reading within its range
/// (the measured platform within 1.2 × the stroke, for the servo's overshoot), and the LVDT no
/// faster than its plausible rate since the last valid sample.
fn plausible(s: &Sample, last: Option<&(u64, Sample)>, tick: u64, dt: f64, l: &RigLimits) -> bool {
    let in_range = s.lvdt_m.abs() <= l.lvdt_range_m
        && s.accel_m_s2.abs() <= l.accel_range_m_s2
        && s.platform_m.abs() <= 1.2 * l.platform_travel_m;
    in_range
        && last.is_none_or(|(k, p)| (s.lvdt_m - p.lvdt_m).abs() <= l.lvdt_rate_m_s * dt * (tick - k) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_options_are_named_as_the_library_names_them() {
        let e = HilOptions { rate_hz: 0.0, ..Default::default() }.validate().unwrap_err();
        assert_eq!(e.to_string(), "rate_hz must be > 0 and at most 20000 Hz, got 0.0");
        assert!(matches!(e, HilError::InvalidOption { option: HilOption::RateHz, .. }));
        let e = HilOptions { watchdog_periods: 0, ..Default::default() }.validate().unwrap_err();
        assert_eq!(e.to_string(), "watchdog_periods must be 1 to 1000 periods (1 s at 1000 Hz), got 0");
        let e = HilOptions { watchdog_periods: u32::MAX, ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().ends_with("got 4294967295"), "{e}");
        let e = HilOptions { rate_hz: 1e9, ..Default::default() }.validate().unwrap_err();
        assert_eq!(e.to_string(), "rate_hz must be > 0 and at most 20000 Hz, got 1000000000.0");
        let e = HilOptions { rt_priority: Some(0), ..Default::default() }.validate().unwrap_err();
        assert!(e.to_string().starts_with("rt_priority 0: "), "{e}");
    }
}
