//! The ride (the paper's Section 5 and Fig. 11): the seat block on the truck over a road, judged
//! by the cushion acceleration against ISO 2631.
//!
//! The controller samples at `control.sample_rate_hz` (zero-order hold of the command); the
//! integrator steps at `sim.dt_s`. Metrics are accumulated as the ride runs by the comfort
//! sink; only the cushion and floor accelerations are kept (for the weighting and the PSD), and
//! decimated histories when asked.

use crate::comfort::fdp::{Boundary, FdpLimit, PsdConversion};
use crate::comfort::WeightingMethod;
use crate::comfort::{
    CushionMetrics, FdpPsdCheck, FloorMetrics, HeadMetrics, HoursToValues, RideMetrics, RideMetricsConfig,
    RideMetricsReport, RideSample, RideSpineDose, TravelMetrics,
};
use crate::control::{Controller, ControllerKind};
use crate::cosim::SeatBlock;
use crate::damper::{Damper, LinearDamper};
use crate::error::{require_non_negative, require_positive, Error, Result};
use crate::linear;
use crate::occupant::Occupant;
use crate::road::{
    gaussian, GaussianStream, MeasuredProfile, RearInput, RoadConfig, RoadInput, RoadProfile, RoadSignal,
    RoadSpec, StreamingRoad,
};
use crate::seat::Seat;
use crate::signal::Psd;
use crate::signals::Signal;
use crate::sim::{run_beside, MountedStateOf, SeatOn, StateVector, TruckOnRoad};
use crate::system::System;
use nalgebra::Complex;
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
    /// How a_w, MTVV and VDV weight the cushion and floor: `time-domain` (the Wk filter as the
    /// ride runs, within 0.5 % of |Wk| up to 80 Hz at 1 kHz; default) or `frequency-domain`
    /// (exact magnitude and phase from the whole record, which is then kept).
    pub weighting_method: WeightingMethod,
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
            weighting_method: WeightingMethod::TimeDomain,
        }
    }
}

impl RideConfig {
    /// Checks the section; `p` is its scenario name (`ride`), `road` the road presets.
    pub fn validate(&self, p: &str, road: &RoadConfig) -> Result<()> {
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
        crate::budget::count(
            &format!("{p}.psd_segment"),
            self.psd_segment as u64,
            crate::budget::MAX_SAMPLES,
        )?;
        FdpLimit::new(self.fdp_exposure_h, Boundary::Fdp)
            .map(|_| ())
            .map_err(|e| Error::Parse(format!("{p}.fdp_exposure_h: {e}")))
    }

    /// The run-in's and the evaluated time's numbers of steps at `dt_s`.
    pub fn steps(&self, dt_s: f64) -> (usize, usize) {
        ((self.warmup_s / dt_s).round() as usize, (self.duration_s / dt_s).round() as usize)
    }

    /// The road and the speed to drive it at.
    pub fn road_and_speed(&self, road: &RoadConfig) -> Result<(RoadSpec, f64)> {
        let spec: RoadSpec = self.road.parse()?;
        let v = if self.speed_m_s > 0.0 { self.speed_m_s } else { spec.preset_speed(road).unwrap_or(0.0) };
        Ok((spec, v))
    }
}

/// The damper command's statistics, named after the damper's command signal: in a summary
/// `"field": {"rms_kv_mm", "mean_kv_mm", "saturated_fraction"}` for the ER damper,
/// `"coil_voltage": {"rms_v", "mean_v", …}` for an MR damper.
#[derive(Debug, Clone, Copy)]
pub struct CommandMetrics {
    /// The damper's command signal.
    pub signal: &'static Signal,
    /// r.m.s. of the applied command, in its unit.
    pub rms: f64,
    /// Mean of the applied command, in its unit.
    pub mean: f64,
    /// Fraction of samples at which the demand saturated the command.
    pub saturated_fraction: f64,
}

impl Serialize for CommandMetrics {
    /// One entry, `{quantity: {rms_unit, mean_unit, saturated_fraction}}`, flattened into the
    /// summary.
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let (quantity, unit) = self.signal.quantity_and_unit();
        let inner: std::collections::BTreeMap<String, f64> = [
            (format!("rms_{unit}"), self.rms),
            (format!("mean_{unit}"), self.mean),
            ("saturated_fraction".to_string(), self.saturated_fraction),
        ]
        .into();
        let mut m = s.serialize_map(Some(1))?;
        m.serialize_entry(quantity, &inner)?;
        m.end()
    }
}

/// The road as driven.
#[derive(Debug, Clone, Serialize)]
pub struct RoadMetrics {
    /// The road as given (`asphalt`, `iso8608:C`, …).
    pub spec: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Variance of the front profile over the evaluated time, m².
    pub sample_variance_m2: f64,
    /// σ² of the paper's Gaussian road, where it applies, m².
    pub expected_variance_m2: Option<f64>,
}

/// Summary of one ride.
#[derive(Debug, Clone, Serialize)]
pub struct RideSummary {
    /// The controller's name.
    pub controller: String,
    /// The occupant's mass, kg.
    pub driver_mass_kg: f64,
    /// Evaluated time, s.
    pub duration_s: f64,
    /// Seed of the road.
    pub seed: u64,
    /// The cushion.
    pub cushion: CushionMetrics,
    /// The cabin floor under the seat.
    pub floor: FloorMetrics,
    /// SEAT = a_w(cushion)/a_w(floor) (ISO 10326-1).
    pub seat_effective_amplitude_transmissibility: f64,
    /// The suspension travel.
    pub travel: TravelMetrics,
    /// The applied command (`field` for the ER damper, `coil_voltage` for MR).
    #[serde(flatten)]
    pub command: CommandMetrics,
    /// The occupant's head, for occupants that have one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub head: Option<HeadMetrics>,
    /// The road.
    pub road: RoadMetrics,
    /// The cushion PSD against the FDP boundary.
    pub fdp_1h: FdpPsdCheck,
    /// Hours a day of this ride until the EU 2002/44/EC action and limit values are reached.
    pub hours_to: HoursToValues,
    /// ISO 2631-5 of the cushion, on roads with shocks (`step:`, `bump:`, `haversine:`, `pothole:`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iso2631_5: Option<RideSpineDose>,
}

/// Decimated time histories (columns named by [`signals`](crate::signals)).
#[derive(Debug, Clone, Default)]
pub struct RideHistory {
    /// s, from the end of the run-in.
    pub time_s: Vec<f64>,
    /// m.
    pub road_front_m: Vec<f64>,
    /// m.
    pub floor_m: Vec<f64>,
    /// m.
    pub q2_m: Vec<f64>,
    /// m.
    pub travel_m: Vec<f64>,
    /// m/s².
    pub cushion_accel_m_s2: Vec<f64>,
    /// m/s².
    pub floor_accel_m_s2: Vec<f64>,
    /// The damper's command, in its unit.
    pub command: Vec<f64>,
    /// The name of the damper's command signal (`field_kv_mm` for ER).
    pub command_signal: &'static str,
}

impl RideHistory {
    /// Empty histories of the command `command_signal` with room for `rows` rows each, so that
    /// the ride loop never grows them.
    pub fn with_capacity(command_signal: &'static str, rows: usize) -> Self {
        let col = || Vec::with_capacity(rows);
        Self {
            time_s: col(),
            road_front_m: col(),
            floor_m: col(),
            q2_m: col(),
            travel_m: col(),
            cushion_accel_m_s2: col(),
            floor_accel_m_s2: col(),
            command: col(),
            command_signal,
        }
    }

    /// The columns under their signal names ([`signals`](crate::signals)), in CSV order.
    pub fn columns(&self) -> [(&'static str, &[f64]); 8] {
        use crate::signals as sig;
        [
            (sig::TIME_S.name, &self.time_s),
            (sig::ROAD_FRONT_M.name, &self.road_front_m),
            (sig::FLOOR_M.name, &self.floor_m),
            (sig::Q2_M.name, &self.q2_m),
            (sig::TRAVEL_M.name, &self.travel_m),
            (sig::CUSHION_ACCEL_M_S2.name, &self.cushion_accel_m_s2),
            (sig::FLOOR_ACCEL_M_S2.name, &self.floor_accel_m_s2),
            (self.command_signal, &self.command),
        ]
    }
}

/// A ride: the summary, the cushion PSD and the histories.
#[derive(Debug, Clone)]
pub struct RideResult {
    /// The summary.
    pub summary: RideSummary,
    /// The cushion acceleration's PSD, (m/s²)²/Hz.
    pub cushion_psd: Psd,
    /// Decimated histories, when asked.
    pub history: Option<RideHistory>,
}

/// The comfort sink's settings for a ride at step `dt_s`.
pub fn metrics_config(cfg: &RideConfig, dt_s: f64) -> RideMetricsConfig {
    RideMetricsConfig {
        dt_s,
        travel_limit_m: cfg.travel_limit_m,
        psd_segment: cfg.psd_segment,
        fdp_exposure_h: cfg.fdp_exposure_h,
        fdp_psd_conversion: cfg.fdp_psd_conversion,
        spine_dose: cfg.road.parse::<RoadSpec>().is_ok_and(|r| r.is_shock()),
        weighting_method: cfg.weighting_method,
    }
}

/// The summary of a ride from the comfort sink's report; `command` is the damper's command
/// signal.
#[allow(clippy::too_many_arguments)]
pub fn summarize(
    controller: &str,
    driver_mass_kg: f64,
    cfg: &RideConfig,
    roads: &RoadConfig,
    spec: &RoadSpec,
    speed_m_s: f64,
    command: &'static Signal,
    m: &RideMetricsReport,
) -> RideSummary {
    RideSummary {
        controller: controller.to_string(),
        driver_mass_kg,
        duration_s: cfg.duration_s,
        seed: cfg.seed,
        cushion: m.cushion,
        floor: m.floor,
        seat_effective_amplitude_transmissibility: m.seat_effective_amplitude_transmissibility,
        travel: m.travel,
        command: CommandMetrics {
            signal: command,
            rms: m.command.rms,
            mean: m.command.mean,
            saturated_fraction: m.command.saturated_fraction,
        },
        head: m.head,
        road: RoadMetrics {
            spec: spec.to_string(),
            speed_m_s,
            sample_variance_m2: m.road_variance_m2,
            expected_variance_m2: spec.gaussian(roads).map(|g| g.variance_m2),
        },
        fdp_1h: m.fdp,
        hours_to: m.hours_to,
        iso2631_5: m.iso2631_5,
    }
}

/// The road of `cfg`, its speed, the truck's wheelbase and the ride's whole time (run-in
/// included), within the step budget.
fn road_plan(system: &System, cfg: &RideConfig) -> Result<(RoadSpec, f64, f64, f64)> {
    let (spec, v) = cfg.road_and_speed(&system.roads)?;
    let wheelbase = system.truck.config.a_m + system.truck.config.b_m;
    let total = cfg.warmup_s + cfg.duration_s;
    crate::budget::steps("ride.warmup_s + ride.duration_s", total, "sim.dt_s", system.dt_s)?;
    Ok((spec, v, wheelbase, total))
}

/// Samples the road of `cfg` for the system's truck (`profile` for `file:` roads).
pub fn road_signal(
    system: &System,
    cfg: &RideConfig,
    profile: Option<&MeasuredProfile>,
) -> Result<(RoadSpec, RoadSignal)> {
    let (spec, v, wheelbase, total) = road_plan(system, cfg)?;
    let sig = spec.sample(&system.roads, v, wheelbase, total, system.dt_s, cfg.seed, profile)?;
    Ok((spec, sig))
}

/// The state of a seat with occupant `O` on the truck on a sampled road.
type TruckSeatState<'a, O> = MountedStateOf<TruckOnRoad<&'a RoadSignal>, O>;

/// The road of one ride: the paper's Gaussian roads generated as the ride runs (memory of the
/// wheelbase's delay, whatever the ride's length), any other sampled whole. Several rides on one
/// `RideRoad` see the same road.
#[derive(Debug, Clone)]
pub enum RideRoad {
    /// Generated as the ride runs.
    Streamed(GaussianStream),
    /// Sampled whole.
    Sampled(RoadSignal),
}

impl RideRoad {
    /// The road as one ride reads it, from its start (a streamed road generates afresh).
    pub fn start(&self) -> StartedRoad<'_> {
        match self {
            RideRoad::Streamed(g) => StartedRoad::Streamed(Box::new(g.start())),
            RideRoad::Sampled(r) => StartedRoad::Sampled(r),
        }
    }
}

/// A [`RideRoad`] being read by one ride.
#[derive(Debug)]
pub enum StartedRoad<'a> {
    /// Generated as it is read.
    Streamed(Box<StreamingRoad>),
    /// Sampled whole.
    Sampled(&'a RoadSignal),
}

impl RoadProfile for StartedRoad<'_> {
    #[inline(always)]
    fn at(&self, t: f64) -> RoadInput {
        match self {
            StartedRoad::Streamed(r) => r.at(t),
            StartedRoad::Sampled(r) => r.at(t),
        }
    }
}

/// The road of `cfg` for the system's truck, streamed where it can be (`profile` for `file:`).
pub fn ride_road(
    system: &System,
    cfg: &RideConfig,
    profile: Option<&MeasuredProfile>,
) -> Result<(RoadSpec, RideRoad)> {
    let (spec, v, wheelbase, total) = road_plan(system, cfg)?;
    let (roads, dt) = (&system.roads, system.dt_s);
    let road = match spec.stream(roads, v, wheelbase, total, dt, cfg.seed)? {
        Some(g) => RideRoad::Streamed(g),
        None => RideRoad::Sampled(spec.sample(roads, v, wheelbase, total, dt, cfg.seed, profile)?),
    };
    Ok((spec, road))
}

/// Runs a ride of the built-in controller `kind` on the road of `cfg` (`profile` for `file:`
/// roads).
pub fn run(
    system: &System,
    cfg: &RideConfig,
    kind: ControllerKind,
    profile: Option<&MeasuredProfile>,
) -> Result<RideResult> {
    let (spec, road) = ride_road(system, cfg, profile)?;
    run_on_road(system, cfg, system.controller(kind)?, &spec, &road)
}

/// Runs a ride of any controller on a road made by [`ride_road`].
pub fn run_on_road<C: Controller>(
    system: &System,
    cfg: &RideConfig,
    controller: C,
    spec: &RoadSpec,
    road: &RideRoad,
) -> Result<RideResult> {
    match road {
        RideRoad::Streamed(g) => {
            crate::with_seat!(system, |seat| run_seat(seat, system, cfg, controller, spec, g.start()))
        }
        RideRoad::Sampled(r) => {
            crate::with_seat!(system, |seat| run_seat(seat, system, cfg, controller, spec, r))
        }
    }
}

/// Runs a ride of the built-in controller `kind` on an already sampled road (so that several
/// controllers share one road).
pub fn run_on(
    system: &System,
    cfg: &RideConfig,
    kind: ControllerKind,
    spec: &RoadSpec,
    road: &RoadSignal,
) -> Result<RideResult> {
    let controller = system.controller(kind)?;
    crate::with_seat!(system, |seat| run_seat(seat, system, cfg, controller, spec, road))
}

/// Runs a ride of any controller on the road of `cfg`.
pub fn run_with<C: Controller>(
    system: &System,
    cfg: &RideConfig,
    controller: C,
    profile: Option<&MeasuredProfile>,
) -> Result<RideResult> {
    let (spec, road) = ride_road(system, cfg, profile)?;
    run_on_road(system, cfg, controller, &spec, &road)
}

/// The ride of any seat under any controller on the system's truck: the seat block on the truck,
/// every step's outputs into the comfort sink.
pub fn run_seat<D: Damper, O: Occupant, C: Controller, R: RoadProfile>(
    seat: Seat<D, O>,
    system: &System,
    cfg: &RideConfig,
    controller: C,
    spec: &RoadSpec,
    road: R,
) -> Result<RideResult> {
    let dt = system.dt_s;
    let (_, speed) = cfg.road_and_speed(&system.roads)?;
    let (mass, command) = (seat.occupant.mass_kg(), seat.damper.command_signal());
    let base = TruckOnRoad { truck: system.truck, road };
    let mut block = SeatBlock::new(seat, base, controller, dt, system.control.sample_rate_hz)?;
    let (warm, n) = cfg.steps(dt);
    let mut metrics = RideMetrics::new(metrics_config(cfg, dt), n)?;
    let mut hist = (cfg.history_decimation > 0)
        .then(|| RideHistory::with_capacity(command.name, n.div_ceil(cfg.history_decimation)));
    if metrics_beside(warm + n) {
        run_beside(
            |s| metrics.push(s),
            |feed| ride_steps(&mut block, cfg, warm, n, &mut hist, |s| feed.push(s)),
        );
    } else {
        ride_steps(&mut block, cfg, warm, n, &mut hist, |s| metrics.push(&s));
    }
    if !block.lp.is_finite() {
        return Err(diverged());
    }
    let report = metrics.finish()?;
    let summary =
        summarize(block.lp.controller.name(), mass, cfg, &system.roads, spec, speed, command, &report);
    Ok(RideResult { summary, cushion_psd: report.cushion_psd, history: hist })
}

/// Steps of a ride from which a ride run on its own (not as one task of a pool, whose other
/// rides keep the cores busy) accumulates its metrics on a second core.
const METRICS_BESIDE_MIN_STEPS: usize = 1 << 16;

/// Whether a ride of `steps` steps accumulates its metrics beside the stepping: long and on its
/// own. The numbers are the same either way (on one core the two threads take turns).
fn metrics_beside(steps: usize) -> bool {
    steps >= METRICS_BESIDE_MIN_STEPS && rayon::current_thread_index().is_none()
}

/// Steps the block through the run-in and `n` steps more, each later step's sample into `sink`
/// and every `history_decimation`-th into `hist`.
#[inline(always)]
fn ride_steps<R: RoadProfile, D: Damper, O: Occupant, C: Controller>(
    block: &mut SeatBlock<TruckOnRoad<R>, D, O, C>,
    cfg: &RideConfig,
    warm: usize,
    n: usize,
    hist: &mut Option<RideHistory>,
    mut sink: impl FnMut(RideSample),
) {
    for i in 0..warm + n {
        let start = block.advance();
        if i < warm {
            continue;
        }
        let o = block.outputs_at(&start);
        let road_m = start.input.front_m;
        sink(RideSample {
            cushion_m_s2: o.cushion_accel_m_s2,
            floor_m_s2: o.floor_accel_m_s2,
            travel_m: o.travel_m,
            command: o.command,
            saturated: o.saturated,
            road_m,
            head_m_s2: o.head_accel_m_s2,
        });
        if let Some(h) = hist.as_mut() {
            if (i - warm).is_multiple_of(cfg.history_decimation) {
                h.time_s.push(o.time_s - cfg.warmup_s);
                h.road_front_m.push(road_m);
                h.floor_m.push(o.floor_m);
                h.q2_m.push(o.q2_m);
                h.travel_m.push(o.travel_m);
                h.cushion_accel_m_s2.push(o.cushion_accel_m_s2);
                h.floor_accel_m_s2.push(o.floor_accel_m_s2);
                h.command.push(o.command);
            }
        }
    }
}

/// The error of a ride whose state went non-finite.
pub(crate) fn diverged() -> Error {
    Error::Numerical("the ride diverged (non-finite state)".into())
}

/// The passive (field-off, linear) seat's cushion-acceleration r.m.s. predicted in the frequency
/// domain for the paper's Gaussian roads: ∫|H(f)|²·G_road(f) df, H the transfer from the front
/// road input (the rear delayed) to q̈2. `None` for other roads.
pub fn passive_cushion_rms_prediction(system: &System, cfg: &RideConfig) -> Result<Option<f64>> {
    let (spec, v) = cfg.road_and_speed(&system.roads)?;
    let Some(g) = spec.gaussian(&system.roads) else { return Ok(None) };
    let still = RoadSignal::new(0.0, 1.0, Vec::new(), None, 0.0);
    crate::with_seat!(system, |seat| {
        let plant =
            SeatOn { base: TruckOnRoad { truck: system.truck, road: &still }, seat: seat.linearised() };
        predict_cushion_rms(system, &plant, g, v).map(Some)
    })
}

/// The prediction of [`passive_cushion_rms_prediction`] on the linear `plant`.
fn predict_cushion_rms<O: Occupant + Clone>(
    system: &System,
    plant: &SeatOn<TruckOnRoad<&RoadSignal>, LinearDamper, O>,
    g: crate::road::GaussianRoad,
    v: f64,
) -> Result<f64> {
    let a = plant.state_matrix(&RoadInput::default());
    let bf = plant.input_column(&RoadInput { front_m: 1.0, rear_m: 0.0 });
    let br = plant.input_column(&RoadInput { front_m: 0.0, rear_m: 1.0 });
    // The cushion acceleration is linear in (s, road): its row from the state and the derivative
    // of each unit state, and its feed-through from the derivative of each unit road input.
    let n = a.nrows();
    let cushion = |s: &[f64], ds: &[f64]| {
        let (s, ds): (TruckSeatState<'_, O>, TruckSeatState<'_, O>) =
            (StateVector::read_from(s), StateVector::read_from(ds));
        plant.seat.cushion_accel(&s.seat, &ds.seat)
    };
    let unit = |j: usize| (0..n).map(|i| if i == j { 1.0 } else { 0.0 }).collect::<Vec<f64>>();
    let zero = vec![0.0; n];
    let c_row: Vec<f64> = (0..n).map(|j| cushion(&unit(j), a.column(j).as_slice())).collect();
    let (df, dr) = (cushion(&zero, &bf), cushion(&zero, &br));
    let reduced = linear::HessenbergResponse::new(&a);
    let (c_red, bf_red, br_red) =
        (reduced.reduce_output(&c_row), reduced.reduce_input(&bf), reduced.reduce_input(&br));
    let delay = (system.truck.config.a_m + system.truck.config.b_m) / v;
    let independent = system.roads.rear == RearInput::Independent;
    let fmax = 0.5 / system.dt_s;
    let points = 20_000;
    let mut ms = 0.0;
    let mut prev: Option<(f64, f64)> = None;
    let mut work = Vec::new();
    for i in 0..=points {
        let f = 1e-3 * (fmax / 1e-3f64).powf(i as f64 / points as f64);
        let w = 2.0 * std::f64::consts::PI * f;
        let s = Complex::new(0.0, w);
        let hf = reduced.transfer(s, &c_red, &bf_red, &mut work)? + df;
        let hr = reduced.transfer(s, &c_red, &br_red, &mut work)? + dr;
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
    Ok(ms.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(road: &str) -> RideConfig {
        RideConfig { road: road.into(), duration_s: 20.0, ..Default::default() }
    }

    #[test]
    fn passive_cushion_rms_matches_the_frequency_domain_prediction() {
        // Mean square over 4 seeds × 400 s: the estimate scatters by ≈ 1 % (one seed: ≈ 2 %).
        let sys = System::default();
        for road in ["asphalt", "paved"] {
            let mut s = short(road);
            s.duration_s = 400.0;
            let mut ms = 0.0;
            for seed in 1..=4 {
                s.seed = seed;
                ms += run(&sys, &s, ControllerKind::Passive, None).unwrap().summary.cushion.rms_m_s2.powi(2)
                    / 4.0;
            }
            let predicted = passive_cushion_rms_prediction(&sys, &s).unwrap().unwrap();
            let sim = ms.sqrt();
            assert!((sim / predicted - 1.0).abs() < 0.03, "{road}: {sim} vs {predicted}");
        }
    }

    #[test]
    fn metrics_beside_the_stepping_give_the_serial_loops_numbers() {
        // Outside a pool a long ride accumulates its metrics on a second thread; inside one it
        // runs serially. Both must give the same bytes, history included.
        let sys = System::default();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        for (road, kind, speed_m_s) in
            [("asphalt", ControllerKind::Smc, 0.0), ("iso8608:C", ControllerKind::Skyhook, 15.0)]
        {
            let cfg = RideConfig { duration_s: 70.0, history_decimation: 7, speed_m_s, ..short(road) };
            let (warm, n) = cfg.steps(sys.dt_s);
            assert!(metrics_beside(warm + n));
            let beside = run(&sys, &cfg, kind, None).unwrap();
            let serial = pool.install(|| run(&sys, &cfg, kind, None)).unwrap();
            let json = |r: &RideResult| serde_json::to_string(&r.summary).unwrap();
            assert_eq!(json(&beside), json(&serial), "{road}");
            let (a, b) = (beside.history.unwrap(), serial.history.unwrap());
            assert_eq!(
                (a.time_s, a.cushion_accel_m_s2, a.command),
                (b.time_s, b.cushion_accel_m_s2, b.command)
            );
            assert_eq!(beside.cushion_psd.density, serial.cushion_psd.density, "{road}");
        }
    }

    #[test]
    fn the_same_seed_gives_identical_results_and_another_seed_does_not() {
        let (sys, s) = (System::default(), short("asphalt"));
        let a = run(&sys, &s, ControllerKind::Smc, None).unwrap().summary;
        let b = run(&sys, &s, ControllerKind::Smc, None).unwrap().summary;
        assert_eq!(serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
        let mut s2 = s.clone();
        s2.seed = 2;
        let c = run(&sys, &s2, ControllerKind::Smc, None).unwrap().summary;
        assert_ne!(a.cushion.rms_m_s2, c.cushion.rms_m_s2);
    }

    #[test]
    fn a_bump_response_is_causal_and_decays() {
        let mut s = short("bump:0.05:0.5");
        s.speed_m_s = 10.0;
        s.warmup_s = 0.0;
        s.duration_s = 15.0;
        s.history_decimation = 1;
        let r = run(&System::default(), &s, ControllerKind::Passive, None).unwrap();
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
    fn a_rides_histories_are_reserved_whole_before_it_runs() {
        // 15 s at 1 ms without run-in: 15 000 steps; every 7th kept is steps 0, 7, …, 14 994, i.e.
        // 2 143 rows. Growing a Vec by doubling would leave its capacity above its length.
        for (decimation, rows) in [(1, 15_000), (7, 2_143)] {
            let cfg = RideConfig {
                warmup_s: 0.0,
                duration_s: 15.0,
                history_decimation: decimation,
                ..short("asphalt")
            };
            let h = run(&System::default(), &cfg, ControllerKind::Passive, None).unwrap().history.unwrap();
            let columns = [
                &h.time_s,
                &h.road_front_m,
                &h.floor_m,
                &h.q2_m,
                &h.travel_m,
                &h.cushion_accel_m_s2,
                &h.floor_accel_m_s2,
                &h.command,
            ];
            for (i, col) in columns.into_iter().enumerate() {
                assert_eq!((col.len(), col.capacity()), (rows, rows), "decimation {decimation}, column {i}");
            }
        }
    }

    #[test]
    fn road_variance_is_reported() {
        let mut s = short("paved");
        s.duration_s = 200.0;
        let r = run(&System::default(), &s, ControllerKind::Passive, None).unwrap().summary;
        let v = r.road.sample_variance_m2 / 300e-6;
        // Correlation time 1/(αV) = 0.32 s: 200 s gives ±7 % at 3 standard errors.
        assert!((v - 1.0).abs() < 0.15, "{v}");
        assert_eq!(r.road.speed_m_s, 7.0);
    }
}
