//! A measured seat test and the floor it gives the model (step 1 of [`super`]).

use crate::error::Result;
use crate::scenario::sections::ValidationConfig;
use crate::signal::{highpass, integrate_twice};
use crate::sim::{PlatformMotion, SampledPlatform};

/// A measured seat test: uniformly sampled signals of one length.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeasuredTest {
    /// The sample interval, s.
    pub dt_s: f64,
    /// The floor (platform) acceleration, m/s².
    pub floor_accel_m_s2: Vec<f64>,
    /// The seat (cushion) acceleration, m/s².
    pub cushion_accel_m_s2: Vec<f64>,
    /// A measured floor displacement, m, used instead of integrating the acceleration.
    pub floor_m: Option<Vec<f64>>,
    /// A measured suspension travel q1 − q0, m.
    pub travel_m: Option<Vec<f64>>,
    /// A logged damper command in the damper's own unit, replayed instead of the controller;
    /// with the name of its column.
    pub command: Option<(String, Vec<f64>)>,
}

impl MeasuredTest {
    /// The number of samples.
    pub fn len(&self) -> usize {
        self.floor_accel_m_s2.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.floor_accel_m_s2.is_empty()
    }

    /// The sample rate, Hz.
    pub fn fs_hz(&self) -> f64 {
        1.0 / self.dt_s
    }
}

/// The floor the model is driven with, in the comparison's band.
#[derive(Debug, Clone, PartialEq)]
pub struct DrivenFloor {
    /// The platform replaying it.
    pub platform: SampledPlatform,
    /// Its acceleration at the samples, m/s² (the reference of both transmissibilities).
    pub accel_m_s2: Vec<f64>,
    /// The measured cushion acceleration in the same band, m/s².
    pub cushion_m_s2: Vec<f64>,
    /// The measured travel in the same band, m.
    pub travel_m: Option<Vec<f64>>,
}

/// The floor of `m` for the model (step 1 of the module's doc), and the measured cushion in its
/// band.
pub fn driven_floor(m: &MeasuredTest, cfg: &ValidationConfig) -> Result<DrivenFloor> {
    let (fs, fc) = (m.fs_hz(), cfg.highpass_hz);
    let (q0, v0, a0) = match &m.floor_m {
        None => {
            let i = integrate_twice(&m.floor_accel_m_s2, fs, fc)?;
            (i.displacement_m, i.velocity_m_s, i.accel_m_s2)
        }
        Some(x) => {
            let q = highpass(x, fs, fc)?;
            let n = q.len();
            let v = (0..n)
                .map(|k| {
                    let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
                    (q[b] - q[a]) / ((b - a) as f64 * m.dt_s)
                })
                .collect();
            (q, v, highpass(&m.floor_accel_m_s2, fs, fc)?)
        }
    };
    let motion =
        (0..q0.len()).map(|k| PlatformMotion { q0_m: q0[k], v0_m_s: v0[k], a0_m_s2: a0[k] }).collect();
    Ok(DrivenFloor {
        platform: SampledPlatform::new(m.dt_s, motion),
        cushion_m_s2: highpass(&m.cushion_accel_m_s2, fs, fc)?,
        travel_m: m.travel_m.as_deref().map(|t| highpass(t, fs, fc)).transpose()?,
        accel_m_s2: a0,
    })
}
