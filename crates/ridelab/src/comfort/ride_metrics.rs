//! The metrics of a ride as a sink that takes one sample at a time: the ISO 2631-1 quantities of
//! the cushion and the floor, SEAT, the suspension travel against its end stops, the command's
//! statistics and the cushion PSD against the withdrawn FDP boundary. Nothing here knows the
//! models that made the samples.

use super::end_stops::{EndStopMetrics, EndStopTally};
use super::exposure::HoursToValues;
use super::fdp::{Boundary, FdpLimit, PsdConversion, FDP_SOURCE};
use super::metrics::evaluate_by;
use super::running::RunningComfort;
use super::spine::{record_dose, Sex, SpineDose};
use super::weighting::{time_domain_filter, Weighting, WeightingMethod};
use crate::error::Result;
use crate::signal::{Psd, WelchStream};
use serde::Serialize;

/// What the sink needs to know.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideMetricsConfig {
    /// Sample interval, s.
    pub dt_s: f64,
    /// |travel| at the end stops, m.
    pub travel_limit_m: f64,
    /// The gap of modelled end-stop buffers, m (`None` where they are counted only).
    pub end_stop_gap_m: Option<f64>,
    /// Welch segment of the cushion PSD, samples (a power of two).
    pub psd_segment: usize,
    /// Exposure of the FDP boundary drawn over the PSD, h.
    pub fdp_exposure_h: f64,
    /// How the boundary's band r.m.s. becomes a PSD.
    pub fdp_psd_conversion: PsdConversion,
    /// Whether to evaluate the cushion by ISO 2631-5 (a record with shocks).
    pub spine_dose: bool,
    /// How the cushion and floor are weighted: time domain (streaming, the default where the
    /// filter is within 0.5 % of |Wk| at the rate) or frequency domain (exact; keeps the records).
    pub weighting_method: WeightingMethod,
}

/// One sample of a ride.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RideSample {
    /// Cushion (seat-contact) acceleration, m/s².
    pub cushion_m_s2: f64,
    /// Floor acceleration, m/s².
    pub floor_m_s2: f64,
    /// Suspension travel, m.
    pub travel_m: f64,
    /// The damper's command in effect (field, kV/mm, for ER).
    pub command: f64,
    /// Whether the demand saturated the damper.
    pub saturated: bool,
    /// Road elevation under the front tyre, m.
    pub road_m: f64,
    /// Head acceleration, m/s² (NaN for an occupant without a head).
    pub head_m_s2: f64,
    /// The end-stop buffers' force, N (0 where they are not modelled).
    pub end_stop_force_n: f64,
}

/// ISO 2631 quantities of the cushion.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CushionMetrics {
    /// Unweighted r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Wk-weighted r.m.s., m/s².
    pub aw_m_s2: f64,
    /// Vibration dose value, m/s^1.75.
    pub vdv_m_s175: f64,
    /// Maximum transient vibration value, m/s².
    pub mtvv_m_s2: f64,
    /// Peak over r.m.s. of the weighted signal.
    pub crest_factor: f64,
    /// How the cushion and the floor were weighted.
    pub weighting_method: WeightingMethod,
}

/// The occupant's head, for occupants that have one (ISO 2631-1 weights the seat, not the head:
/// these are unweighted).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct HeadMetrics {
    /// Unweighted r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Largest |acceleration|, m/s².
    pub peak_m_s2: f64,
    /// Head r.m.s. over the cushion's (the seat-to-head r.m.s. transmissibility).
    pub rms_over_cushion_rms: f64,
}

/// The cabin floor under the seat.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FloorMetrics {
    /// Unweighted r.m.s., m/s².
    pub rms_m_s2: f64,
    /// Wk-weighted r.m.s., m/s².
    pub aw_m_s2: f64,
}

/// Suspension travel q1 − q0.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TravelMetrics {
    /// r.m.s., m.
    pub rms_m: f64,
    /// Largest |travel|, m.
    pub max_abs_m: f64,
    /// The end stops' |travel|, m.
    pub limit_m: f64,
    /// Times |q1 − q0| went beyond the limit.
    pub end_stop_hits: usize,
    /// How hard the buffers were met, where they are modelled.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_stops: Option<EndStopMetrics>,
}

/// The command's statistics.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CommandMetrics {
    /// r.m.s. of the command in effect.
    pub rms: f64,
    /// Mean of the command in effect.
    pub mean: f64,
    /// Fraction of samples at which the demand saturated the damper.
    pub saturated_fraction: f64,
}

/// The cushion PSD against the FDP boundary drawn as a PSD.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FdpPsdCheck {
    /// Exposure, h.
    pub exposure_h: f64,
    /// How the boundary became a PSD.
    pub conversion: PsdConversion,
    /// The largest PSD-to-limit ratio over 1–80 Hz.
    pub max_ratio: f64,
    /// Where it is, Hz.
    pub freq_hz: f64,
    /// Where the boundary's values come from.
    pub source: &'static str,
}

/// ISO 2631-5:2018 of a ride over shocks: the cushion's spine dose for a daily 8 h of such
/// riding (male m_z), and whether the travel reached the end stops (counted, not modelled: the
/// shocks of a real seat hitting them are missing from the dose).
#[derive(Debug, Clone, Serialize)]
pub struct RideSpineDose {
    /// The dose of 8 h a day of this ride (male).
    #[serde(flatten)]
    pub dose: SpineDose,
    /// Whether |q1 − q0| went beyond the end stops' travel during the ride.
    pub travel_reached_end_stops: bool,
}

/// What a ride's samples add up to.
#[derive(Debug, Clone)]
pub struct RideMetricsReport {
    /// The cushion.
    pub cushion: CushionMetrics,
    /// The floor.
    pub floor: FloorMetrics,
    /// SEAT = a_w(cushion)/a_w(floor) (ISO 10326-1), 0 when the floor is still.
    pub seat_effective_amplitude_transmissibility: f64,
    /// The travel.
    pub travel: TravelMetrics,
    /// The command.
    pub command: CommandMetrics,
    /// The head, for occupants that have one.
    pub head: Option<HeadMetrics>,
    /// Sample variance of the road under the front tyre, m².
    pub road_variance_m2: f64,
    /// The cushion PSD against the FDP boundary.
    pub fdp: FdpPsdCheck,
    /// The cushion PSD.
    pub cushion_psd: Psd,
    /// Hours of this ride a day until the EU 2002/44/EC values are reached.
    pub hours_to: HoursToValues,
    /// ISO 2631-5, when asked for (rides over shocks).
    pub iso2631_5: Option<RideSpineDose>,
}

/// How the cushion and floor are weighted: as they come (time domain), or from their records at
/// the end (frequency domain, or time domain at a rate the filter cannot serve).
#[derive(Debug, Clone)]
// One per ride; a box would cost a pointer chase on every sample.
#[allow(clippy::large_enum_variant)]
enum Weighted {
    Streaming { cushion: RunningComfort, floor: RunningComfort },
    Records { cushion: Vec<f64>, floor: Vec<f64>, method: WeightingMethod },
}

/// The sink: every quantity accumulated as the samples come, in memory independent of the ride's
/// length (the cushion PSD by a streaming Welch average); only the frequency-domain weighting and
/// ISO 2631-5 (rides over shocks) keep the cushion's record.
#[derive(Debug, Clone)]
pub struct RideMetrics {
    cfg: RideMetricsConfig,
    weighted: Weighted,
    psd: WelchStream,
    spine_record: Option<Vec<f64>>,
    head_sq: f64,
    head_peak: f64,
    head_samples: usize,
    travel_sq: f64,
    travel_max: f64,
    hits: usize,
    end_stops: EndStopTally,
    beyond: bool,
    command_sq: f64,
    command_sum: f64,
    saturated: usize,
    road_sum: f64,
    road_sq: f64,
    samples: usize,
}

impl RideMetrics {
    /// A sink for a ride of `samples` samples (which sizes the PSD's segment and any record kept).
    pub fn new(cfg: RideMetricsConfig, samples: usize) -> Result<Self> {
        let fs = 1.0 / cfg.dt_s;
        let filter = match cfg.weighting_method {
            WeightingMethod::TimeDomain => time_domain_filter(Weighting::Wk, fs),
            WeightingMethod::FrequencyDomain => None,
        };
        let weighted = match filter {
            Some(f) => Weighted::Streaming {
                cushion: RunningComfort::new(Weighting::Wk, fs, Some(f.clone())),
                floor: RunningComfort::new(Weighting::Wk, fs, Some(f)),
            },
            None => Weighted::Records {
                cushion: Vec::with_capacity(samples),
                floor: Vec::with_capacity(samples),
                method: WeightingMethod::FrequencyDomain,
            },
        };
        let seg = cfg.psd_segment.min(samples.next_power_of_two() / 2).max(64);
        Ok(Self {
            cfg,
            weighted,
            psd: WelchStream::new(fs, seg)?,
            spine_record: cfg.spine_dose.then(|| Vec::with_capacity(samples)),
            head_sq: 0.0,
            head_peak: 0.0,
            head_samples: 0,
            travel_sq: 0.0,
            travel_max: 0.0,
            hits: 0,
            end_stops: EndStopTally::new(cfg.end_stop_gap_m),
            beyond: false,
            command_sq: 0.0,
            command_sum: 0.0,
            saturated: 0,
            road_sum: 0.0,
            road_sq: 0.0,
            samples: 0,
        })
    }

    /// One sample.
    #[inline]
    pub fn push(&mut self, s: &RideSample) {
        match &mut self.weighted {
            Weighted::Streaming { cushion, floor } => {
                cushion.push(s.cushion_m_s2);
                floor.push(s.floor_m_s2);
            }
            Weighted::Records { cushion, floor, .. } => {
                cushion.push(s.cushion_m_s2);
                floor.push(s.floor_m_s2);
            }
        }
        self.psd.push(s.cushion_m_s2);
        if let Some(r) = self.spine_record.as_mut() {
            r.push(s.cushion_m_s2);
        }
        self.samples += 1;
        self.travel_sq += s.travel_m * s.travel_m;
        self.travel_max = self.travel_max.max(s.travel_m.abs());
        self.end_stops.push(s.travel_m, s.end_stop_force_n);
        let out = s.travel_m.abs() > self.cfg.travel_limit_m;
        self.hits += (out && !self.beyond) as usize;
        self.beyond = out;
        self.command_sq += s.command * s.command;
        self.command_sum += s.command;
        self.saturated += s.saturated as usize;
        self.road_sum += s.road_m;
        self.road_sq += s.road_m * s.road_m;
        if !s.head_m_s2.is_nan() {
            self.head_sq += s.head_m_s2 * s.head_m_s2;
            self.head_peak = self.head_peak.max(s.head_m_s2.abs());
            self.head_samples += 1;
        }
    }

    /// The report over every sample pushed.
    pub fn finish(self) -> Result<RideMetricsReport> {
        let cfg = &self.cfg;
        let fs = 1.0 / cfg.dt_s;
        let nf = self.samples.max(1) as f64;
        let (c, fl) = match &self.weighted {
            Weighted::Streaming { cushion, floor } => (cushion.finish()?, floor.finish()?),
            Weighted::Records { cushion, floor, method } => (
                evaluate_by(cushion, fs, Weighting::Wk, *method)?,
                evaluate_by(floor, fs, Weighting::Wk, *method)?,
            ),
        };
        let psd = self.psd.finish()?;
        let limit = FdpLimit::new(cfg.fdp_exposure_h, Boundary::Fdp)?;
        let (mut max_ratio, mut at) = (0.0, 0.0);
        for (&f, &g) in psd.freq_hz.iter().zip(&psd.density) {
            if let Some(l) = limit.psd_limit(f, cfg.fdp_psd_conversion) {
                if g / l > max_ratio {
                    max_ratio = g / l;
                    at = f;
                }
            }
        }
        let mean_road = self.road_sum / nf;
        let iso2631_5 = if let Some(cushion) = &self.spine_record {
            let record = record_dose(cushion, fs)?;
            Some(RideSpineDose {
                dose: SpineDose::of_day(&[(record, 8.0)], Sex::Male, None)?,
                travel_reached_end_stops: self.hits > 0,
            })
        } else {
            None
        };
        Ok(RideMetricsReport {
            cushion: CushionMetrics {
                rms_m_s2: c.rms_m_s2,
                aw_m_s2: c.aw_m_s2,
                vdv_m_s175: c.vdv_m_s175,
                mtvv_m_s2: c.mtvv_m_s2,
                crest_factor: c.crest_factor,
                weighting_method: c.method,
            },
            floor: FloorMetrics { rms_m_s2: fl.rms_m_s2, aw_m_s2: fl.aw_m_s2 },
            seat_effective_amplitude_transmissibility: if fl.aw_m_s2 > 0.0 {
                c.aw_m_s2 / fl.aw_m_s2
            } else {
                0.0
            },
            travel: TravelMetrics {
                rms_m: (self.travel_sq / nf).sqrt(),
                max_abs_m: self.travel_max,
                limit_m: cfg.travel_limit_m,
                end_stop_hits: self.hits,
                end_stops: self.end_stops.metrics(),
            },
            command: CommandMetrics {
                rms: (self.command_sq / nf).sqrt(),
                mean: self.command_sum / nf,
                saturated_fraction: self.saturated as f64 / nf,
            },
            head: (self.head_samples > 0).then(|| {
                let rms = (self.head_sq / self.head_samples as f64).sqrt();
                HeadMetrics {
                    rms_m_s2: rms,
                    peak_m_s2: self.head_peak,
                    rms_over_cushion_rms: if c.rms_m_s2 > 0.0 { rms / c.rms_m_s2 } else { 0.0 },
                }
            }),
            road_variance_m2: self.road_sq / nf - mean_road * mean_road,
            fdp: FdpPsdCheck {
                exposure_h: cfg.fdp_exposure_h,
                conversion: cfg.fdp_psd_conversion,
                max_ratio,
                freq_hz: at,
                source: FDP_SOURCE,
            },
            cushion_psd: psd,
            hours_to: HoursToValues::new(c.aw_m_s2, c.vdv_m_s175, c.duration_s),
            iso2631_5,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::ControllerKind;
    use crate::ride::{self, RideConfig};
    use crate::system::System;

    #[test]
    fn a_ride_keeps_no_record_by_default_and_both_weightings_agree_within_the_filter_error() {
        let cfg = RideMetricsConfig {
            dt_s: 1e-3,
            travel_limit_m: 0.05,
            end_stop_gap_m: None,
            psd_segment: 8192,
            fdp_exposure_h: 1.0,
            fdp_psd_conversion: PsdConversion::ThirdOctave,
            spine_dose: false,
            weighting_method: WeightingMethod::TimeDomain,
        };
        let m = RideMetrics::new(cfg, 1_000_000).unwrap();
        assert!(matches!(m.weighted, Weighted::Streaming { .. }) && m.spine_record.is_none());
        let fd = RideMetrics::new(
            RideMetricsConfig { weighting_method: WeightingMethod::FrequencyDomain, ..cfg },
            10,
        )
        .unwrap();
        assert!(matches!(fd.weighted, Weighted::Records { .. }));
        // The same ride weighted both ways: within the filter's 0.5 % in gain (measured ≈ 0.1 %).
        let s = System::default();
        for road in ["asphalt", "paved"] {
            let run = |w| {
                let c = RideConfig {
                    road: road.into(),
                    duration_s: 60.0,
                    weighting_method: w,
                    ..RideConfig::default()
                };
                let (spec, road) = ride::RideRoad::plan(&s, &c, None).unwrap();
                ride::run(&s, &c, s.controller(ControllerKind::Smc).unwrap(), &spec, &road).unwrap().summary
            };
            let (td, fd) = (run(WeightingMethod::TimeDomain), run(WeightingMethod::FrequencyDomain));
            assert_eq!(td.cushion.weighting_method, WeightingMethod::TimeDomain);
            assert_eq!(fd.cushion.weighting_method, WeightingMethod::FrequencyDomain);
            for (a, b) in [
                (td.cushion.aw_m_s2, fd.cushion.aw_m_s2),
                (td.cushion.vdv_m_s175, fd.cushion.vdv_m_s175),
                (td.floor.aw_m_s2, fd.floor.aw_m_s2),
            ] {
                assert!((a / b - 1.0).abs() < 0.005, "{road}: {a} vs {b}");
            }
            assert_eq!(td.cushion.rms_m_s2, fd.cushion.rms_m_s2, "unweighted: the same sums");
        }
    }
}
