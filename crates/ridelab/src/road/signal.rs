//! A road sampled on the integration grid: the inputs under the front and rear tyres.

/// Road displacement under the front and rear tyres, m (up positive).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoadInput {
    /// Under the front tyre, m.
    pub front_m: f64,
    /// Under the rear tyre, m.
    pub rear_m: f64,
}

/// The road under the tyres at any time: a sampled [`RoadSignal`] or one generated as it is read
/// ([`StreamingRoad`](super::StreamingRoad)). Times are read forward, as a time step does.
pub trait RoadProfile {
    /// The front and rear inputs at time `t`, s.
    fn at(&self, t: f64) -> RoadInput;
}

impl RoadProfile for &RoadSignal {
    #[inline(always)]
    fn at(&self, t: f64) -> RoadInput {
        RoadSignal::at(self, t)
    }
}

/// A road sampled on a uniform time grid starting at `t0_s`, linearly interpolated between
/// samples (so RK4's half steps see a continuous input).
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSignal {
    /// Time of the first sample, s (negative when the rear tyre needs the past of the front).
    t0_s: f64,
    /// Samples per second, 1/s (the hot loop multiplies).
    rate_hz: f64,
    /// Front tyre elevation, m.
    front_m: Vec<f64>,
    /// Rear tyre elevation, m: `None` = the front delayed by `delay_samples`.
    rear_m: Option<Vec<f64>>,
    /// Wheelbase over speed, in samples.
    delay_samples: f64,
}

/// The sample index at or before a fractional index `x > 0`, and the fraction past it. Through
/// `i64`, whose conversions are one instruction each way on x86-64 (`usize`'s take a dozen); the
/// same numbers as through `usize` below 2^63, and an index past any road above it.
#[inline(always)]
pub(super) fn split_index(x: f64) -> (usize, f64) {
    let i = x as i64; // x > 0: truncation is the floor
    (i as usize, x - i as f64)
}

impl RoadSignal {
    /// Samples from `t0_s` every `dt_s` (s) under the front tyre, and under the rear either its
    /// own or (`None`) the front's delayed by `delay_s` (s).
    pub fn new(t0_s: f64, dt_s: f64, front_m: Vec<f64>, rear_m: Option<Vec<f64>>, delay_s: f64) -> Self {
        Self { t0_s, rate_hz: 1.0 / dt_s, front_m, rear_m, delay_samples: delay_s / dt_s }
    }

    /// Linear interpolation of `v` at fractional sample index `x`, held beyond the ends.
    #[inline(always)]
    fn sample(v: &[f64], x: f64) -> f64 {
        if x <= 0.0 {
            return v.first().copied().unwrap_or(0.0);
        }
        let (i, f) = split_index(x);
        if i + 1 >= v.len() {
            return v.last().copied().unwrap_or(0.0);
        }
        v[i] + (v[i + 1] - v[i]) * f
    }

    /// The front and rear inputs at time `t`.
    #[inline(always)]
    pub fn at(&self, t: f64) -> RoadInput {
        let x = (t - self.t0_s) * self.rate_hz;
        let front = Self::sample(&self.front_m, x);
        let rear = match &self.rear_m {
            Some(r) => Self::sample(r, x),
            None => Self::sample(&self.front_m, x - self.delay_samples),
        };
        RoadInput { front_m: front, rear_m: rear }
    }

    /// Sample variance of the front profile over t ≥ 0, m².
    pub fn front_variance_m2(&self) -> f64 {
        let start = (-self.t0_s * self.rate_hz).round().max(0.0) as usize;
        let v = &self.front_m[start.min(self.front_m.len())..];
        if v.len() < 2 {
            return 0.0;
        }
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64
    }
}
