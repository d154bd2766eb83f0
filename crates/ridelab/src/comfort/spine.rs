//! ISO 2631-5:2018, vibration containing multiple shocks: the lumbar spine's response to the
//! seat's vertical acceleration, the acceleration dose D_z and, with a person, the Annex C
//! prediction of the spine's daily compressive stress, the risk factor R and the probability of
//! injury.
//!
//! The seat-to-spine transfer function has one complex zero pair (ω1 = 34.0 rad/s, ζ1 = 0.35) and
//! six pole pairs; it is normalised to a gain of 1 at 0 Hz (the spine follows a slow seat) and
//! applied in the frequency domain to the acceleration with its mean removed, zero-padded so
//! that the response does not wrap around.

use crate::error::{require_positive, Error, Result};
use nalgebra::Complex;
use serde::Serialize;

/// The zero pair (ω, rad/s; ζ).
pub const SPINE_ZERO: (f64, f64) = (34.0, 0.35);
/// The pole pairs (ω, rad/s; ζ).
pub const SPINE_POLES: [(f64, f64); 6] =
    [(31.0, 0.21), (230.0, 0.88), (260.0, 0.80), (320.0, 0.40), (380.0, 0.75), (420.0, 0.65)];

/// s² + 2ζω·s + ω² at `s`.
fn pair(s: Complex<f64>, (w, z): (f64, f64)) -> Complex<f64> {
    s * s + s * (2.0 * z * w) + w * w
}

/// H(j2πf) of the seat-to-spine transfer, normalised to H(0) = 1.
pub fn spine_response(freq_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
    let gain = SPINE_POLES.iter().map(|p| p.0 * p.0).product::<f64>() / (SPINE_ZERO.0 * SPINE_ZERO.0);
    SPINE_POLES.iter().fold(pair(s, SPINE_ZERO) * gain, |h, &p| h / pair(s, p))
}

/// The spine's acceleration (m/s²) for a seat acceleration `accel_m_s2` sampled at `fs_hz`.
pub fn spine_acceleration(accel_m_s2: &[f64], fs_hz: f64) -> Result<Vec<f64>> {
    require_positive("sample rate (Hz)", fs_hz)?;
    if accel_m_s2.len() < 2 {
        return Err(Error::invalid("samples", ">= 2", accel_m_s2.len()));
    }
    let n = accel_m_s2.len();
    let mean = accel_m_s2.iter().sum::<f64>() / n as f64;
    let m = (2 * n).next_power_of_two();
    let mut x = vec![0.0; m];
    for (xi, a) in x.iter_mut().zip(accel_m_s2) {
        *xi = a - mean;
    }
    let fft = crate::signal::forward_fft(m);
    let mut spec = fft.make_output_vec();
    fft.process(&mut x, &mut spec).map_err(|e| Error::Numerical(e.to_string()))?;
    let df = fs_hz / m as f64;
    let last = spec.len() - 1;
    for (k, c) in spec.iter_mut().enumerate() {
        *c *= spine_response(k as f64 * df);
        if k == 0 || k == last {
            c.im = 0.0;
        }
    }
    let ifft = crate::signal::inverse_fft(m);
    ifft.process(&mut spec, &mut x).map_err(|e| Error::Numerical(e.to_string()))?;
    x.truncate(n);
    x.iter_mut().for_each(|v| *v /= m as f64);
    Ok(x)
}

/// The positive peaks of `x` between zero crossings: the largest value of each run of positive
/// samples.
pub fn positive_peaks(x: &[f64]) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut run: Option<f64> = None;
    for &v in x {
        if v > 0.0 {
            run = Some(run.map_or(v, |p: f64| p.max(v)));
        } else if let Some(p) = run.take() {
            peaks.push(p);
        }
    }
    peaks.extend(run);
    peaks
}

/// Sex of the person of Annex C.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sex {
    /// Male.
    Male,
    /// Female.
    Female,
}

impl Sex {
    /// m_z, MPa per m/s²: the stress of the lumbar spine per unit of dose.
    pub fn mz_mpa_per_m_s2(self) -> f64 {
        match self {
            Sex::Male => 0.029,
            Sex::Female => 0.025,
        }
    }

    /// S_age, MPa per year: the loss of the spine's ultimate strength with age.
    pub fn strength_loss_mpa_per_year(self) -> f64 {
        match self {
            Sex::Male => 0.052,
            Sex::Female => 0.039,
        }
    }

    /// (α, β) of the Weibull probability of injury.
    pub fn weibull(self) -> (f64, f64) {
        match self {
            Sex::Male => (1.613, 2.799),
            Sex::Female => (0.959, 3.709),
        }
    }
}

impl std::str::FromStr for Sex {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "male" => Ok(Sex::Male),
            "female" => Ok(Sex::Female),
            _ => Err(Error::invalid("sex", "male or female", s)),
        }
    }
}

/// A working life of Annex C.
///
/// The year i of the n (i = 0 … n−1) is at age b + i: the reading that gives the male worked
/// example of ISO 2631-5:2018 Annex C its printed R = 1.22 (b = 20, n = 20, N = 120, S_d =
/// 1.623 MPa; the ages b+1 … b+n give 1.2333). The standard's female example (R = 0.97) is
/// reported to fit the other reading, b+1 … b+n: the two examples disagree, and no one reading
/// reproduces both. ridelab follows the male example, which the test checks to its two decimals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpinePerson {
    /// Sex.
    pub sex: Sex,
    /// b, age at the start of the exposure, years.
    pub start_age_y: f64,
    /// n, years of exposure.
    pub years: u32,
    /// N, exposure days a year.
    pub days_per_year: f64,
}

/// One record (or day) of ISO 2631-5.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpineDose {
    /// D_z = 1.07·(Σ A_i⁶)^⅙ over the record's positive spine peaks, m/s²: for a day of one
    /// record only (a day of several has no single D_z; their time-weighted dose is `dzd_m_s2`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dz_m_s2: Option<f64>,
    /// Each record's D_z, m/s², for a day of several records (absent for one).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub records_dz_m_s2: Vec<f64>,
    /// D_zd = D_z·(t_d/t_m)^⅙, m/s²: the dose of a day of `exposure_h`.
    pub dzd_m_s2: f64,
    /// S_d = m_z·D_zd, MPa.
    pub sd_mpa: f64,
    /// S_stat = m_z·9.81, MPa (the static stress of the seated body's weight).
    pub s_stat_mpa: f64,
    /// Number of positive peaks.
    pub peaks: usize,
    /// Largest peak of the spine's acceleration, m/s².
    pub peak_m_s2: f64,
    /// Daily exposure, h.
    pub exposure_h: f64,
    /// The person's sex (m_z).
    pub sex: Sex,
    /// R = [Σ_i (S_d·N^⅙/(S_ui − S_stat))⁶]^⅙ over the years i = 0…n−1, S_ui = 6.75 − S_age·(b + i)
    /// (Annex C; the reading of its male worked example, see [`SpinePerson`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub r_factor: Option<f64>,
    /// 1 − exp(−(R/α)^β).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub injury_probability: Option<f64>,
}

/// One record's dose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RecordDose {
    /// D_z = 1.07·(Σ A_i⁶)^⅙ over the record's positive spine peaks, m/s².
    pub dz_m_s2: f64,
    /// Number of positive peaks.
    pub peaks: usize,
    /// The largest, m/s².
    pub peak_m_s2: f64,
    /// Length of the record, s.
    pub measured_s: f64,
}

/// The dose of a seat acceleration `accel_m_s2` sampled at `fs_hz`.
pub fn record_dose(accel_m_s2: &[f64], fs_hz: f64) -> Result<RecordDose> {
    let spine = spine_acceleration(accel_m_s2, fs_hz)?;
    let peaks = positive_peaks(&spine);
    Ok(RecordDose {
        dz_m_s2: 1.07 * peaks.iter().map(|a| a.powi(6)).sum::<f64>().powf(1.0 / 6.0),
        peaks: peaks.len(),
        peak_m_s2: peaks.iter().copied().fold(0.0, f64::max),
        measured_s: accel_m_s2.len() as f64 / fs_hz,
    })
}

impl SpineDose {
    /// The day of the parts (each record with its daily exposure, h): D_zd = (Σ D_zi⁶·t_di/t_mi)^⅙;
    /// R and the probability when `person` is given.
    pub fn of_day(parts: &[(RecordDose, f64)], sex: Sex, person: Option<&SpinePerson>) -> Result<Self> {
        if parts.is_empty() {
            return Err(Error::invalid("exposures", "at least one", 0));
        }
        let mut sum = 0.0;
        for (r, exposure_h) in parts {
            require_positive("exposure (h)", *exposure_h)?;
            require_positive("measurement duration (s)", r.measured_s)?;
            sum += r.dz_m_s2.powi(6) * exposure_h * 3600.0 / r.measured_s;
        }
        let dzd = sum.powf(1.0 / 6.0);
        let mz = sex.mz_mpa_per_m_s2();
        let (sd, s_stat) = (mz * dzd, mz * 9.81);
        let r = person.map(|p| risk_factor(sd, s_stat, p)).transpose()?;
        let (alpha, beta) = sex.weibull();
        Ok(Self {
            dz_m_s2: (parts.len() == 1).then(|| parts[0].0.dz_m_s2),
            records_dz_m_s2: if parts.len() > 1 {
                parts.iter().map(|p| p.0.dz_m_s2).collect()
            } else {
                Vec::new()
            },
            dzd_m_s2: dzd,
            sd_mpa: sd,
            s_stat_mpa: s_stat,
            peaks: parts.iter().map(|p| p.0.peaks).sum(),
            peak_m_s2: parts.iter().map(|p| p.0.peak_m_s2).fold(0.0, f64::max),
            exposure_h: parts.iter().map(|p| p.1).sum(),
            sex,
            r_factor: r,
            injury_probability: r.map(|r| 1.0 - (-(r / alpha).powf(beta)).exp()),
        })
    }
}

/// R of Annex C for a daily stress `sd_mpa` over `person`'s working life.
fn risk_factor(sd_mpa: f64, s_stat_mpa: f64, p: &SpinePerson) -> Result<f64> {
    require_positive("start age (years)", p.start_age_y)?;
    require_positive("days per year", p.days_per_year)?;
    if p.years == 0 {
        return Err(Error::invalid("years", ">= 1", 0));
    }
    crate::budget::count("years", p.years as u64, 200)?;
    let loss = p.sex.strength_loss_mpa_per_year();
    let mut sum = 0.0;
    for i in 0..p.years {
        let su = 6.75 - loss * (p.start_age_y + i as f64);
        if su <= s_stat_mpa {
            return Err(Error::invalid(
                "start age + years",
                format!("an age at which S_u = 6.75 − {loss}·age stays above S_stat = {s_stat_mpa:.3} MPa"),
                p.start_age_y + i as f64,
            ));
        }
        sum += (sd_mpa * p.days_per_year.powf(1.0 / 6.0) / (su - s_stat_mpa)).powi(6);
    }
    Ok(sum.powf(1.0 / 6.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn the_transfer_is_one_at_rest_and_falls_above_the_poles() {
        assert!((spine_response(0.0) - Complex::new(1.0, 0.0)).norm() < 1e-12);
        // 6 pole pairs over 1 zero pair: −40 dB/decade × 5 far above 420 rad/s.
        let (a, b) = (spine_response(1000.0).norm(), spine_response(10_000.0).norm());
        assert!((a / b).log10() > 9.5, "{a} {b}");
    }

    #[test]
    fn a_sine_gives_one_peak_a_cycle_of_the_transfer_times_its_amplitude() {
        // Closed form: N = f·T peaks of A·|H(f)| give D_z = 1.07·A·|H(f)|·N^⅙.
        let (fs, f, amp, secs) = (1000.0, 2.0, 3.0, 20.0);
        let n = (fs * secs) as usize;
        let x: Vec<f64> = (0..n).map(|i| amp * (2.0 * PI * f * i as f64 / fs).sin()).collect();
        let d = record_dose(&x, fs).unwrap();
        assert_eq!(d.peaks, 40);
        let want = 1.07 * amp * spine_response(f).norm() * 40f64.powf(1.0 / 6.0);
        assert!((d.dz_m_s2 / want - 1.0).abs() < 0.01, "{} vs {want}", d.dz_m_s2);
    }

    /// ISO 2631-5:2018 Annex C's male example: a day of S_d = 1.623 MPa (5 shocks of 40 m/s²,
    /// 82 kg), from age b = 20 for n = 20 years of N = 120 days: R = 1.22 as printed, which is the
    /// sum over the ages b … b+n−1 (the ages b+1 … b+n give 1.2333).
    #[test]
    fn the_standards_male_example_gives_its_printed_r() {
        let person = SpinePerson { sex: Sex::Male, start_age_y: 20.0, years: 20, days_per_year: 120.0 };
        let s_stat = Sex::Male.mz_mpa_per_m_s2() * 9.81;
        let r = risk_factor(1.623, s_stat, &person).unwrap();
        assert_eq!(format!("{r:.2}"), "1.22", "{r}");
        assert!((r - 1.2199).abs() < 1e-4, "{r}");
    }

    #[test]
    fn the_daily_dose_and_the_risk_follow_annex_c() {
        let person = SpinePerson { sex: Sex::Male, start_age_y: 20.0, years: 2, days_per_year: 240.0 };
        // One part of D_z = 10 m/s² over 1 h, worked 8 h: D_zd = 10·8^⅙.
        let hour = RecordDose { dz_m_s2: 10.0, peaks: 5, peak_m_s2: 3.0, measured_s: 3600.0 };
        let d = SpineDose::of_day(&[(hour, 8.0)], Sex::Male, Some(&person)).unwrap();
        let dzd = 10.0 * 8f64.powf(1.0 / 6.0);
        assert!((d.dzd_m_s2 - dzd).abs() < 1e-12);
        assert!((d.sd_mpa - 0.029 * dzd).abs() < 1e-12);
        let s_stat = 0.029 * 9.81;
        let term = |age: f64| (0.029 * dzd * 240f64.powf(1.0 / 6.0) / (6.75 - 0.052 * age - s_stat)).powi(6);
        let r = (term(20.0) + term(21.0)).powf(1.0 / 6.0);
        assert!((d.r_factor.unwrap() - r).abs() < 1e-12);
        let p = 1.0 - (-(r / 1.613f64).powf(2.799)).exp();
        assert!((d.injury_probability.unwrap() - p).abs() < 1e-12);
        assert_eq!((d.dz_m_s2, d.records_dz_m_s2.len()), (Some(10.0), 0), "one record: its D_z");
        let two = SpineDose::of_day(&[(hour, 4.0), (hour, 4.0)], Sex::Male, None).unwrap();
        assert_eq!((two.dz_m_s2, two.records_dz_m_s2), (None, vec![10.0, 10.0]), "two: no single D_z");
        assert!((two.dzd_m_s2 - dzd).abs() < 1e-12, "the same day in two halves");
        // Too old for the strength model: refused, naming the age.
        let old = SpinePerson { start_age_y: 125.0, ..person };
        let e = SpineDose::of_day(&[(hour, 8.0)], Sex::Male, Some(&old)).unwrap_err().to_string();
        assert!(e.contains("age"), "{e}");
    }
}
