//! A seeded test signal of a spectral class: white noise shaped by the class's H(f) in the
//! frequency domain, scaled so that its band r.m.s. meets the class's target, with cosine tapers
//! at both ends. Displacement, velocity and acceleration are one smooth motion (the taper is
//! applied to the displacement and differentiated exactly), so a rig can replay it without drift.

use super::class::{SpectralClass, BAND_LOW_HZ};
use crate::comfort::{evaluate, Weighting};
use crate::error::{Error, Result};
use crate::signal::{welch_psd, Psd};
use crate::sim::{PlatformMotion, SampledPlatform};
use nalgebra::Complex;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use serde::Serialize;
use std::f64::consts::PI;

/// Length of the cosine taper at each end, s.
pub const TAPER_S: f64 = 0.5;

/// A test signal measured against its class: what a lab checks before it runs the rig.
#[derive(Debug, Clone, Serialize)]
pub struct SignalCheck {
    /// r.m.s. in the class's band, m/s² (the target, by construction).
    pub band_rms_m_s2: f64,
    /// Wk-weighted r.m.s. (ISO 2631-1), m/s².
    pub aw_m_s2: f64,
    /// Unweighted r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Peak-to-peak displacement, m.
    pub stroke_m: f64,
    /// Largest |velocity|, m/s.
    pub max_velocity_m_s: f64,
    /// Largest |acceleration|, m/s².
    pub max_accel_m_s2: f64,
    /// Fraction of the Welch PSD's bins in the band that lie inside the class's tolerance.
    pub psd_within_tolerance_fraction: f64,
    /// The acceleration's Welch PSD (16 s segments), (m/s²)²/Hz.
    #[serde(skip)]
    pub psd: Psd,
}

/// A platform time history, sampled uniformly from t = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct TestSignal {
    /// Sample interval, s.
    pub dt_s: f64,
    /// Platform displacement, m.
    pub displacement_m: Vec<f64>,
    /// Platform velocity, m/s.
    pub velocity_m_s: Vec<f64>,
    /// Platform acceleration, m/s².
    pub accel_m_s2: Vec<f64>,
}

impl TestSignal {
    /// `duration_s` of class `class` sampled at `1/dt_s`, from `seed`.
    pub fn generate(class: &SpectralClass, duration_s: f64, dt_s: f64, seed: u64) -> Result<Self> {
        crate::error::require_positive("duration_s", duration_s)?;
        crate::error::require_positive("dt_s", dt_s)?;
        if duration_s < 4.0 * TAPER_S {
            return Err(Error::invalid(
                "duration_s",
                format!(">= {} s (the two tapers)", 4.0 * TAPER_S),
                duration_s,
            ));
        }
        let n = crate::budget::steps("duration_s", duration_s, "dt_s", dt_s)?;
        // The signal is kept whole (three histories and the spectra): samples, not steps.
        crate::budget::count(
            "duration_s / dt_s (samples of the signal)",
            n as u64,
            crate::budget::MAX_SAMPLES,
        )?;
        let n = (duration_s / dt_s).round() as usize;
        let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(seed);
        let mut noise: Vec<f64> = (0..n).map(|_| StandardNormal.sample(&mut rng)).collect();
        let fft = crate::signal::forward_fft(n);
        let mut white = fft.make_output_vec();
        fft.process(&mut noise, &mut white).map_err(|e| Error::Numerical(e.to_string()))?;
        // The periodic displacement and its two derivatives: D = −A/ω², V = jω·D, A = W·H.
        let df = 1.0 / (n as f64 * dt_s);
        let last = white.len() - 1;
        let spectrum = |k: usize, order: i32| -> Complex<f64> {
            if k == 0 || (n.is_multiple_of(2) && k == last) {
                return Complex::new(0.0, 0.0);
            }
            let f = k as f64 * df;
            let jw = Complex::new(0.0, 2.0 * PI * f);
            white[k] * class.shape(f) * jw.powi(order - 2)
        };
        let periodic = |order: i32| -> Result<Vec<f64>> {
            let ifft = crate::signal::inverse_fft(n);
            let mut spec: Vec<Complex<f64>> = (0..white.len()).map(|k| spectrum(k, order)).collect();
            let mut out = ifft.make_output_vec();
            ifft.process(&mut spec, &mut out).map_err(|e| Error::Numerical(e.to_string()))?;
            Ok(out.into_iter().map(|x| x / n as f64).collect())
        };
        let (d, v, a) = (periodic(0)?, periodic(1)?, periodic(2)?);
        let t_end = n as f64 * dt_s;
        let mut sig = Self {
            dt_s,
            displacement_m: Vec::with_capacity(n),
            velocity_m_s: Vec::with_capacity(n),
            accel_m_s2: Vec::with_capacity(n),
        };
        for i in 0..n {
            let (w, w1, w2) = taper(i as f64 * dt_s, t_end);
            sig.displacement_m.push(w * d[i]);
            sig.velocity_m_s.push(w * v[i] + w1 * d[i]);
            sig.accel_m_s2.push(w * a[i] + 2.0 * w1 * v[i] + w2 * d[i]);
        }
        let scale = class.rms_target_m_s2 / sig.band_rms_m_s2(class)?;
        for x in sig.displacement_m.iter_mut().chain(&mut sig.velocity_m_s).chain(&mut sig.accel_m_s2) {
            *x *= scale;
        }
        Ok(sig)
    }

    /// The acceleration's r.m.s. in the class's band (8-pole 0.89 Hz – f_top), m/s², from its
    /// spectrum (Parseval).
    pub fn band_rms_m_s2(&self, class: &SpectralClass) -> Result<f64> {
        let n = self.accel_m_s2.len();
        let fft = crate::signal::forward_fft(n);
        let mut x = self.accel_m_s2.clone();
        let mut spec = fft.make_output_vec();
        fft.process(&mut x, &mut spec).map_err(|e| Error::Numerical(e.to_string()))?;
        let df = 1.0 / (n as f64 * self.dt_s);
        let ms: f64 = spec
            .iter()
            .enumerate()
            .map(|(k, c)| {
                // Bins other than 0 and (for even n) Nyquist stand for their negative twins too.
                let twice = if k == 0 || (n.is_multiple_of(2) && k == spec.len() - 1) { 1.0 } else { 2.0 };
                twice * c.norm_sqr() * class.band_gain_sq(k as f64 * df)
            })
            .sum::<f64>()
            / (n as f64 * n as f64);
        Ok(ms.sqrt())
    }

    /// The signal measured against `class`.
    pub fn check(&self, class: &SpectralClass) -> Result<SignalCheck> {
        let fs = 1.0 / self.dt_s;
        let measured = evaluate(&self.accel_m_s2, fs, Weighting::Wk)?;
        let segment = ((fs * 16.0).round() as usize).min(self.accel_m_s2.len());
        let psd = welch_psd(&self.accel_m_s2, fs, segment)?;
        let tolerance = class.tolerance();
        let (mut inside, mut bins) = (0usize, 0usize);
        for (&f, &g) in psd.freq_hz.iter().zip(&psd.density) {
            if (BAND_LOW_HZ..=class.band_top_hz).contains(&f) {
                let (lo, hi) = tolerance(f);
                bins += 1;
                inside += (lo..=hi).contains(&g) as usize;
            }
        }
        let max_abs = |x: &[f64]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        Ok(SignalCheck {
            band_rms_m_s2: self.band_rms_m_s2(class)?,
            aw_m_s2: measured.aw_m_s2,
            rms_m_s2: measured.rms_m_s2,
            stroke_m: self.stroke_m(),
            max_velocity_m_s: max_abs(&self.velocity_m_s),
            max_accel_m_s2: max_abs(&self.accel_m_s2),
            psd_within_tolerance_fraction: inside as f64 / bins.max(1) as f64,
            psd,
        })
    }

    /// Peak-to-peak displacement, m.
    pub fn stroke_m(&self) -> f64 {
        let (lo, hi) = self
            .displacement_m
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        hi - lo
    }

    /// Checks that the platform stays within a rig's total (peak-to-peak) stroke, m.
    pub fn check_stroke(&self, key: &str, stroke_m: f64) -> Result<()> {
        crate::error::require_positive(key, stroke_m)?;
        let need = self.stroke_m();
        if need > stroke_m {
            return Err(Error::invalid(
                key,
                format!(">= the signal's peak-to-peak displacement ({need:.4} m)"),
                stroke_m,
            ));
        }
        Ok(())
    }

    /// The motion as a platform input (linear interpolation between samples).
    pub fn platform(&self) -> SampledPlatform {
        let motion = (0..self.accel_m_s2.len())
            .map(|i| PlatformMotion {
                q0_m: self.displacement_m[i],
                v0_m_s: self.velocity_m_s[i],
                a0_m_s2: self.accel_m_s2[i],
            })
            .collect();
        SampledPlatform::new(self.dt_s, motion)
    }

    /// The duration, s.
    pub fn duration_s(&self) -> f64 {
        self.accel_m_s2.len() as f64 * self.dt_s
    }
}

/// The taper at `t` of a signal ending at `t_end`, over the first and last T = [`TAPER_S`], and its
/// first and second time derivatives. It is the integral of a raised cosine,
/// w = τ/T − sin(2πτ/T)/2π, not the raised cosine itself: w, w′ and w″ all vanish at τ = 0 and
/// w′, w″ at τ = T, so the platform's displacement, velocity and acceleration start and end at
/// zero and the acceleration has no jump where a taper meets the signal (a raised cosine on the
/// displacement leaves a step of ½(π/T)²·d in the acceleration there).
fn taper(t: f64, t_end: f64) -> (f64, f64, f64) {
    let (tau, sign) = if t < TAPER_S {
        (t, 1.0)
    } else if t > t_end - TAPER_S {
        (t_end - t, -1.0)
    } else {
        return (1.0, 0.0, 0.0);
    };
    let k = 2.0 * PI / TAPER_S;
    let (sin, cos) = (k * tau).sin_cos();
    (tau / TAPER_S - sin / (2.0 * PI), sign * (1.0 - cos) / TAPER_S, k * sin / TAPER_S)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::welch_psd;

    fn em3(seed: u64) -> (SpectralClass, TestSignal) {
        let c = SpectralClass::by_name("EM3").unwrap();
        (c, TestSignal::generate(&c, 200.0, 0.002, seed).unwrap())
    }

    #[test]
    fn the_signal_meets_its_band_rms_and_is_the_same_for_the_same_seed() {
        let (c, s) = em3(1);
        assert!((s.band_rms_m_s2(&c).unwrap() - 1.73).abs() < 1e-12);
        // Independently of the Parseval sum that scaled it: the Welch PSD through the band's gain.
        let check = s.check(&c).unwrap();
        let welch = check.psd.integrate(|f| c.band_gain_sq(f)).sqrt();
        assert!((welch / 1.73 - 1.0).abs() < 0.02, "{welch}");
        assert!(check.psd_within_tolerance_fraction > 0.5 && check.stroke_m == s.stroke_m());
        assert_eq!(s, em3(1).1);
        assert_ne!(s, em3(2).1);
    }

    #[test]
    fn displacement_velocity_and_acceleration_are_one_motion_that_starts_and_ends_at_rest() {
        let c = SpectralClass::by_name("EM3").unwrap();
        let s = TestSignal::generate(&c, 60.0, 0.0005, 3).unwrap();
        let dt = s.dt_s;
        // Central differences of the samples agree with the analytic derivatives.
        let n = s.accel_m_s2.len();
        let (mut ev, mut ea, mut vmax, mut amax) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for i in 1..n - 1 {
            let v = (s.displacement_m[i + 1] - s.displacement_m[i - 1]) / (2.0 * dt);
            let a = (s.velocity_m_s[i + 1] - s.velocity_m_s[i - 1]) / (2.0 * dt);
            ev = ev.max((v - s.velocity_m_s[i]).abs());
            ea = ea.max((a - s.accel_m_s2[i]).abs());
            vmax = vmax.max(s.velocity_m_s[i].abs());
            amax = amax.max(s.accel_m_s2[i].abs());
        }
        assert!(ev < 1e-3 * vmax && ea < 1e-3 * amax, "{ev} {vmax} {ea} {amax}");
        assert_eq!((s.displacement_m[0], s.velocity_m_s[0], s.accel_m_s2[0]), (0.0, 0.0, 0.0));
        let end = (s.displacement_m[n - 1], s.velocity_m_s[n - 1], s.accel_m_s2[n - 1]);
        assert!(end.0.abs() < 1e-9 && end.1.abs() < 1e-6 && end.2.abs() < 1e-2 * amax, "{end:?}");
    }

    #[test]
    fn the_welch_psd_of_the_signal_follows_the_scaled_target() {
        // The mean square in one-third-octave bands from 1.6 to 6.3 Hz, each from several Welch
        // bins of ~100 averages, within 15 % of the integral of the scaled target over the band.
        let c = SpectralClass::by_name("EM3").unwrap();
        let s = TestSignal::generate(&c, 400.0, 0.002, 4).unwrap();
        let psd = welch_psd(&s.accel_m_s2, 1.0 / s.dt_s, 4096).unwrap();
        let k = c.signal_scale().powi(2);
        for n in 2..=8 {
            let (lo, hi) = (10f64.powf((n as f64 - 0.5) / 10.0), 10f64.powf((n as f64 + 0.5) / 10.0));
            let inside = |f: f64| if (lo..hi).contains(&f) { 1.0 } else { 0.0 };
            let (got, want) = (psd.integrate(inside), k * c.integrate(inside));
            assert!((got / want - 1.0).abs() < 0.15, "{lo:.2}–{hi:.2} Hz: {got} vs {want}");
        }
    }

    #[test]
    fn a_rig_shorter_than_the_signal_is_refused() {
        let (_, s) = em3(5);
        assert!(s.check_stroke("stroke_m", 1.0).is_ok());
        let e = s.check_stroke("stroke_m", 0.5 * s.stroke_m()).unwrap_err().to_string();
        assert!(e.contains("stroke_m"), "{e}");
    }
}
