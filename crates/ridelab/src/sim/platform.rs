//! The seat on a vibration platform: the floor motion is prescribed (the paper's rig, Fig. 5).

use super::closed_loop::{opposing, Plant};
use crate::control::Observation;
use crate::damper::ErDamper;
use crate::seat::{SeatModel, SeatState};

/// Platform (floor) motion at an instant: displacement m, velocity m/s, acceleration m/s².
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlatformMotion {
    pub q0_m: f64,
    pub v0_m_s: f64,
    pub a0_m_s2: f64,
}

/// A prescribed platform motion.
pub trait PlatformInput {
    /// The motion at `t`, s.
    fn at(&self, t: f64) -> PlatformMotion;
}

impl<F: Fn(f64) -> PlatformMotion> PlatformInput for F {
    #[inline(always)]
    fn at(&self, t: f64) -> PlatformMotion {
        self(t)
    }
}

/// A sinusoidal platform: q0 = X·sin(2πf·t).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinePlatform {
    pub amplitude_m: f64,
    pub freq_hz: f64,
}

impl PlatformInput for SinePlatform {
    #[inline(always)]
    fn at(&self, t: f64) -> PlatformMotion {
        let w = 2.0 * std::f64::consts::PI * self.freq_hz;
        let (s, c) = (w * t).sin_cos();
        PlatformMotion {
            q0_m: self.amplitude_m * s,
            v0_m_s: self.amplitude_m * w * c,
            a0_m_s2: -self.amplitude_m * w * w * s,
        }
    }
}

/// The seat with its ER damper on a platform whose motion is `platform(t)`.
#[derive(Debug, Clone, Copy)]
pub struct SeatOnPlatform<F> {
    pub seat: SeatModel,
    pub damper: ErDamper,
    pub platform: F,
}

impl<F: PlatformInput> Plant<4> for SeatOnPlatform<F> {
    type Input = PlatformMotion;

    #[inline(always)]
    fn input(&self, t: f64) -> PlatformMotion {
        self.platform.at(t)
    }

    #[inline(always)]
    fn controllable_force_n(&self, field_kv_mm: f64) -> f64 {
        self.damper.controllable_force_n(field_kv_mm)
    }

    #[inline(always)]
    fn derivative(&self, p: &PlatformMotion, x: &SeatState, f_er_n: f64) -> SeatState {
        let u = opposing(f_er_n, x[2] - p.v0_m_s);
        self.seat.derivative(x, p.q0_m, p.v0_m_s, u)
    }

    #[inline(always)]
    fn observe(&self, p: &PlatformMotion, x: &SeatState) -> Observation {
        Observation { x: *x, q0: p.q0_m, v0: p.v0_m_s }
    }
}
