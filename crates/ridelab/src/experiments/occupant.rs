//! The occupant alone on a rigid seat (`ridelab occupant`): its apparent mass and seat-to-head
//! transmissibility (STHT) over 0.2–20 Hz, the quantities the biodynamic models are published
//! with.

use crate::error::{require_positive, Error, Result};
use crate::linear;
use crate::occupant::AnyOccupant;
use nalgebra::Complex;
use serde::Serialize;

/// The frequency band of the response, Hz.
pub const BAND_HZ: (f64, f64) = (0.2, 20.0);

/// One frequency of the response.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct OccupantPoint {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// |apparent mass|, kg.
    pub apparent_mass_kg: f64,
    /// Phase of the apparent mass, degrees.
    pub apparent_mass_phase_deg: f64,
    /// |STHT| (NaN without a head).
    pub stht: f64,
    /// Phase of the STHT, degrees (NaN without a head).
    pub stht_phase_deg: f64,
}

/// Result of `ridelab occupant`.
#[derive(Debug, Clone, Serialize)]
pub struct OccupantResult {
    /// The model's name.
    pub model: String,
    /// Whether its values are as reproduced in reviews, not checked against the source.
    pub unverified: bool,
    /// Total mass, kg.
    pub mass_kg: f64,
    /// The mass that moves relative to the seat (the total less the part fixed to it), kg.
    pub moving_mass_kg: f64,
    /// The peak of |apparent mass| in the band, kg.
    pub apparent_mass_peak_kg: f64,
    /// Where, Hz.
    pub apparent_mass_peak_hz: f64,
    /// |apparent mass| at 0.5 Hz, kg.
    pub apparent_mass_0p5hz_kg: f64,
    /// The peak of |STHT| in the band (None without a head).
    pub stht_peak: Option<f64>,
    /// Where, Hz.
    pub stht_peak_hz: Option<f64>,
    /// The response on a log grid.
    pub points: Vec<OccupantPoint>,
}

/// The response of `occupant` (named `model`) at `points` log-spaced frequencies over
/// [`BAND_HZ`], with its peaks.
pub fn run(model: &str, unverified: bool, occupant: &AnyOccupant, points: usize) -> Result<OccupantResult> {
    if !(2..=crate::budget::MAX_POINTS as usize).contains(&points) {
        return Err(Error::invalid("points", format!("in [2, {}]", crate::budget::MAX_POINTS), points));
    }
    require_positive("occupant mass (kg)", occupant.mass_kg())?;
    let (lo, hi) = BAND_HZ;
    let f_at = |i: usize| lo * (hi / lo).powf(i as f64 / (points - 1) as f64);
    let deg = |z: Complex<f64>| z.arg().to_degrees();
    let pts = (0..points)
        .map(|i| {
            let f = f_at(i);
            let r = occupant.rigid_seat_response(f)?;
            let head = r.head.unwrap_or(Complex::new(f64::NAN, f64::NAN));
            Ok(OccupantPoint {
                freq_hz: f,
                apparent_mass_kg: r.apparent_mass_kg.norm(),
                apparent_mass_phase_deg: deg(r.apparent_mass_kg),
                stht: head.norm(),
                stht_phase_deg: deg(head),
            })
        })
        .collect::<Result<Vec<_>>>()?;
    // The peaks by a refined search (the responses are smooth); a failed solve reads as 0.
    let am = |f: f64| occupant.rigid_seat_response(f).map(|r| r.apparent_mass_kg.norm()).unwrap_or(0.0);
    let am_peak = linear::peak(lo, hi, am);
    let has_head = occupant.rigid_seat_response(1.0)?.head.is_some();
    let stht_peak = has_head.then(|| {
        linear::peak(lo, hi, |f| {
            occupant.rigid_seat_response(f).ok().and_then(|r| r.head).map_or(0.0, |h| h.norm())
        })
    });
    Ok(OccupantResult {
        model: model.to_string(),
        unverified,
        mass_kg: occupant.mass_kg(),
        moving_mass_kg: occupant.mass_kg() - occupant.fixed_mass_kg(),
        apparent_mass_peak_kg: am_peak.value,
        apparent_mass_peak_hz: am_peak.freq_hz,
        apparent_mass_0p5hz_kg: am(0.5),
        stht_peak: stht_peak.map(|p| p.value),
        stht_peak_hz: stht_peak.map(|p| p.freq_hz),
        points: pts,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::occupant::{wan_schimmels, FairleyGriffinConfig};
    use approx::assert_relative_eq;

    #[test]
    fn fairley_griffin_is_its_closed_form() {
        // M(ω) = m0 + m1·(k + jωc)/(k − ω²·m1 + jωc), k = m1·ω_n², c = 2ζ·m1·ω_n.
        let cfg = FairleyGriffinConfig { fixed_fraction: 0.2, ..Default::default() };
        let o = AnyOccupant::FairleyGriffin(cfg.build(60.0).unwrap());
        let (m0, m1, wn, z) = (12.0, 48.0, 2.0 * std::f64::consts::PI * 5.0, 0.475);
        let (k, c) = (m1 * wn * wn, 2.0 * z * m1 * wn);
        for f in [0.3, 1.0, 3.0, 5.0, 8.0, 15.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let jw = Complex::new(0.0, w);
            let expected = m0 + m1 * (k + jw * c) / (k - w * w * m1 + jw * c);
            let got = o.rigid_seat_response(f).unwrap().apparent_mass_kg;
            assert_relative_eq!(got.re, expected.re, max_relative = 1e-10);
            assert_relative_eq!(got.im, expected.im, max_relative = 1e-10);
        }
        let r = run("fairley-griffin", false, &o, 100).unwrap();
        assert!((r.apparent_mass_0p5hz_kg / 60.0 - 1.0).abs() < 0.01, "{}", r.apparent_mass_0p5hz_kg);
        assert!(
            r.apparent_mass_peak_hz > 3.0 && r.apparent_mass_peak_hz < 5.0,
            "{}",
            r.apparent_mass_peak_hz
        );
        assert_eq!((r.stht_peak, r.moving_mass_kg), (None, 48.0));
    }

    #[test]
    fn the_four_dof_models_weigh_their_mass_at_low_frequency_and_peak_at_a_few_hertz() {
        for (name, o) in [
            ("wan-schimmels", AnyOccupant::WanSchimmels(wan_schimmels())),
            ("boileau-rakheja", AnyOccupant::BoileauRakheja(crate::occupant::boileau_rakheja())),
        ] {
            let r = run(name, true, &o, 200).unwrap();
            assert!(
                (r.apparent_mass_0p5hz_kg / o.mass_kg() - 1.0).abs() < 0.02,
                "{name}: {}",
                r.apparent_mass_0p5hz_kg
            );
            assert!((2.0..10.0).contains(&r.apparent_mass_peak_hz), "{name}: {}", r.apparent_mass_peak_hz);
            assert!(
                r.stht_peak.unwrap() > 1.0 && (2.0..15.0).contains(&r.stht_peak_hz.unwrap()),
                "{name}: {r:?}"
            );
        }
    }
}
