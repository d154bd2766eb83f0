//! The ride (the paper's Section 5 and Fig. 11): truck + seat + ER damper + controller over a
//! road, judged by the cushion acceleration against ISO 2631.
//!
//! The controller samples at `control.sample_rate_hz` (zero-order hold of the field); the
//! integrator steps at `sim.dt_s`. Metrics are accumulated as the ride runs; only the cushion
//! and floor accelerations are kept (for the weighting and the PSD), and decimated histories
//! when asked.

use crate::comfort::fdp::{Boundary, FdpLimit, PsdConversion, FDP_SOURCE};
use crate::comfort::{evaluate, Weighting};
use crate::control::{AnyController, ControllerKind, SemiActiveActuator};
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::linear;
use crate::road::{gaussian, MeasuredProfile, RoadSignal, RoadSpec};
use crate::scenario::Scenario;
use crate::signal::{welch_psd, Psd};
use crate::sim::{ClosedLoop, RideModel, RidePlant, RideState, RoadInput};
use nalgebra::{Complex, DVector};
use serde::{Deserialize, Serialize};

/// Scenario section `ride`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RideConfig {
    /// The road: asphalt, paved, iso8608:A..H, sine:A:λ, step:H, bump:H:L, haversine:H:L,
    /// pothole:D:L or file:PATH.
    pub road: String,
    /// Vehicle speed, m/s; 0 = the preset's speed (asphalt 20, paved 7), required for others.
    pub speed_m_s: f64,
    /// Evaluated ride time, s.
    pub duration_s: f64,
    /// Run-in before the evaluated time (the truck starts at rest), s.
    pub warmup_s: f64,
    /// Seed of random roads.
    pub seed: u64,
    /// Suspension travel |q1 − q0| at which the seat hits its end stops, m.
    pub travel_limit_m: f64,
    /// Keep every N-th step in the time histories (0 = no histories).
    pub history_decimation: usize,
    /// Welch segment of the cushion PSD, samples (power of two).
    pub psd_segment: usize,
    /// Exposure time of the withdrawn ISO 2631 FDP boundary drawn over the PSD, h.
    pub fdp_exposure_h: f64,
    /// `third-octave` (G = a²/(0.2316 f), default) or `plain` (G = a²).
    pub fdp_psd_conversion: PsdConversion,
}

impl Default for RideConfig {
    fn default() -> Self {
        Self {
            road: "asphalt".into(),
            speed_m_s: 0.0,
            duration_s: 60.0,
            warmup_s: 5.0,
            seed: 1,
            travel_limit_m: 0.05,
            history_decimation: 0,
            psd_segment: 8192,
            fdp_exposure_h: 1.0,
            fdp_psd_conversion: PsdConversion::ThirdOctave,
        }
    }
}

impl RideConfig {
    pub fn validate(&self, p: &str, road: &crate::road::RoadConfig) -> Result<()> {
        let spec: RoadSpec = self.road.parse().map_err(|e| Error::Parse(format!("{p}.road: {e}")))?;
        require_non_negative(&format!("{p}.speed_m_s"), self.speed_m_s)?;
        if self.speed_m_s == 0.0 && spec.preset_speed(road).is_none() {
            return Err(Error::invalid(
                format!("{p}.speed_m_s"),
                format!("> 0 for the road \"{}\" (only presets have a speed)", self.road),
                0,
            ));
        }
        require_positive(&format!("{p}.duration_s"), self.duration_s)?;
        require_non_negative(&format!("{p}.warmup_s"), self.warmup_s)?;
        require_positive(&format!("{p}.travel_limit_m"), self.travel_limit_m)?;
        if !self.psd_segment.is_power_of_two() || self.psd_segment < 64 {
            return Err(Error::invalid(format!("{p}.psd_segment"), "a power of two >= 64", self.psd_segment));
        }
        FdpLimit::new(self.fdp_exposure_h, Boundary::Fdp)
            .map(|_| ())
            .map_err(|e| Error::Parse(format!("{p}.fdp_exposure_h: {e}")))
    }

    /// The road and the speed to drive it at.
    pub fn road_and_speed(&self, road: &crate::road::RoadConfig) -> Result<(RoadSpec, f64)> {
        let spec: RoadSpec = self.road.parse()?;
        let v = if self.speed_m_s > 0.0 { self.speed_m_s } else { spec.preset_speed(road).unwrap_or(0.0) };
        Ok((spec, v))
    }
}

/// ISO 2631 quantities of the cushion.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CushionMetrics {
    pub rms_m_s2: f64,
    /// Wk-weighted r.m.s., m/s².
    pub aw_m_s2: f64,
    pub vdv_m_s175: f64,
    pub mtvv_m_s2: f64,
    pub crest_factor: f64,
}

/// The cabin floor under the seat.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FloorMetrics {
    pub rms_m_s2: f64,
    pub aw_m_s2: f64,
}

/// Suspension travel q1 − q0.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TravelMetrics {
    pub rms_m: f64,
    pub max_abs_m: f64,
    pub limit_m: f64,
    /// Times |q1 − q0| went beyond the limit.
    pub end_stop_hits: usize,
}

/// The applied field.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FieldMetrics {
    pub rms_kv_mm: f64,
    pub mean_kv_mm: f64,
    pub saturated_fraction: f64,
}

/// The road as driven.
#[derive(Debug, Clone, Serialize)]
pub struct RoadMetrics {
    /// The road as given (`asphalt`, `iso8608:C`, …).
    pub spec: String,
    pub speed_m_s: f64,
    /// Variance of the front profile over the evaluated time, m².
    pub sample_variance_m2: f64,
    /// σ² of the paper's Gaussian road, where it applies, m².
    pub expected_variance_m2: Option<f64>,
}

/// The cushion PSD against the FDP boundary drawn as a PSD.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FdpPsdCheck {
    pub exposure_h: f64,
    pub conversion: PsdConversion,
    /// The largest PSD-to-limit ratio over 1–80 Hz, and where.
    pub max_ratio: f64,
    pub freq_hz: f64,
    pub source: &'static str,
}

/// Summary of one ride.
#[derive(Debug, Clone, Serialize)]
pub struct RideSummary {
    pub controller: ControllerKind,
    pub driver_mass_kg: f64,
    pub duration_s: f64,
    pub seed: u64,
    pub cushion: CushionMetrics,
    pub floor: FloorMetrics,
    /// SEAT = a_w(cushion)/a_w(floor) (ISO 10326-1).
    pub seat_effective_amplitude_transmissibility: f64,
    pub travel: TravelMetrics,
    pub field: FieldMetrics,
    pub road: RoadMetrics,
    pub fdp_1h: FdpPsdCheck,
}

/// Decimated time histories.
#[derive(Debug, Clone, Default)]
pub struct RideHistory {
    pub time_s: Vec<f64>,
    pub road_front_m: Vec<f64>,
    pub floor_m: Vec<f64>,
    pub q2_m: Vec<f64>,
    pub travel_m: Vec<f64>,
    pub cushion_accel_m_s2: Vec<f64>,
    pub floor_accel_m_s2: Vec<f64>,
    pub field_kv_mm: Vec<f64>,
}

/// A ride: the summary, the cushion PSD and the histories.
#[derive(Debug, Clone)]
pub struct RideResult {
    pub summary: RideSummary,
    pub cushion_psd: Psd,
    pub history: Option<RideHistory>,
}

/// The ride's metrics accumulated sample by sample (shared by the simulated ride and the
/// hardware-in-the-loop run): only the cushion and floor accelerations are kept.
#[derive(Debug, Clone)]
pub struct RideAccumulator {
    cushion: Vec<f64>,
    floor: Vec<f64>,
    travel_limit_m: f64,
    travel_sq: f64,
    travel_max: f64,
    hits: usize,
    beyond: bool,
    field_sq: f64,
    field_sum: f64,
    saturated: usize,
    road_sum: f64,
    road_sq: f64,
}

impl RideAccumulator {
    /// For about `capacity` samples and end stops at ±`travel_limit_m`.
    pub fn new(capacity: usize, travel_limit_m: f64) -> Self {
        Self {
            cushion: Vec::with_capacity(capacity),
            floor: Vec::with_capacity(capacity),
            travel_limit_m,
            travel_sq: 0.0,
            travel_max: 0.0,
            hits: 0,
            beyond: false,
            field_sq: 0.0,
            field_sum: 0.0,
            saturated: 0,
            road_sum: 0.0,
            road_sq: 0.0,
        }
    }

    /// One sample: cushion and floor accelerations (m/s²), travel q1 − q0 (m), applied field
    /// (kV/mm), whether it saturated, and the front road elevation (m).
    #[inline]
    pub fn push(
        &mut self,
        cushion_m_s2: f64,
        floor_m_s2: f64,
        travel_m: f64,
        field_kv_mm: f64,
        saturated: bool,
        road_m: f64,
    ) {
        self.cushion.push(cushion_m_s2);
        self.floor.push(floor_m_s2);
        self.travel_sq += travel_m * travel_m;
        self.travel_max = self.travel_max.max(travel_m.abs());
        let out = travel_m.abs() > self.travel_limit_m;
        self.hits += (out && !self.beyond) as usize;
        self.beyond = out;
        self.field_sq += field_kv_mm * field_kv_mm;
        self.field_sum += field_kv_mm;
        self.saturated += saturated as usize;
        self.road_sum += road_m;
        self.road_sq += road_m * road_m;
    }

    /// The summary and the cushion PSD, for samples at step `dt_s`.
    pub fn finish(
        self,
        scenario: &Scenario,
        kind: ControllerKind,
        spec: &RoadSpec,
        speed: f64,
        dt_s: f64,
    ) -> Result<(RideSummary, Psd)> {
        let cfg = &scenario.ride;
        let fs = 1.0 / dt_s;
        let nf = self.cushion.len().max(1) as f64;
        let c = evaluate(&self.cushion, fs, Weighting::Wk)?;
        let fl = evaluate(&self.floor, fs, Weighting::Wk)?;
        let seg = cfg.psd_segment.min(self.cushion.len().next_power_of_two() / 2).max(64);
        let psd = welch_psd(&self.cushion, fs, seg)?;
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
        let summary = RideSummary {
            controller: kind,
            driver_mass_kg: scenario.seat.driver_mass_kg,
            duration_s: cfg.duration_s,
            seed: cfg.seed,
            cushion: CushionMetrics {
                rms_m_s2: c.rms_m_s2,
                aw_m_s2: c.aw_m_s2,
                vdv_m_s175: c.vdv_m_s175,
                mtvv_m_s2: c.mtvv_m_s2,
                crest_factor: c.crest_factor,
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
                limit_m: self.travel_limit_m,
                end_stop_hits: self.hits,
            },
            field: FieldMetrics {
                rms_kv_mm: (self.field_sq / nf).sqrt(),
                mean_kv_mm: self.field_sum / nf,
                saturated_fraction: self.saturated as f64 / nf,
            },
            road: RoadMetrics {
                spec: spec.to_string(),
                speed_m_s: speed,
                sample_variance_m2: self.road_sq / nf - mean_road * mean_road,
                expected_variance_m2: spec.gaussian(&scenario.road).map(|g| g.variance_m2),
            },
            fdp_1h: FdpPsdCheck {
                exposure_h: cfg.fdp_exposure_h,
                conversion: cfg.fdp_psd_conversion,
                max_ratio,
                freq_hz: at,
                source: FDP_SOURCE,
            },
        };
        Ok((summary, psd))
    }
}

/// Samples the scenario's road for the scenario's truck.
pub fn road_signal(scenario: &Scenario, profile: Option<&MeasuredProfile>) -> Result<(RoadSpec, RoadSignal)> {
    let cfg = &scenario.ride;
    let (spec, v) = cfg.road_and_speed(&scenario.road)?;
    let wheelbase = scenario.truck.a_m + scenario.truck.b_m;
    let total = cfg.warmup_s + cfg.duration_s;
    let sig = spec.sample(&scenario.road, v, wheelbase, total, scenario.sim.dt_s, cfg.seed, profile)?;
    Ok((spec, sig))
}

/// Runs a ride of `kind` on the scenario's road (`profile` for `file:` roads).
pub fn run(
    scenario: &Scenario,
    kind: ControllerKind,
    profile: Option<&MeasuredProfile>,
) -> Result<RideResult> {
    let (spec, road) = road_signal(scenario, profile)?;
    run_on(scenario, kind, &spec, &road)
}

/// Runs a ride on an already sampled road (so that several controllers share one road).
pub fn run_on(
    scenario: &Scenario,
    kind: ControllerKind,
    spec: &RoadSpec,
    road: &RoadSignal,
) -> Result<RideResult> {
    let cfg = &scenario.ride;
    let dt = scenario.sim.dt_s;
    let (_, speed) = cfg.road_and_speed(&scenario.road)?;
    let damper = scenario.damper_model();
    let plant = RidePlant { model: scenario.ride_model(), damper, road };
    let mut lp = ClosedLoop::new(
        plant,
        AnyController::build(kind, scenario)?,
        SemiActiveActuator::new(damper, scenario.control.field_lag_s),
        dt,
        scenario.control.sample_rate_hz,
    )?;
    let warm = (cfg.warmup_s / dt).round() as usize;
    let n = (cfg.duration_s / dt).round() as usize;
    let mut acc = RideAccumulator::new(n, cfg.travel_limit_m);
    let mut hist = (cfg.history_decimation > 0).then(RideHistory::default);
    let truck = scenario.truck;
    let mut s = RideState::zeros();
    for i in 0..warm + n {
        let t = i as f64 * dt;
        let (next, slope) = lp.step_with_slope(t, &s);
        if i >= warm {
            let a = *lp.actuation();
            let q0 = truck.floor_point(s.as_slice()).0;
            let travel = s[12] - q0;
            let acc_c = slope[15];
            let acc_f = truck.floor_point(slope.as_slice()).1;
            let qr = road.at(t).front_m;
            acc.push(acc_c, acc_f, travel, a.field_kv_mm, a.saturated, qr);
            if let Some(h) = hist.as_mut() {
                if (i - warm).is_multiple_of(cfg.history_decimation) {
                    h.time_s.push(t - cfg.warmup_s);
                    h.road_front_m.push(qr);
                    h.floor_m.push(q0);
                    h.q2_m.push(s[13]);
                    h.travel_m.push(travel);
                    h.cushion_accel_m_s2.push(acc_c);
                    h.floor_accel_m_s2.push(acc_f);
                    h.field_kv_mm.push(a.field_kv_mm);
                }
            }
        }
        s = next;
    }
    if s.iter().any(|v| !v.is_finite()) {
        return Err(Error::Numerical("the ride diverged (non-finite state)".into()));
    }
    let (summary, psd) = acc.finish(scenario, kind, spec, speed, dt)?;
    Ok(RideResult { summary, cushion_psd: psd, history: hist })
}

/// The passive (field-off, linear) seat's cushion-acceleration r.m.s. predicted in the frequency
/// domain for the paper's Gaussian roads: ∫|H(f)|²·G_road(f) df, H the transfer from the front
/// road input (the rear delayed) to q̈2. `None` for other roads.
pub fn passive_cushion_rms_prediction(scenario: &Scenario) -> Result<Option<f64>> {
    let (spec, v) = scenario.ride.road_and_speed(&scenario.road)?;
    let Some(g) = spec.gaussian(&scenario.road) else { return Ok(None) };
    let model: RideModel = scenario.ride_model();
    let a = model.state_matrix();
    let input = |front: f64, rear: f64| {
        model.derivative(&RideState::zeros(), RoadInput { front_m: front, rear_m: rear }, 0.0)
    };
    let (bf, br) = (input(1.0, 0.0), input(0.0, 1.0));
    let delay = (scenario.truck.a_m + scenario.truck.b_m) / v;
    let independent = scenario.road.rear == crate::road::RearInput::Independent;
    let fmax = 0.5 / scenario.sim.dt_s;
    let n = 20_000;
    let mut ms = 0.0;
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=n {
        let f = 1e-3 * (fmax / 1e-3f64).powf(i as f64 / n as f64);
        let w = 2.0 * std::f64::consts::PI * f;
        let s = Complex::new(0.0, w);
        let solve = |b: &RideState| -> Result<Complex<f64>> {
            let bc = DVector::from_iterator(16, b.iter().map(|&x| Complex::new(x, 0.0)));
            let x = linear::response(&a, &bc, s)?;
            // q̈2 = row 15 of A·x + b.
            Ok((0..16).map(|j| x[j] * a[(15, j)]).sum::<Complex<f64>>() + b[15])
        };
        let (hf, hr) = (solve(&bf)?, solve(&br)?);
        let gr = gaussian::psd(g.roughness_1_m, g.variance_m2, v, f);
        let h2 = if independent {
            hf.norm_sqr() + hr.norm_sqr()
        } else {
            (hf + hr * Complex::from_polar(1.0, -w * delay)).norm_sqr()
        };
        let y = h2 * gr;
        if let Some((f0, y0)) = prev {
            ms += 0.5 * (y + y0) * (f - f0);
        }
        prev = Some((f, y));
    }
    Ok(Some(ms.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(road: &str) -> Scenario {
        let mut s = Scenario::default();
        s.ride.road = road.into();
        s.ride.duration_s = 20.0;
        s
    }

    #[test]
    fn passive_cushion_rms_matches_the_frequency_domain_prediction() {
        // Mean square over 4 seeds × 400 s: the estimate scatters by ≈ 1 % (one seed: ≈ 2 %).
        for road in ["asphalt", "paved"] {
            let mut s = short(road);
            s.ride.duration_s = 400.0;
            let mut ms = 0.0;
            for seed in 1..=4 {
                s.ride.seed = seed;
                ms += run(&s, ControllerKind::Passive, None).unwrap().summary.cushion.rms_m_s2.powi(2) / 4.0;
            }
            let predicted = passive_cushion_rms_prediction(&s).unwrap().unwrap();
            let sim = ms.sqrt();
            assert!((sim / predicted - 1.0).abs() < 0.03, "{road}: {sim} vs {predicted}");
        }
    }

    #[test]
    fn the_same_seed_gives_identical_results_and_another_seed_does_not() {
        let s = short("asphalt");
        let a = run(&s, ControllerKind::Smc, None).unwrap().summary;
        let b = run(&s, ControllerKind::Smc, None).unwrap().summary;
        assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
        let mut s2 = s.clone();
        s2.ride.seed = 2;
        let c = run(&s2, ControllerKind::Smc, None).unwrap().summary;
        assert_ne!(a.cushion.rms_m_s2, c.cushion.rms_m_s2);
    }

    #[test]
    fn a_bump_response_is_causal_and_decays() {
        let mut s = short("bump:0.05:0.5");
        s.ride.speed_m_s = 10.0;
        s.ride.warmup_s = 0.0;
        s.ride.duration_s = 15.0;
        s.ride.history_decimation = 1;
        let r = run(&s, ControllerKind::Passive, None).unwrap();
        let h = r.history.unwrap();
        // The bump starts at 5 m: t = 0.5 s at 10 m/s. Nothing moves before.
        for (i, &t) in h.time_s.iter().enumerate() {
            if t < 0.5 {
                assert_eq!(h.cushion_accel_m_s2[i], 0.0, "t = {t}");
            }
        }
        let peak = h.cushion_accel_m_s2.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let tail = h
            .cushion_accel_m_s2
            .iter()
            .zip(&h.time_s)
            .filter(|(_, &t)| t > 12.0)
            .fold(0.0f64, |m, (v, _)| m.max(v.abs()));
        assert!(peak > 0.1 && tail < 1e-3 * peak, "peak {peak}, tail {tail}");
    }

    #[test]
    fn road_variance_is_reported() {
        let mut s = short("paved");
        s.ride.duration_s = 200.0;
        let r = run(&s, ControllerKind::Passive, None).unwrap().summary;
        let v = r.road.sample_variance_m2 / 300e-6;
        // Correlation time 1/(αV) = 0.32 s: 200 s gives ±7 % at 3 standard errors.
        assert!((v - 1.0).abs() < 0.15, "{v}");
        assert_eq!(r.road.speed_m_s, 7.0);
    }
}
