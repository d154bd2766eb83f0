//! The rig interface, and the in-process simulated rig: the seat with its ER damper on a
//! hydraulic platform (second-order servo), with the paper's sensors (an LVDT on the seat
//! suspension and an accelerometer on the cushion), their noise and quantisation.

use crate::error::HilError;
use crate::protocol::{status, Command, Quantity, RigLimits, Sample};
use nalgebra::Vector2;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use ridelab::control::classic::ConstantField;
use ridelab::damper::{Damper, ErDamper};
use ridelab::occupant::{Occupant, RigidOccupant};
use ridelab::seat::{PaperState, Seat};
use ridelab::sim::{Base, ClosedLoop, PlatformInput, PlatformMotion, SeatOn, Trajectory};
use serde::{Deserialize, Serialize};
use std::time::Duration;

/// Counters of what went wrong on the link.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct FaultCounters {
    /// Ticks whose sample did not arrive in time.
    pub lost: u64,
    /// Samples that arrived after their tick.
    pub late: u64,
    /// Samples received twice.
    pub duplicated: u64,
    /// Samples older than one already received.
    pub out_of_order: u64,
    /// Packets that failed to decode.
    pub malformed: u64,
    /// Datagrams that failed the shared key (or were sealed without one where one is configured).
    pub unauthenticated: u64,
    /// Valid datagrams of another session, from another address, or of a type not expected here.
    pub foreign: u64,
    /// Samples whose status reported a fault (the command refused, the servo or amplifier).
    pub status_faults: u64,
    /// Samples outside the plausible range or rate of the rig's sensors.
    pub implausible: u64,
}

/// The rig protocol's quantity of a damper's command, from its signal's unit.
pub fn damper_quantity<D: Damper>(damper: &D) -> Result<Quantity, HilError> {
    let signal = damper.command_signal();
    Quantity::of_unit(signal.unit).ok_or_else(|| {
        HilError::Config(format!(
            "the damper's command {} ({}) has no code in the rig protocol (kV/mm, V or A)",
            signal.name, signal.unit
        ))
    })
}

/// A seat rig: takes a command per tick and answers with a sample.
pub trait Rig {
    /// Sends the command of tick `seq` (the rig then advances one period).
    fn send(&mut self, seq: u32, timestamp_us: u64, cmd: &Command) -> Result<(), HilError>;
    /// The sample answering command `seq`, waiting at most `timeout`; `None` if none came.
    fn receive(&mut self, seq: u32, timeout: Duration) -> Result<Option<Sample>, HilError>;
    /// The link's fault counters.
    fn faults(&self) -> FaultCounters;
    /// What the rig takes and what its sensors can show.
    fn limits(&self) -> RigLimits;
    /// The true seat state, for a simulated rig (to report the estimation error).
    fn truth(&self) -> Option<PaperState> {
        None
    }
    /// Ends the session (tells a remote rig to stop).
    fn stop(&mut self) {}
}

/// Parameters of the simulated rig.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimRigConfig {
    /// Bandwidth of the platform servo (second order), Hz; 0 = ideal (follows the command).
    pub servo_bandwidth_hz: f64,
    /// Damping ratio of the platform servo.
    pub servo_damping_ratio: f64,
    /// LVDT noise, standard deviation, m.
    pub lvdt_noise_m: f64,
    /// LVDT quantisation step, m (0 = none).
    pub lvdt_quantum_m: f64,
    /// Accelerometer noise, standard deviation, m/s².
    pub accel_noise_m_s2: f64,
    /// Accelerometer quantisation step, m/s² (0 = none).
    pub accel_quantum_m_s2: f64,
    /// Integration sub-steps per period.
    pub substeps: usize,
    /// The platform's stroke: commands beyond ± this are refused, m.
    pub platform_travel_m: f64,
    /// The platform's velocity limit: commands beyond ± this are refused, m/s.
    pub platform_velocity_m_s: f64,
    /// The LVDT's range, ± m.
    pub lvdt_range_m: f64,
    /// The fastest plausible change of the LVDT reading, m/s.
    pub lvdt_rate_m_s: f64,
    /// The cushion accelerometer's range, ± m/s².
    pub accel_range_m_s2: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
}

impl Default for SimRigConfig {
    fn default() -> Self {
        Self {
            servo_bandwidth_hz: 20.0,
            servo_damping_ratio: 0.7,
            lvdt_noise_m: 1e-5,
            lvdt_quantum_m: 1e-5,
            accel_noise_m_s2: 0.01,
            accel_quantum_m_s2: 0.005,
            substeps: 1,
            platform_travel_m: 0.15,
            platform_velocity_m_s: 1.5,
            lvdt_range_m: 0.15,
            lvdt_rate_m_s: 5.0,
            accel_range_m_s2: 200.0,
            seed: 1,
        }
    }
}

impl SimRigConfig {
    /// The ideal rig: no servo lag, no noise, no quantisation.
    pub fn ideal() -> Self {
        Self {
            servo_bandwidth_hz: 0.0,
            lvdt_noise_m: 0.0,
            lvdt_quantum_m: 0.0,
            accel_noise_m_s2: 0.0,
            accel_quantum_m_s2: 0.0,
            ..Self::default()
        }
    }

    /// Checks every parameter.
    pub fn validate(&self) -> Result<(), HilError> {
        let bad =
            |k: &str, req: &str, v: f64| HilError::Config(format!("hil.rig.{k} must be {req}, got {v}"));
        for (k, v) in [
            ("servo_bandwidth_hz", self.servo_bandwidth_hz),
            ("lvdt_noise_m", self.lvdt_noise_m),
            ("lvdt_quantum_m", self.lvdt_quantum_m),
            ("accel_noise_m_s2", self.accel_noise_m_s2),
            ("accel_quantum_m_s2", self.accel_quantum_m_s2),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(k, ">= 0", v));
            }
        }
        for (k, v) in [
            ("servo_damping_ratio", self.servo_damping_ratio),
            ("platform_travel_m", self.platform_travel_m),
            ("platform_velocity_m_s", self.platform_velocity_m_s),
            ("lvdt_range_m", self.lvdt_range_m),
            ("lvdt_rate_m_s", self.lvdt_rate_m_s),
            ("accel_range_m_s2", self.accel_range_m_s2),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(k, "> 0", v));
            }
        }
        if self.substeps == 0 {
            return Err(bad("substeps", ">= 1", 0.0));
        }
        Ok(())
    }
}

/// The rig's hydraulic platform: a second-order servo to the commanded position, or (ideal) the
/// commanded trajectory itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigPlatform {
    /// ωn and ζ of the servo; `None`: the platform follows the command exactly.
    servo: Option<(f64, f64)>,
    /// The command of the current period, extrapolated over it.
    command: Trajectory,
}

impl Base for RigPlatform {
    /// Platform displacement and velocity (m, m/s) for the servo; unused when ideal.
    type State = Vector2<f64>;
    type Input = PlatformMotion;

    #[inline(always)]
    fn input(&self, t: f64) -> PlatformMotion {
        self.command.at(t)
    }

    #[inline(always)]
    fn floor(&self, u: &PlatformMotion, s: &Vector2<f64>) -> (f64, f64) {
        match self.servo {
            Some(_) => (s[0], s[1]),
            None => (u.q0_m, u.v0_m_s),
        }
    }

    /// p̈ = ωn²·(p_cmd − p) − 2ζωn·ṗ, p_cmd held over the period.
    #[inline(always)]
    fn derivative(&self, _: &PlatformMotion, s: &Vector2<f64>, _: f64) -> Vector2<f64> {
        match self.servo {
            Some((wn, zeta)) => {
                Vector2::new(s[1], wn * wn * (self.command.start.q0_m - s[0]) - 2.0 * zeta * wn * s[1])
            }
            None => Vector2::zeros(),
        }
    }

    #[inline(always)]
    fn floor_accel(&self, u: &PlatformMotion, _: &Vector2<f64>, ds: &Vector2<f64>) -> f64 {
        match self.servo {
            Some(_) => ds[1],
            None => u.a0_m_s2,
        }
    }

    /// The servo holds its command against the seat's force.
    fn feels_seat(&self) -> bool {
        false
    }
}

/// The simulated rig: the seat block on the rig's platform, its damper commanded by the host,
/// with the rig's sensors. One period of physics per command.
#[derive(Debug)]
pub struct SimRig<D: Damper = ErDamper, O: Occupant = RigidOccupant> {
    cfg: SimRigConfig,
    lp: ClosedLoop<SeatOn<RigPlatform, D, O>, ConstantField>,
    period_s: f64,
    rng: rand::rngs::ChaCha8Rng,
    pending: Option<(u32, Command)>,
    limits: RigLimits,
    /// The last command within the limits: held when one outside them is refused.
    applied: Command,
    truth_at_sample: PaperState,
    /// The previous command's platform velocity, for the ideal platform's acceleration.
    last_velocity: Option<f64>,
}

fn quantise(v: f64, q: f64) -> f64 {
    if q > 0.0 {
        (v / q).round() * q
    } else {
        v
    }
}

impl<D: Damper, O: Occupant> SimRig<D, O> {
    /// A rig with `seat` (the actual occupant and damper), stepped `period_s` per command.
    pub fn new(cfg: SimRigConfig, seat: Seat<D, O>, period_s: f64) -> Result<Self, HilError> {
        cfg.validate()?;
        let quantity = damper_quantity(&seat.damper)?;
        let (command_min, command_max) = seat.damper.command_range();
        let limits = RigLimits {
            quantity,
            command_min,
            command_max,
            platform_travel_m: cfg.platform_travel_m,
            platform_velocity_m_s: cfg.platform_velocity_m_s,
            lvdt_range_m: cfg.lvdt_range_m,
            lvdt_rate_m_s: cfg.lvdt_rate_m_s,
            accel_range_m_s2: cfg.accel_range_m_s2,
        };
        let servo = (cfg.servo_bandwidth_hz > 0.0)
            .then_some((2.0 * std::f64::consts::PI * cfg.servo_bandwidth_hz, cfg.servo_damping_ratio));
        let platform = RigPlatform { servo, command: Trajectory::default() };
        let h = period_s / cfg.substeps as f64;
        let lp =
            ClosedLoop::new(SeatOn { base: platform, seat }, ConstantField { command: 0.0 }, h, 1.0 / h)?;
        Ok(Self {
            cfg,
            lp,
            period_s,
            rng: rand::rngs::ChaCha8Rng::seed_from_u64(cfg.seed),
            pending: None,
            limits,
            applied: Command { platform_m: 0.0, platform_velocity_m_s: 0.0, command: command_min, quantity },
            truth_at_sample: PaperState::zeros(),
            last_velocity: None,
        })
    }

    /// The period of physics per command, s.
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// Advances one period under `cmd` and returns the sample at its end. A command outside the
    /// rig's limits is refused: the period runs on the last command within them and the sample
    /// says so ([`status::COMMAND_REFUSED`]); the rig's state never leaves its limits.
    pub fn advance(&mut self, cmd: &Command) -> Sample {
        let refused = self.limits.refuse(cmd).is_some();
        if !refused {
            self.applied = *cmd;
        }
        let cmd = &self.applied;
        // The ideal platform follows the commanded trajectory, extrapolated over the period with
        // the acceleration of the last two commands (a velocity held over the period would bias
        // the viscous force c1·(q̇1 − q̇0) by O(period)).
        let accel = self.last_velocity.map_or(0.0, |v| (cmd.platform_velocity_m_s - v) / self.period_s);
        self.last_velocity = Some(cmd.platform_velocity_m_s);
        self.lp.plant.base.command = Trajectory {
            t0_s: self.lp.time_s(),
            start: PlatformMotion { q0_m: cmd.platform_m, v0_m_s: cmd.platform_velocity_m_s, a0_m_s2: accel },
        };
        self.lp.controller.command = cmd.command;
        for _ in 0..self.cfg.substeps {
            self.lp.step();
        }
        let t = self.lp.time_s();
        let plant = &self.lp.plant;
        let state = self.lp.state();
        let (p, _) = plant.base.floor(&plant.base.input(t), &state.base);
        let accel = plant.seat.cushion_accel(&state.seat, &self.lp.slope_now().seat);
        let x = plant.seat.paper_state(&state.seat);
        let mut n = |sd: f64| {
            if sd > 0.0 {
                Normal::new(0.0, sd).map(|d| d.sample(&mut self.rng)).unwrap_or(0.0)
            } else {
                0.0
            }
        };
        let lvdt = x[0] - p + n(self.cfg.lvdt_noise_m);
        let acc = accel + n(self.cfg.accel_noise_m_s2);
        self.truth_at_sample = x;
        Sample {
            lvdt_m: quantise(lvdt, self.cfg.lvdt_quantum_m),
            accel_m_s2: quantise(acc, self.cfg.accel_quantum_m_s2),
            platform_m: p,
            status: if !self.lp.is_finite() {
                status::SERVO_FAULT
            } else if refused {
                status::COMMAND_REFUSED
            } else {
                status::OK
            },
        }
    }
}

impl<D: Damper, O: Occupant> Rig for SimRig<D, O> {
    fn send(&mut self, seq: u32, _timestamp_us: u64, cmd: &Command) -> Result<(), HilError> {
        self.pending = Some((seq, *cmd));
        Ok(())
    }

    fn receive(&mut self, seq: u32, _timeout: Duration) -> Result<Option<Sample>, HilError> {
        match self.pending.take() {
            Some((s, cmd)) if s == seq => Ok(Some(self.advance(&cmd))),
            _ => Ok(None),
        }
    }

    fn faults(&self) -> FaultCounters {
        FaultCounters::default()
    }

    fn limits(&self) -> RigLimits {
        self.limits
    }

    fn truth(&self) -> Option<PaperState> {
        Some(self.truth_at_sample)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ridelab::System;

    fn cmd(platform_m: f64, v: f64, e: f64) -> Command {
        Command { platform_m, platform_velocity_m_s: v, command: e, quantity: Quantity::FieldKvMm }
    }

    #[test]
    fn commands_outside_the_limits_are_refused_and_the_state_stays_within_them() {
        let s = System::default();
        let mut rig = SimRig::new(SimRigConfig::default(), s.er_seat(), 1e-3).unwrap();
        assert_eq!(rig.advance(&cmd(0.0, 0.1, 2.0)).status, status::OK);
        for bad in [
            cmd(0.0, 0.1, 7.0),
            cmd(0.0, 0.1, -1.0),
            cmd(1e300, 0.0, 0.0),
            cmd(0.0, -1e300, 0.0),
            cmd(0.2, 0.0, 0.0),
        ] {
            let a = rig.advance(&bad);
            assert_eq!(a.status, status::COMMAND_REFUSED, "{bad:?}");
            assert!(a.platform_m.abs() < 0.01 && a.lvdt_m.abs() < 0.01, "the state was not poisoned: {a:?}");
        }
        let mr = Command { quantity: Quantity::CoilVoltageV, ..cmd(0.0, 0.0, 1.0) };
        assert_eq!(rig.advance(&mr).status, status::COMMAND_REFUSED, "a coil voltage is not a field");
        for _ in 0..200 {
            let a = rig.advance(&cmd(0.01, 0.0, 1.0));
            assert_eq!(a.status, status::OK);
            assert!(a.platform_m.is_finite() && a.platform_m.abs() <= 0.15);
        }
        assert!((rig.advance(&cmd(0.01, 0.0, 1.0)).platform_m - 0.01).abs() < 1e-3, "it recovered");
    }

    #[test]
    fn the_ideal_platform_follows_the_command() {
        let s = System::default();
        let mut rig = SimRig::new(SimRigConfig::ideal(), s.er_seat(), 1e-3).unwrap();
        let a = rig.advance(&cmd(0.01, 0.0, 0.0));
        assert!((a.platform_m - 0.01).abs() < 1e-15);
    }
}
