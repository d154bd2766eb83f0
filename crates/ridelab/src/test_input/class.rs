//! The input spectral classes of the seat-test standards, as defined in the HVLab HRV Toolbox
//! (`hvtestspectrum`) after EN ISO 7096:2000 (earth-moving machinery), EN 13490:2001 (industrial
//! trucks) and BS ISO 5007:2003 (agricultural tractors): a target acceleration PSD
//! G(f) = G0·|H(f)|², H a cascade of Butterworth high- and low-pass sections, with a tolerance
//! band G ± 0.1·max G and an r.m.s. target in a band 0.89 Hz – f_top (8-pole Butterworth edges).

use crate::error::{Error, Result};
use crate::linear::Peak;
use nalgebra::Complex;
use serde::Serialize;
use std::f64::consts::PI;

/// One class of the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectralClass {
    /// `EM1` … `EM9` (ISO 7096), `IT1` … `IT4` (EN 13490), `AG1` … `AG3` (ISO 5007).
    pub name: &'static str,
    /// Poles of the high-pass.
    pub high_pass_poles: u8,
    /// Corner of the high-pass, Hz.
    pub high_pass_hz: f64,
    /// Poles of the low-pass.
    pub low_pass_poles: u8,
    /// Corner of the low-pass, Hz.
    pub low_pass_hz: f64,
    /// G0, (m/s²)²/Hz.
    pub g0_m2_s4_hz: f64,
    /// The r.m.s. target of the test signal in the band, m/s².
    pub rms_target_m_s2: f64,
    /// The band's upper edge f_top, Hz (the lower is [`BAND_LOW_HZ`]).
    pub band_top_hz: f64,
}

/// The lower edge of every class's r.m.s. band, Hz.
pub const BAND_LOW_HZ: f64 = 0.89;

/// Where the table comes from.
pub const CLASS_SOURCE: &str =
    "HVLab HRV Toolbox hvtestspectrum, after EN ISO 7096:2000, EN 13490:2001, BS ISO 5007:2003";

const fn class(
    name: &'static str,
    hp: (u8, f64),
    lp: (u8, f64),
    g0: f64,
    rms: f64,
    top: f64,
) -> SpectralClass {
    SpectralClass {
        name,
        high_pass_poles: hp.0,
        high_pass_hz: hp.1,
        low_pass_poles: lp.0,
        low_pass_hz: lp.1,
        g0_m2_s4_hz: g0,
        rms_target_m_s2: rms,
        band_top_hz: top,
    }
}

/// Every class, in the table's order.
pub const CLASSES: [SpectralClass; 16] = [
    class("EM1", (4, 1.5), (4, 2.5), 2.82, 1.71, 11.22),
    class("EM2", (4, 1.5), (4, 3.0), 2.72, 2.05, 11.22),
    class("EM3", (4, 1.5), (4, 3.0), 1.93, 1.73, 11.22),
    class("EM4", (4, 1.5), (4, 3.0), 0.60, 0.96, 11.22),
    class("EM5", (4, 1.5), (1, 3.5), 1.11, 1.94, 17.78),
    class("EM6", (2, 6.5), (2, 9.0), 0.79, 1.65, 17.78),
    class("EM7", (8, 3.0), (8, 3.5), 9.25, 2.36, 11.22),
    class("EM8", (4, 3.0), (2, 3.0), 1.45, 1.05, 17.78),
    class("EM9", (4, 3.5), (2, 4.0), 2.10, 1.63, 17.78),
    class("IT1", (4, 4.5), (2, 5.0), 1.66, 1.58, 17.78),
    class("IT2", (4, 3.0), (2, 3.0), 1.45, 1.05, 17.78),
    class("IT3", (4, 1.5), (4, 3.0), 0.60, 0.96, 11.22),
    class("IT4", (4, 1.5), (4, 3.0), 1.64, 1.59, 17.78),
    class("AG1", (8, 3.0), (8, 3.5), 9.25, 2.26, 11.22),
    class("AG2", (8, 2.1), (8, 2.6), 7.22, 1.94, 11.22),
    class("AG3", (8, 1.95), (8, 2.45), 5.85, 1.74, 11.22),
];

/// The Q of the second-order sections of an n-pole Butterworth filter, as the toolbox gives them
/// (its 0.7071 is 1/√2; none for one pole: a first-order section).
fn section_qs(poles: u8) -> &'static [f64] {
    match poles {
        2 => &[std::f64::consts::FRAC_1_SQRT_2],
        4 => &[0.541, 1.306],
        8 => &[0.510, 0.601, 0.900, 2.563],
        _ => &[],
    }
}

/// An n-pole (1, 2, 4 or 8) Butterworth high- or low-pass at `corner_hz`, evaluated at `freq_hz`:
/// two-pole sections s²/(s² + ωs/Q + ω²) or ω²/(s² + ωs/Q + ω²), one pole s/(s + ω) or ω/(s + ω).
pub fn butterworth(poles: u8, corner_hz: f64, high_pass: bool, freq_hz: f64) -> Complex<f64> {
    let w = 2.0 * PI * corner_hz;
    let s = Complex::new(0.0, 2.0 * PI * freq_hz);
    if poles == 1 {
        return if high_pass { s / (s + w) } else { Complex::new(w, 0.0) / (s + w) };
    }
    section_qs(poles).iter().fold(Complex::new(1.0, 0.0), |h, &q| {
        let num = if high_pass { s * s } else { Complex::new(w * w, 0.0) };
        h * num / (s * s + s * (w / q) + w * w)
    })
}

impl SpectralClass {
    /// The class named `name` (case-insensitive).
    pub fn by_name(name: &str) -> Result<Self> {
        CLASSES
            .iter()
            .find(|c| c.name.eq_ignore_ascii_case(name))
            .copied()
            .ok_or_else(|| Error::invalid("class", format!("one of {}", Self::names().join(", ")), name))
    }

    /// The names of every class.
    pub fn names() -> Vec<&'static str> {
        CLASSES.iter().map(|c| c.name).collect()
    }

    /// H(j2πf) of the class's cascade.
    pub fn shape(&self, freq_hz: f64) -> Complex<f64> {
        butterworth(self.high_pass_poles, self.high_pass_hz, true, freq_hz)
            * butterworth(self.low_pass_poles, self.low_pass_hz, false, freq_hz)
    }

    /// The target PSD G(f) = G0·|H(f)|², (m/s²)²/Hz.
    pub fn psd(&self, freq_hz: f64) -> f64 {
        self.g0_m2_s4_hz * self.shape(freq_hz).norm_sqr()
    }

    /// The tolerance band of the PSD as a function of the frequency (Hz): G ± 0.1·max G, the lower
    /// edge floored at 0 (the maximum found once).
    pub fn tolerance(&self) -> impl Fn(f64) -> (f64, f64) + '_ {
        let d = 0.1 * self.psd_peak().value;
        move |freq_hz| {
            let g = self.psd(freq_hz);
            ((g - d).max(0.0), g + d)
        }
    }

    /// |B(f)|² of the r.m.s. band: 8-pole Butterworth high-pass at 0.89 Hz and low-pass at f_top.
    pub fn band_gain_sq(&self, freq_hz: f64) -> f64 {
        (butterworth(8, BAND_LOW_HZ, true, freq_hz) * butterworth(8, self.band_top_hz, false, freq_hz))
            .norm_sqr()
    }

    /// The PSD's maximum: its frequency (Hz) and value ((m/s²)²/Hz).
    pub fn psd_peak(&self) -> Peak {
        crate::linear::peak(0.1, 100.0, |f| self.psd(f))
    }

    /// ∫ G(f)·g(f) df, m²/s⁴ times the unit of g.
    pub fn integrate(&self, g: impl Fn(f64) -> f64) -> f64 {
        integrate_log(0.01, 1000.0, 200_000, |f| self.psd(f) * g(f))
    }

    /// The band r.m.s. that G0 itself gives, m/s² (the table's r.m.s. target should be this).
    pub fn band_rms_of_g0_m_s2(&self) -> f64 {
        self.integrate(|f| self.band_gain_sq(f)).sqrt()
    }

    /// Whether G0 misses the table's r.m.s. target by more than 1 % (the table rounds to 3
    /// digits): EM7, whose G0 repeats AG1's. The test signal follows the r.m.s. target.
    pub fn is_g0_inconsistent(&self) -> bool {
        (self.signal_scale() - 1.0).abs() > 0.01
    }

    /// The factor the PSD is scaled by so that the band r.m.s. meets the target: a test signal's
    /// PSD is (factor)²·G.
    pub fn signal_scale(&self) -> f64 {
        self.rms_target_m_s2 / self.band_rms_of_g0_m_s2()
    }

    /// The Wk-weighted r.m.s. (ISO 2631-1) of a test signal of this class, m/s².
    pub fn signal_aw_m_s2(&self) -> f64 {
        let wk = crate::comfort::Weighting::Wk.response_fn();
        self.signal_scale() * self.integrate(|f| wk(f).norm_sqr()).sqrt()
    }
}

/// ∫ g(f) df from `lo` to `hi` Hz: the trapezoid rule on `n` log-spaced points, in d ln f.
pub fn integrate_log(lo: f64, hi: f64, n: usize, g: impl Fn(f64) -> f64) -> f64 {
    let grid = log_grid(lo, hi, n);
    let h = (grid[1] / grid[0]).ln();
    let y: Vec<f64> = grid.iter().map(|&f| g(f) * f).collect();
    h * (y.iter().sum::<f64>() - 0.5 * (y[0] + y[y.len() - 1]))
}

/// `n` log-spaced points from `lo` to `hi`.
fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn butterworth_sections_have_their_textbook_gain_at_the_corner_and_asymptotes() {
        // An n-pole Butterworth is −3 dB at its corner; Q's rounded to 3 digits move it < 1 %.
        for poles in [1u8, 2, 4, 8] {
            for high in [true, false] {
                let g = butterworth(poles, 2.0, high, 2.0).norm();
                assert!((g - 0.5f64.sqrt()).abs() < 0.01, "{poles} {high}: {g}");
            }
            // Far from the corner: |H| ≈ (f/fc)^±n.
            let low = butterworth(poles, 2.0, false, 200.0).norm();
            assert!((low / 0.01f64.powi(poles as i32) - 1.0).abs() < 0.01, "{poles}: {low}");
            let high = butterworth(poles, 2.0, true, 0.02).norm();
            assert!((high / 0.01f64.powi(poles as i32) - 1.0).abs() < 0.01, "{poles}: {high}");
        }
    }

    #[test]
    fn the_integral_of_a_flat_band_is_its_width() {
        // An n-pole Butterworth low-pass: ∫0^∞ df/(1 + (f/fc)^2n) = fc·(π/2n)/sin(π/2n).
        let fc = 3.0;
        for n in [2u8, 4, 8] {
            let got = integrate_log(0.01, 1000.0, 200_000, |f| butterworth(n, fc, false, f).norm_sqr());
            let x = PI / (2.0 * n as f64);
            // The integral starts at 0.01 Hz, where |H|² is 1.
            let want = fc * x / x.sin() - 0.01;
            assert!((got / want - 1.0).abs() < 2e-3, "{n}: {got} vs {want}");
        }
    }

    #[test]
    fn g0_gives_the_tables_rms_except_for_em7_which_repeats_ag1s_g0() {
        // The table's two columns are independent data: G0 integrated over the band reproduces the
        // printed r.m.s. to its rounding (< 0.5 %) for every class but EM7 (+4.7 %).
        for c in CLASSES {
            let off = (c.rms_target_m_s2 / c.band_rms_of_g0_m_s2() - 1.0).abs();
            if c.name == "EM7" {
                assert!(off > 0.04, "{off}");
                assert!(c.is_g0_inconsistent());
            } else {
                assert!(off < 0.005, "{}: {off}", c.name);
                assert!(!c.is_g0_inconsistent());
            }
        }
    }

    #[test]
    fn the_peak_is_where_the_psd_is_largest() {
        for c in CLASSES {
            let Peak { freq_hz: f, value: g } = c.psd_peak();
            for df in [-0.01, 0.01] {
                assert!(c.psd(f * (1.0 + df)) <= g, "{}", c.name);
            }
            assert!(f > c.high_pass_hz * 0.5 && f < c.low_pass_hz * 2.0, "{}: {f}", c.name);
            // The band is ±10 % of the peak around G, floored at zero far from it.
            let tol = c.tolerance();
            let (lo, hi) = tol(f);
            assert!((lo - 0.9 * g).abs() < 1e-12 && (hi - 1.1 * g).abs() < 1e-12);
            assert_eq!(tol(200.0).0, 0.0);
        }
    }
}
