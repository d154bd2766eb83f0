//! Prescribed floor motions: the vibration platform of the paper's rig (Fig. 5), or a floor held
//! by an external driver over each step.

/// Platform (floor) motion at an instant: displacement m, velocity m/s, acceleration m/s².
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlatformMotion {
    /// q0, m.
    pub q0_m: f64,
    /// q̇0, m/s.
    pub v0_m_s: f64,
    /// q̈0, m/s².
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
    /// X, m.
    pub amplitude_m: f64,
    /// f, Hz.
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

/// A floor motion held over each step by an external driver (another simulator, Python, the
/// FMU's importer): the value set before the step is seen at every stage of it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Held(pub PlatformMotion);

impl PlatformInput for Held {
    #[inline(always)]
    fn at(&self, _t: f64) -> PlatformMotion {
        self.0
    }
}

/// A commanded trajectory over one period: the motion extrapolated from `t0_s` with constant
/// acceleration (a rig that follows its command exactly).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Trajectory {
    /// Start of the period, s.
    pub t0_s: f64,
    /// The motion at `t0_s`.
    pub start: PlatformMotion,
}

impl PlatformInput for Trajectory {
    #[inline(always)]
    fn at(&self, t: f64) -> PlatformMotion {
        let tau = t - self.t0_s;
        let s = &self.start;
        PlatformMotion {
            q0_m: s.q0_m + s.v0_m_s * tau + 0.5 * s.a0_m_s2 * tau * tau,
            v0_m_s: s.v0_m_s + s.a0_m_s2 * tau,
            a0_m_s2: s.a0_m_s2,
        }
    }
}

/// A platform replaying a sampled motion (a test signal, a measured floor): samples at t = i·dt,
/// linearly interpolated between them, held at the last sample after the end.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledPlatform {
    inverse_dt: f64,
    motion: Vec<PlatformMotion>,
}

impl SampledPlatform {
    /// The samples `motion`, `dt_s` apart (at least one).
    pub fn new(dt_s: f64, motion: Vec<PlatformMotion>) -> Self {
        Self { inverse_dt: 1.0 / dt_s, motion }
    }
}

impl PlatformInput for SampledPlatform {
    #[inline(always)]
    fn at(&self, t: f64) -> PlatformMotion {
        let x = (t * self.inverse_dt).max(0.0);
        let i = x as usize;
        let Some(&a) = self.motion.get(i) else { return self.motion.last().copied().unwrap_or_default() };
        let Some(&b) = self.motion.get(i + 1) else { return a };
        let f = x - i as f64;
        PlatformMotion {
            q0_m: a.q0_m + f * (b.q0_m - a.q0_m),
            v0_m_s: a.v0_m_s + f * (b.v0_m_s - a.v0_m_s),
            a0_m_s2: a.a0_m_s2 + f * (b.a0_m_s2 - a.a0_m_s2),
        }
    }
}
