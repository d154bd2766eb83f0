//! The hardware-in-the-loop run: the truck model in real time, its cabin floor sent to a seat
//! rig, the rig's sensors through the state estimate into the controller, and the field back.

use crate::error::HilError;
use crate::estimator::SeatEstimator;
use crate::executive::{pin_to_core, set_realtime_priority, Executive, Percentiles};
use crate::protocol::{status, Command, Sample};
use crate::rig::{FaultCounters, Rig};
use ridelab::control::{AnyController, Controller, ControllerKind, Observation, SemiActiveActuator};
use ridelab::experiments::ride::{self, RideAccumulator, RideSummary};
use ridelab::scenario::Scenario;
use ridelab::seat::SeatState;
use ridelab::sim::{opposing, rk4_step_with_inputs};
use ridelab::truck::{Coupling, TruckState};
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
    pub state: StateSource,
    /// Pin the loop thread to this CPU.
    pub pin_cpu: Option<usize>,
    /// Run the loop thread under SCHED_FIFO at this priority (1–99; Linux, needs privileges).
    pub rt_priority: Option<i32>,
    /// How long to wait for a sample when running as fast as possible.
    pub reply_timeout: Duration,
    /// Sensor noise variances the estimator assumes (m², (m/s²)²), and its process noise, m/s².
    pub lvdt_var_m2: f64,
    pub accel_var: f64,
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

impl HilOptions {
    /// Checks the options before anything runs or is written: rate, watchdog, priority range
    /// and that the CPU to pin to exists.
    pub fn validate(&self) -> Result<(), HilError> {
        if !(self.rate_hz.is_finite() && self.rate_hz > 0.0) {
            return Err(HilError::Config(format!("--rate must be > 0, got {}", self.rate_hz)));
        }
        if self.watchdog_periods == 0 {
            return Err(HilError::Config("--watchdog must be at least 1 period, got 0".into()));
        }
        if let Some(p) = self.rt_priority {
            crate::executive::check_priority(p)
                .map_err(|e| HilError::Config(format!("--rt-priority {p}: {e}")))?;
        }
        if let Some(c) = self.pin_cpu {
            crate::executive::check_core(c).map_err(|e| HilError::Config(format!("--pin-cpu {c}: {e}")))?;
        }
        Ok(())
    }
}

/// One line of the per-tick log.
#[derive(Debug, Clone, Copy, Default)]
pub struct TickLog {
    pub tick: u64,
    pub time_s: f64,
    pub jitter_us: f64,
    pub compute_us: f64,
    pub platform_cmd_m: f64,
    pub field_kv_mm: f64,
    /// The sample used this tick (NaN when none arrived).
    pub lvdt_m: f64,
    pub accel_m_s2: f64,
    pub platform_m: f64,
    pub estimate: SeatState,
    /// The simulated rig's true state (NaN for a real rig).
    pub truth: SeatState,
    pub failsafe: bool,
}

/// Timing statistics of a run.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Timing {
    pub rate_hz: f64,
    pub real_time: bool,
    pub pinned_cpu: Option<usize>,
    /// SCHED_FIFO priority of the loop thread, if it ran under it.
    pub rt_priority: Option<i32>,
    pub period_jitter_us: Percentiles,
    pub compute_us: Percentiles,
    pub deadline_misses: u64,
}

/// Result of a run.
#[derive(Debug, Clone, Serialize)]
pub struct HilReport {
    pub ticks: u64,
    pub controller: ControllerKind,
    pub state_source: StateSource,
    pub timing: Timing,
    pub faults: FaultCounters,
    pub failsafe: bool,
    pub failsafe_reason: Option<String>,
    /// The same comfort summary as `ridelab ride` (absent when the run ended in its run-in).
    pub ride: Option<RideSummary>,
    /// r.m.s. of estimate − truth for q1, q2 (m), q̇1, q̇2 (m/s), simulated rig only.
    pub estimation_error_rms: Option<[f64; 4]>,
}

/// The rig at rest, before the first answer.
const REST: Sample = Sample { lvdt_m: 0.0, accel_m_s2: 0.0, platform_m: 0.0, status: status::OK };
/// What the log shows for a tick without a sample.
const NO_SAMPLE: Sample = Sample { lvdt_m: f64::NAN, accel_m_s2: f64::NAN, platform_m: f64::NAN, status: 0 };

/// Runs the loop against `rig` until the scenario's run-in plus ride time is over, the watchdog
/// fires or `interrupt` is set. `log` receives every tick. On a fault the report comes back with
/// `failsafe` set together with the error.
pub fn run<R: Rig + ?Sized>(
    scenario: &Scenario,
    kind: ControllerKind,
    rig: &mut R,
    opts: &HilOptions,
    interrupt: &AtomicBool,
    log: &mut dyn FnMut(&TickLog),
) -> Result<(HilReport, Option<HilError>), HilError> {
    if scenario.truck.coupling == Coupling::TwoWay {
        return Err(HilError::Config(
            "truck.coupling = \"two-way\" cannot run in the loop: the rig's seat does not load the simulated cabin (use one-way)".into(),
        ));
    }
    opts.validate()?;
    let dt = 1.0 / opts.rate_hz;
    let eigs =
        ridelab::linear::eigenvalues(&ridelab::experiments::modes::truck_state_matrix(&scenario.truck));
    ridelab::sim::check_step("truck (loop period)", dt, &eigs)?;
    if let Some(c) = opts.pin_cpu {
        pin_to_core(c).map_err(|e| HilError::Config(format!("--pin-cpu {c}: {e}")))?;
    }
    if let Some(p) = opts.rt_priority {
        set_realtime_priority(p).map_err(|e| HilError::Config(format!("--rt-priority {p}: {e}")))?;
    }
    let (spec, road) = ride::road_signal(scenario, None)?;
    let (_, speed) = scenario.ride.road_and_speed(&scenario.road)?;
    let damper = scenario.damper_model();
    let nominal = scenario.seat_nominal();
    let mut controller = AnyController::build(kind, scenario)?;
    let mut actuator = SemiActiveActuator::new(damper, scenario.control.field_lag_s);
    let mut estimator =
        SeatEstimator::new(&nominal, dt, opts.lvdt_var_m2, opts.accel_var, opts.accel_process_m_s2);
    let truck = scenario.truck;
    let warm = (scenario.ride.warmup_s / dt).round() as u64;
    let n = (scenario.ride.duration_s / dt).round() as u64;
    let mut acc = RideAccumulator::new(n as usize, scenario.ride.travel_limit_m);
    let mut exec = Executive::new(Duration::from_secs_f64(dt), opts.as_fast_as_possible);
    let (mut jitter, mut compute) =
        (Vec::with_capacity((warm + n) as usize), Vec::with_capacity((warm + n) as usize));
    let (mut misses, mut silent, mut err_sq, mut err_n) = (0u64, 0u32, [0.0f64; 4], 0u64);
    let mut z = TruckState::zeros();
    let mut last_cmd = 0.0;
    let mut failure: Option<HilError> = None;
    let mut held = REST;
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
            rig.receive((tick - 1) as u32, wait)?.filter(|s| s.status == status::OK)
        };
        let truth = rig.truth();
        match sample {
            Some(s) => {
                silent = 0;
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
        let floor = truck.floor(&z, &TruckState::zeros());
        let (q0, v0) = (floor.q0_m, floor.v0_m_s);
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
        let obs = Observation { x, q0, v0 };
        let demand = controller.demand(&obs);
        let act = actuator.actuate(demand, obs.relative_velocity(), dt);
        let cmd = Command { platform_m: q0, platform_velocity_m_s: v0, field_kv_mm: act.field_kv_mm };
        rig.send(tick as u32, timing.elapsed_us, &cmd)?;
        last_cmd = q0;
        let u = opposing(damper.controllable_force_n(act.field_kv_mm), x[2] - v0);
        estimator.predict(q0, v0, u);
        let inputs = [road.at(t), road.at(t + 0.5 * dt), road.at(t + dt)];
        let (next, dz) =
            rk4_step_with_inputs(&z, dt, inputs, |r, z| truck.derivative(z, r.front_m, r.rear_m, 0.0));
        if let Some(s) = sample {
            held = s;
        }
        if tick >= warm {
            // A lost sample is held (zero-order) in the metrics; it is counted in `faults.lost`.
            acc.push(
                held.accel_m_s2,
                truck.floor(&z, &dz).a0_m_s2,
                held.lvdt_m,
                act.field_kv_mm,
                act.saturated,
                road.at(t).front_m,
            );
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
            field_kv_mm: act.field_kv_mm,
            lvdt_m: s.lvdt_m,
            accel_m_s2: s.accel_m_s2,
            platform_m: s.platform_m,
            estimate: estimator.state(),
            truth: truth.unwrap_or(SeatState::repeat(f64::NAN)),
            failsafe: false,
        });
        tick += 1;
    }
    if failure.is_some() {
        // Fail-safe: field off (the passive seat), the platform command held, then ramped to rest.
        let ramp = (opts.ramp_s * opts.rate_hz).round().max(1.0) as u64;
        for i in 0..=ramp {
            let timing = exec.wait();
            let p = last_cmd * (1.0 - i as f64 / ramp as f64);
            let _ = rig.send(
                (tick + i) as u32,
                timing.elapsed_us,
                &Command { platform_m: p, platform_velocity_m_s: 0.0, field_kv_mm: 0.0 },
            );
            log(&TickLog {
                tick: tick + i,
                time_s: (tick + i) as f64 * dt,
                platform_cmd_m: p,
                failsafe: true,
                lvdt_m: f64::NAN,
                accel_m_s2: f64::NAN,
                platform_m: f64::NAN,
                estimate: SeatState::repeat(f64::NAN),
                truth: SeatState::repeat(f64::NAN),
                ..Default::default()
            });
        }
    }
    rig.stop();
    let ride_summary =
        if tick >= warm + n { Some(acc.finish(scenario, kind, &spec, speed, dt)?.0) } else { None };
    let report = HilReport {
        ticks: tick,
        controller: kind,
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
        faults: rig.faults(),
        failsafe: failure.is_some(),
        failsafe_reason: failure.as_ref().map(|e| e.to_string()),
        ride: ride_summary,
        estimation_error_rms: (err_n > 0).then(|| err_sq.map(|s| (s / err_n as f64).sqrt())),
    };
    Ok((report, failure))
}
