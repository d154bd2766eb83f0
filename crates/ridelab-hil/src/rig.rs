//! The rig interface, and the in-process simulated rig: the seat with its ER damper on a
//! hydraulic platform (second-order servo), with the paper's sensors (an LVDT on the seat
//! suspension and an accelerometer on the cushion), their noise and quantisation.

use crate::error::HilError;
use crate::protocol::{status, Command, Sample};
use nalgebra::Vector2;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use ridelab::damper::ErDamper;
use ridelab::seat::{SeatModel, SeatState};
use ridelab::sim::{opposing, rk4_step};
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
}

/// A seat rig: takes a command per tick and answers with a sample.
pub trait Rig {
    /// Sends the command of tick `seq` (the rig then advances one period).
    fn send(&mut self, seq: u32, timestamp_us: u64, cmd: &Command) -> Result<(), HilError>;
    /// The sample answering command `seq`, waiting at most `timeout`; `None` if none came.
    fn receive(&mut self, seq: u32, timeout: Duration) -> Result<Option<Sample>, HilError>;
    /// The link's fault counters.
    fn faults(&self) -> FaultCounters;
    /// The true seat state, for a simulated rig (to report the estimation error).
    fn truth(&self) -> Option<SeatState> {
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
        if !(self.servo_damping_ratio.is_finite() && self.servo_damping_ratio > 0.0) {
            return Err(bad("servo_damping_ratio", "> 0", self.servo_damping_ratio));
        }
        if self.substeps == 0 {
            return Err(bad("substeps", ">= 1", 0.0));
        }
        Ok(())
    }
}

/// The simulated rig's physics and sensors, stepped one period per command.
#[derive(Debug)]
pub struct SimRig {
    cfg: SimRigConfig,
    seat: SeatModel,
    damper: ErDamper,
    period_s: f64,
    x: SeatState,
    /// Platform displacement and velocity.
    platform: Vector2<f64>,
    rng: rand::rngs::ChaCha8Rng,
    pending: Option<(u32, Command)>,
    truth_at_sample: SeatState,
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

impl SimRig {
    /// A rig with the seat `seat` (the actual driver) and damper, stepped `period_s` per command.
    pub fn new(cfg: SimRigConfig, seat: SeatModel, damper: ErDamper, period_s: f64) -> Self {
        Self {
            cfg,
            seat,
            damper,
            period_s,
            x: SeatState::zeros(),
            platform: Vector2::zeros(),
            rng: rand::rngs::ChaCha8Rng::seed_from_u64(cfg.seed),
            pending: None,
            truth_at_sample: SeatState::zeros(),
            last_velocity: None,
        }
    }

    /// Advances one period under `cmd` and returns the sample at its end.
    pub fn advance(&mut self, cmd: &Command) -> Sample {
        // An amplifier saturates at its range; a command outside it is reported, not hidden.
        let in_range = (0.0..=self.damper.field_max_kv_mm).contains(&cmd.field_kv_mm);
        let f_er = self.damper.controllable_force_n(cmd.field_kv_mm.clamp(0.0, self.damper.field_max_kv_mm));
        let h = self.period_s / self.cfg.substeps as f64;
        let ideal = self.cfg.servo_bandwidth_hz == 0.0;
        let wn = 2.0 * std::f64::consts::PI * self.cfg.servo_bandwidth_hz;
        let zeta = self.cfg.servo_damping_ratio;
        // The ideal platform follows the commanded trajectory, extrapolated over the period with
        // the acceleration of the last two commands (a velocity held over the period would bias
        // the viscous force c1·(q̇1 − q̇0) by O(period)).
        let accel = self.last_velocity.map_or(0.0, |v| (cmd.platform_velocity_m_s - v) / self.period_s);
        self.last_velocity = Some(cmd.platform_velocity_m_s);
        let floor = |t: f64| {
            (
                cmd.platform_m + cmd.platform_velocity_m_s * t + 0.5 * accel * t * t,
                cmd.platform_velocity_m_s + accel * t,
            )
        };
        for i in 0..self.cfg.substeps {
            let t0 = i as f64 * h;
            let seat = self.seat;
            if ideal {
                self.x = rk4_step(&self.x, t0, h, |t, x| {
                    let (q0, v0) = floor(t);
                    seat.derivative(x, q0, v0, opposing(f_er, x[2] - v0))
                });
                let (p, v) = floor(t0 + h);
                self.platform = Vector2::new(p, v);
            } else {
                // Platform and seat together: p̈ = ωn²(p_cmd − p) − 2ζωn·ṗ.
                let mut s = nalgebra::SVector::<f64, 6>::zeros();
                s.fixed_rows_mut::<4>(0).copy_from(&self.x);
                s[4] = self.platform[0];
                s[5] = self.platform[1];
                s = rk4_step(&s, t0, h, |_, s| {
                    let x = s.fixed_rows::<4>(0).into_owned();
                    let (q0, v0) = (s[4], s[5]);
                    let dx = seat.derivative(&x, q0, v0, opposing(f_er, x[2] - v0));
                    let mut d = nalgebra::SVector::<f64, 6>::zeros();
                    d.fixed_rows_mut::<4>(0).copy_from(&dx);
                    d[4] = v0;
                    d[5] = wn * wn * (cmd.platform_m - q0) - 2.0 * zeta * wn * v0;
                    d
                });
                self.x = s.fixed_rows::<4>(0).into_owned();
                self.platform = Vector2::new(s[4], s[5]);
            }
        }
        let accel = self.seat.derivative(&self.x, self.platform[0], self.platform[1], 0.0)[3];
        let mut n = |sd: f64| {
            if sd > 0.0 {
                Normal::new(0.0, sd).map(|d| d.sample(&mut self.rng)).unwrap_or(0.0)
            } else {
                0.0
            }
        };
        let lvdt = self.x[0] - self.platform[0] + n(self.cfg.lvdt_noise_m);
        let acc = accel + n(self.cfg.accel_noise_m_s2);
        self.truth_at_sample = self.x;
        Sample {
            lvdt_m: quantise(lvdt, self.cfg.lvdt_quantum_m),
            accel_m_s2: quantise(acc, self.cfg.accel_quantum_m_s2),
            platform_m: self.platform[0],
            status: if !self.x.iter().all(|v| v.is_finite()) {
                status::SERVO_FAULT
            } else if !in_range {
                status::AMPLIFIER_FAULT
            } else {
                status::OK
            },
        }
    }
}

impl Rig for SimRig {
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

    fn truth(&self) -> Option<SeatState> {
        Some(self.truth_at_sample)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ridelab::scenario::Scenario;

    #[test]
    fn an_out_of_range_field_is_flagged_not_hidden() {
        let s = Scenario::default();
        let mut rig = SimRig::new(SimRigConfig::ideal(), s.seat_actual(), s.damper_model(), 1e-3);
        let cmd = |e: f64| Command { platform_m: 0.0, platform_velocity_m_s: 0.1, field_kv_mm: e };
        assert_eq!(rig.advance(&cmd(2.0)).status, status::OK);
        assert_eq!(rig.advance(&cmd(7.0)).status, status::AMPLIFIER_FAULT);
        assert_eq!(rig.advance(&cmd(-1.0)).status, status::AMPLIFIER_FAULT);
    }

    #[test]
    fn the_ideal_platform_follows_the_command() {
        let s = Scenario::default();
        let mut rig = SimRig::new(SimRigConfig::ideal(), s.seat_actual(), s.damper_model(), 1e-3);
        let a = rig.advance(&Command { platform_m: 0.01, platform_velocity_m_s: 0.0, field_kv_mm: 0.0 });
        assert!((a.platform_m - 0.01).abs() < 1e-15);
    }
}
