//! `spectrum`: an input class of the seat-test standards, its target PSD and a seeded test signal.

use crate::error::{Error, Result};
use crate::params::{Caller, SAMPLE_RATE, SPECTRUM_DURATION, STROKE};
use ridelab::test_input::{SignalCheck, SpectralClass, TestSignal, BAND_LOW_HZ, CLASS_SOURCE, TAPER_S};
use serde::{Serialize, Serializer};
use serde_json::json;

/// A class's target and a seeded platform drive signal checked against it.
#[derive(Debug, Clone)]
pub struct Spectrum {
    /// The class.
    pub class: SpectralClass,
    /// The length of the test signal, s.
    pub duration_s: f64,
    /// The sample rate of the test signal, Hz.
    pub sample_rate_hz: f64,
    /// The seed of the test signal (same seed, same bytes).
    pub seed: u64,
    /// The rig's total (peak-to-peak) stroke, m; a signal beyond it is refused.
    pub stroke_m: f64,
}

impl Spectrum {
    /// The signal's length when none is asked for, s.
    pub const DURATION_S: f64 = 180.0;
    /// The sample rate when none is asked for, Hz.
    pub const SAMPLE_RATE_HZ: f64 = 1000.0;
    /// The seed when none is asked for.
    pub const SEED: u64 = 1;
    /// The rig's stroke when none is given: an assumed servo-hydraulic rig of ±75 mm, m.
    pub const STROKE_M: f64 = 0.15;

    /// `class` with the defaults.
    pub fn new(class: SpectralClass) -> Self {
        Self {
            class,
            duration_s: Self::DURATION_S,
            sample_rate_hz: Self::SAMPLE_RATE_HZ,
            seed: Self::SEED,
            stroke_m: Self::STROKE_M,
        }
    }

    /// Generates and checks the signal; inputs are named for `caller`.
    pub fn run(&self, caller: Caller) -> Result<SpectrumReport> {
        let c = &self.class;
        let rate = SAMPLE_RATE.name(caller);
        if !(self.sample_rate_hz.is_finite() && self.sample_rate_hz >= 4.0 * c.band_top_hz) {
            return Err(Error::Input(format!(
                "{rate}: must be >= 4 × the band's top {} Hz, got {}",
                c.band_top_hz, self.sample_rate_hz
            )));
        }
        let signal = TestSignal::generate(c, self.duration_s, 1.0 / self.sample_rate_hz, self.seed)
            .map_err(|error| Error::By { by: format!("{}/{rate}", SPECTRUM_DURATION.name(caller)), error })?;
        signal.check_stroke(STROKE.name(caller), self.stroke_m)?;
        let check = signal.check(c)?;
        Ok(SpectrumReport { request: self.clone(), signal, check })
    }
}

/// The class's target, the signal and its check.
pub struct SpectrumReport {
    /// What was asked for.
    pub request: Spectrum,
    /// The platform drive signal.
    pub signal: TestSignal,
    /// The signal measured against the class.
    pub check: SignalCheck,
}

impl Serialize for SpectrumReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error as _;
        let (r, c) = (&self.request, &self.request.class);
        let mut signal = serde_json::to_value(&self.check).map_err(S::Error::custom)?;
        for (k, v) in [
            ("seed", json!(r.seed)),
            ("duration_s", json!(self.signal.duration_s())),
            ("sample_rate_hz", json!(r.sample_rate_hz)),
            ("taper_s", json!(TAPER_S)),
            ("rig_stroke_m", json!(r.stroke_m)),
        ] {
            signal[k] = v;
        }
        json!({
            "class": c.name,
            "source": CLASS_SOURCE,
            "high_pass": { "poles": c.high_pass_poles, "corner_hz": c.high_pass_hz },
            "low_pass": { "poles": c.low_pass_poles, "corner_hz": c.low_pass_hz },
            "g0_m2_s4_hz": c.g0_m2_s4_hz,
            "psd_peak_hz": c.psd_peak().freq_hz,
            "psd_peak_m2_s4_hz": c.psd_peak().value,
            "band_hz": [BAND_LOW_HZ, c.band_top_hz],
            "rms_m_s2": c.rms_target_m_s2,
            "g0_band_rms_m_s2": c.band_rms_of_g0_m_s2(),
            "g0_consistent": !c.is_g0_inconsistent(),
            "aw_m_s2": c.signal_aw_m_s2(),
            "signal": signal,
        })
        .serialize(s)
    }
}
