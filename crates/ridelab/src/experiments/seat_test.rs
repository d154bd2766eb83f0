//! The laboratory tests of a suspension seat by the standards (EN ISO 7096:2000, EN 13490:2001,
//! BS ISO 5007:2003): SEAT on the platform with a class's test input (ISO 10326-1), for a light
//! and a heavy test person and three runs each, and the damping test at resonance (ISO 7096 5.5,
//! with the control operating for a semi-active seat, 5.5.3) with an inert mass.

use crate::comfort::spine::record_dose;
use crate::comfort::{evaluate, Weighting};
use crate::comfort::{EndStopMetrics, EndStopTally};
use crate::control::{Controller, ControllerKind};
use crate::cosim::SeatBlock;
use crate::damper::Damper;
use crate::error::{Error, Result};
use crate::experiments::rig::{run_rig, RigTiming};
use crate::experiments::transmissibility::curve_with;
use crate::occupant::Occupant;
use crate::scenario::sections::{SeatTestConfig, TransmissibilityConfig};
use crate::seat::Seat;
use crate::sim::{PlatformInput, Prescribed, SampledPlatform};
use crate::system::System;
use crate::test_input::{integrate_log, SpectralClass, TestSignal};
use serde::Serialize;

/// How the tests of one invocation run: the section, the first run's seed and the seat's end
/// stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatTestPlan {
    /// The `seat_test` section.
    pub cfg: SeatTestConfig,
    /// Seed of the first run; the others take the next ones.
    pub seed: u64,
    /// |q1 − q0| at the end stops, m (`ride.travel_limit_m`).
    pub travel_limit_m: f64,
}

impl SeatTestPlan {
    /// The runs' signals are kept together: their samples within [`crate::budget::MAX_SAMPLES`].
    fn check_samples(&self, dt_s: f64) -> Result<()> {
        let n = crate::budget::steps("seat_test.duration_s", self.cfg.duration_s, "sim.dt_s", dt_s)?;
        crate::budget::count(
            "seat_test.runs × seat_test.duration_s / sim.dt_s (samples kept)",
            (self.cfg.runs * n) as u64,
            crate::budget::MAX_SAMPLES,
        )
        .map(|_| ())
    }
}

/// One seat's SEAT runs for one test person.
#[derive(Debug, Clone, Serialize)]
pub struct SeatRuns {
    /// SEAT = a_w(cushion)/a_w(platform), Wk, of each run.
    pub runs: Vec<f64>,
    /// Their mean.
    pub seat_value: f64,
    /// Whether every run is within `run_tolerance` of the mean.
    pub runs_within_tolerance: bool,
    /// The cushion's VDV (Wk), the mean of the runs, m/s^1.75.
    pub vdv_m_s175: f64,
    /// The cushion's ISO 2631-5 D_z (the spine's response to its record), the mean of the
    /// runs, m/s².
    pub dz_m_s2: f64,
    /// The largest |q1 − q0| over the runs, m.
    pub max_travel_m: f64,
    /// Times |q1 − q0| went beyond `ride.travel_limit_m`, over the runs, as a ride counts them.
    pub end_stop_hits: usize,
    /// How hard the runs met the end-stop buffers (the worst run), where they are modelled.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_stops: Option<EndStopMetrics>,
}

/// SEAT of one test person.
#[derive(Debug, Clone, Serialize)]
pub struct MassResult {
    /// The test person's mass, kg.
    pub driver_mass_kg: f64,
    /// The chosen controller's runs.
    #[serde(flatten)]
    pub seat: SeatRuns,
    /// SEAT of the linear passive seat (field off) from the class's PSD:
    /// (∫G·|T|²·|Wk|² df / ∫G·|Wk|² df)^½.
    pub seat_value_linear_prediction: f64,
    /// The passive seat's runs, when the controller is not passive.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub passive: Option<SeatRuns>,
}

/// The test input as run.
#[derive(Debug, Clone, Serialize)]
pub struct InputSummary {
    /// The class.
    pub class: &'static str,
    /// Band r.m.s. of the runs' platform acceleration (mean), m/s².
    pub rms_m_s2: f64,
    /// Wk-weighted r.m.s. of the platform acceleration (mean of the runs), m/s².
    pub aw_m_s2: f64,
    /// Peak-to-peak platform displacement, largest over the runs, m.
    pub stroke_m: f64,
    /// The seeds of the runs.
    pub seeds: Vec<u64>,
    /// Length of each run, s.
    pub duration_s: f64,
}

/// One stepped-sine damping test.
#[derive(Debug, Clone, Serialize)]
pub struct DampingCurve {
    /// The peak of |q̈2|/|q̈0|.
    pub peak_transmissibility: f64,
    /// Where it is, Hz (a parabola through the grid's three best points in log f).
    pub peak_hz: f64,
    /// The grid, Hz.
    pub freq_hz: Vec<f64>,
    /// |q̈2|/|q̈0| on it.
    pub acceleration: Vec<f64>,
}

/// The damping test at resonance.
#[derive(Debug, Clone, Serialize)]
pub struct DampingTest {
    /// The inert mass, kg.
    pub mass_kg: f64,
    /// Platform amplitude, m.
    pub amplitude_m: f64,
    /// The linear passive seat's resonance the sweep is centred on, Hz.
    pub linear_resonance_hz: f64,
    /// Peak of the chosen controller.
    pub peak_transmissibility: f64,
    /// Its frequency, Hz.
    pub peak_hz: f64,
    /// The chosen controller's curve.
    pub curve: DampingCurve,
    /// The passive seat's curve, when the controller is not passive.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub passive: Option<DampingCurve>,
}

/// What `seat-test` measured.
#[derive(Debug, Clone, Serialize)]
pub struct SeatTestResult {
    /// The controller's name.
    pub controller: String,
    /// `seat.occupant`.
    pub occupant: String,
    /// The input.
    pub input: InputSummary,
    /// Per test person.
    pub masses: Vec<MassResult>,
    /// The damping test.
    pub damping_test: DampingTest,
}

/// Pass and fail against acceptance values the user gives (the standards' are not public here):
/// SEAT of every test person at most `seat_limit`, the damping peak at most `damping_limit`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Acceptance {
    /// The SEAT limit given.
    pub seat_limit: Option<f64>,
    /// Whether every test person's SEAT is within it.
    pub seat_pass: Option<bool>,
    /// The damping test's limit given.
    pub damping_limit: Option<f64>,
    /// Whether the damping peak is within it.
    pub damping_pass: Option<bool>,
}

impl SeatTestResult {
    /// The result against the given limits (a verdict only where a limit is given).
    pub fn acceptance(&self, seat_limit: Option<f64>, damping_limit: Option<f64>) -> Acceptance {
        Acceptance {
            seat_limit,
            seat_pass: seat_limit.map(|l| self.masses.iter().all(|m| m.seat.seat_value <= l)),
            damping_limit,
            damping_pass: damping_limit.map(|l| self.damping_test.peak_transmissibility <= l),
        }
    }
}

/// A test signal as the rig replays it, with what every run on it shares: the platform's Wk
/// a_w, sampled at the end of each step as the runs sample the cushion.
struct Replay {
    platform: SampledPlatform,
    steps: usize,
    duration_s: f64,
    platform_aw_m_s2: f64,
}

impl Replay {
    fn new(signal: &TestSignal) -> Result<Self> {
        let (platform, steps) = (signal.platform(), signal.accel_m_s2.len());
        let floor: Vec<f64> = (1..=steps).map(|i| platform.at(i as f64 * signal.dt_s).a0_m_s2).collect();
        let platform_aw_m_s2 = evaluate(&floor, 1.0 / signal.dt_s, Weighting::Wk)?.aw_m_s2;
        Ok(Self { platform, steps, duration_s: signal.duration_s(), platform_aw_m_s2 })
    }
}

/// What one run gives.
struct Run {
    seat_value: f64,
    vdv_m_s175: f64,
    dz_m_s2: f64,
    max_travel_m: f64,
    end_stop_hits: usize,
    end_stops: Option<EndStopMetrics>,
}

/// One run: the seat on the platform replaying `replay` under `controller`.
fn one_run<D: Damper, O: Occupant, C: Controller>(
    seat: Seat<D, O>,
    controller: C,
    timing: RigTiming,
    replay: &Replay,
    travel_limit_m: f64,
) -> Result<Run> {
    let motion = replay.platform.clone();
    let mut rig =
        SeatBlock::new(seat, Prescribed { motion }, controller, timing.dt_s, timing.sample_rate_hz)?;
    let mut cushion = Vec::with_capacity(replay.steps);
    let (mut max_travel, mut hits, mut beyond) = (0.0f64, 0usize, false);
    let mut stops = EndStopTally::new(rig.lp.plant.seat.elements.end_stops.gap_m());
    run_rig(&mut rig, replay.duration_s, |s| {
        cushion.push(s.accel_m_s2);
        stops.push(s.x[0] - s.platform.q0_m, s.end_stop_force_n);
        let travel = (s.x[0] - s.platform.q0_m).abs();
        max_travel = max_travel.max(travel);
        let out = travel > travel_limit_m;
        hits += (out && !beyond) as usize;
        beyond = out;
    });
    if !rig.lp.is_finite() {
        return Err(Error::Numerical("the seat-test run diverged".into()));
    }
    let c = evaluate(&cushion, 1.0 / timing.dt_s, Weighting::Wk)?;
    Ok(Run {
        seat_value: c.aw_m_s2 / replay.platform_aw_m_s2,
        vdv_m_s175: c.vdv_m_s175,
        dz_m_s2: record_dose(&cushion, 1.0 / timing.dt_s)?.dz_m_s2,
        max_travel_m: max_travel,
        end_stop_hits: hits,
        end_stops: stops.metrics(),
    })
}

/// The runs of one controller for one test person.
fn runs(
    system: &System,
    kind: ControllerKind,
    replays: &[Replay],
    plan: &SeatTestPlan,
    progress: &(dyn Fn() + Sync),
) -> Result<SeatRuns> {
    let timing = RigTiming::of(system);
    let mut out = Vec::with_capacity(replays.len());
    for r in replays {
        let c = system.controller(kind)?;
        out.push(crate::with_seat!(system, |seat| one_run(seat, c, timing, r, plan.travel_limit_m))?);
        progress();
    }
    let seat: Vec<f64> = out.iter().map(|r| r.seat_value).collect();
    let mean = seat.iter().sum::<f64>() / seat.len() as f64;
    let mean_of = |f: fn(&Run) -> f64| out.iter().map(f).sum::<f64>() / out.len() as f64;
    Ok(SeatRuns {
        vdv_m_s175: mean_of(|r| r.vdv_m_s175),
        dz_m_s2: mean_of(|r| r.dz_m_s2),
        runs_within_tolerance: seat.iter().all(|v| (v / mean - 1.0).abs() <= plan.cfg.run_tolerance),
        seat_value: mean,
        runs: seat,
        max_travel_m: out.iter().map(|r| r.max_travel_m).fold(0.0, f64::max),
        end_stop_hits: out.iter().map(|r| r.end_stop_hits).sum(),
        end_stops: out.iter().map(|r| r.end_stops).collect::<Option<Vec<_>>>().map(EndStopMetrics::worst),
    })
}

/// The seeded signals of `class` for the plan's runs, and their replays.
fn signals(class: &SpectralClass, plan: &SeatTestPlan, dt_s: f64) -> Result<(Vec<TestSignal>, Vec<Replay>)> {
    plan.check_samples(dt_s)?;
    let signals = seeds(plan.seed, plan.cfg.runs)
        .into_iter()
        .map(|s| TestSignal::generate(class, plan.cfg.duration_s, dt_s, s))
        .collect::<Result<Vec<_>>>()?;
    let replays = signals.iter().map(Replay::new).collect::<Result<Vec<_>>>()?;
    Ok((signals, replays))
}

/// SEAT of the system's linear passive seat from the class's PSD.
pub fn linear_seat_prediction(system: &System, class: &SpectralClass) -> f64 {
    let wk = Weighting::Wk.response_fn();
    let (num, den) = crate::with_seat!(system, |seat| {
        let t2 = |f: f64| seat.floor_transmissibility(f).norm_sqr();
        let g = |f: f64| class.psd(f) * wk(f).norm_sqr();
        (integrate_log(0.1, 200.0, 4000, |f| g(f) * t2(f)), integrate_log(0.1, 200.0, 4000, g))
    });
    (num / den).sqrt()
}

/// The runs' seeds: `seed`, `seed + 1`, ….
pub fn seeds(seed: u64, runs: usize) -> Vec<u64> {
    (0..runs as u64).map(|i| seed.wrapping_add(i)).collect()
}

/// SEAT of `class` under `kind` for each of `masses_kg` (every run's signal from its seed), with
/// the passive seat beside a controlled one. `progress` is called after every run.
pub fn seat_values(
    system: &System,
    class: &SpectralClass,
    kind: ControllerKind,
    masses_kg: &[f64],
    plan: &SeatTestPlan,
    progress: &(dyn Fn() + Sync),
) -> Result<(InputSummary, Vec<MassResult>)> {
    let (signals, replays) = signals(class, plan, system.dt_s)?;
    let mut masses = Vec::with_capacity(masses_kg.len());
    for &m in masses_kg {
        let sys = system.with_driver_mass(m)?;
        let chosen = runs(&sys, kind, &replays, plan, progress)?;
        let passive = if kind == ControllerKind::Passive {
            None
        } else {
            Some(runs(&sys, ControllerKind::Passive, &replays, plan, progress)?)
        };
        masses.push(MassResult {
            driver_mass_kg: m,
            seat: chosen,
            seat_value_linear_prediction: linear_seat_prediction(&sys, class),
            passive,
        });
    }
    let bands = signals.iter().map(|s| s.band_rms_m_s2(class)).collect::<Result<Vec<_>>>()?;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    Ok((
        InputSummary {
            class: class.name,
            rms_m_s2: mean(&bands),
            aw_m_s2: mean(&replays.iter().map(|r| r.platform_aw_m_s2).collect::<Vec<_>>()),
            stroke_m: signals.iter().map(|s| s.stroke_m()).fold(0.0, f64::max),
            seeds: seeds(plan.seed, plan.cfg.runs),
            duration_s: plan.cfg.duration_s,
        },
        masses,
    ))
}

/// One cell of the SEAT table: a class, a test person, a controller.
#[derive(Debug, Clone, Serialize)]
pub struct SeatCell {
    /// The class.
    pub class: &'static str,
    /// The test person, kg.
    pub driver_mass_kg: f64,
    /// The controller.
    pub controller: &'static str,
    /// Its runs.
    #[serde(flatten)]
    pub seat: SeatRuns,
    /// The linear passive seat's SEAT from the PSD.
    pub seat_value_linear_prediction: f64,
}

/// SEAT for every class × test person × controller, the same seeded signals for every cell of
/// a class (common random numbers); classes run in parallel, the cells come out in order.
pub fn seat_table(
    system: &System,
    classes: &[SpectralClass],
    kinds: &[ControllerKind],
    masses_kg: &[f64],
    plan: &SeatTestPlan,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SeatCell>> {
    use rayon::prelude::*;
    let systems = masses_kg.iter().map(|&m| system.with_driver_mass(m)).collect::<Result<Vec<_>>>()?;
    let per_class = classes
        .par_iter()
        .map(|class| -> Result<Vec<SeatCell>> {
            let (_, replays) = signals(class, plan, system.dt_s)?;
            let mut cells = Vec::with_capacity(kinds.len() * systems.len());
            for sys in &systems {
                let linear = linear_seat_prediction(sys, class);
                for &kind in kinds {
                    let r = runs(sys, kind, &replays, plan, &|| {})?;
                    cells.push(SeatCell {
                        class: class.name,
                        driver_mass_kg: sys.seat.driver_mass_kg,
                        controller: kind.name(),
                        seat: r,
                        seat_value_linear_prediction: linear,
                    });
                    progress();
                }
            }
            Ok(cells)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(per_class.into_iter().flatten().collect())
}

/// The stepped-sine damping curve of one controller on the inert-mass seat.
fn damping_curve<D: Damper + Clone, O: Occupant + Clone>(
    system: &System,
    seat: &Seat<D, O>,
    kind: ControllerKind,
    sweep: &TransmissibilityConfig,
    progress: &(dyn Fn() + Sync),
) -> Result<DampingCurve> {
    let c = curve_with(seat, || system.controller(kind), RigTiming::of(system), sweep, progress)?;
    let (peak_hz, peak) = refined_peak(&c.freq_hz, &c.acceleration);
    Ok(DampingCurve {
        peak_transmissibility: peak,
        peak_hz,
        freq_hz: c.freq_hz,
        acceleration: c.acceleration,
    })
}

/// The largest value of `y` on the grid `f`, refined by a parabola in log f through its
/// neighbours (the grid's own value where the best point is at an end).
fn refined_peak(f: &[f64], y: &[f64]) -> (f64, f64) {
    let k = (0..y.len()).max_by(|&i, &j| y[i].total_cmp(&y[j])).unwrap_or(0);
    if k == 0 || k + 1 >= y.len() {
        return (f[k], y[k]);
    }
    let (x0, x1, x2) = (f[k - 1].ln(), f[k].ln(), f[k + 1].ln());
    let (y0, y1, y2) = (y[k - 1], y[k], y[k + 1]);
    // The vertex of the parabola through three points.
    let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    if a >= 0.0 {
        return (f[k], y[k]);
    }
    let xv = -b / (2.0 * a);
    let yv = y1 + a * (xv - x1) * (xv - x1) + (2.0 * a * x1 + b) * (xv - x1);
    (xv.exp(), yv.max(y1))
}

/// The damping test: the seat with the inert mass (a rigid load) of `cfg.damping_mass_kg`, a
/// stepped sine over 0.5–2 × its linear resonance at 40 % of the stroke, under `kind` and passive.
pub fn damping_test(
    system: &System,
    kind: ControllerKind,
    plan: &SeatTestPlan,
    progress: &(dyn Fn() + Sync),
) -> Result<DampingTest> {
    let (cfg, travel_limit_m) = (&plan.cfg, plan.travel_limit_m);
    let sys = system.with_driver_mass(cfg.damping_mass_kg)?;
    let amplitude = 0.5 * cfg.damping_stroke_fraction * 2.0 * travel_limit_m;
    crate::with_damper!(sys.damper, |damper| {
        let seat = sys.seat_with(damper);
        let resonance = crate::linear::peak(0.2, 20.0, |f| seat.floor_transmissibility(f).norm()).freq_hz;
        let sweep = cfg.damping_sweep(resonance, amplitude);
        sweep.validate("seat_test")?;
        let curve = damping_curve(&sys, &seat, kind, &sweep, progress)?;
        let passive = if kind == ControllerKind::Passive {
            None
        } else {
            Some(damping_curve(&sys, &seat, ControllerKind::Passive, &sweep, progress)?)
        };
        Ok(DampingTest {
            mass_kg: cfg.damping_mass_kg,
            amplitude_m: amplitude,
            linear_resonance_hz: resonance,
            peak_transmissibility: curve.peak_transmissibility,
            peak_hz: curve.peak_hz,
            curve,
            passive,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_settings_are_refused_naming_their_key() {
        let ok = SeatTestConfig::default();
        assert!(ok.validate("seat_test").is_ok());
        for (cfg, key) in [
            (SeatTestConfig { damping_points: 1, ..ok }, "seat_test.damping_points"),
            (SeatTestConfig { damping_measure_periods: 1, ..ok }, "seat_test.damping_measure_periods"),
            (SeatTestConfig { damping_settle_s: -1.0, ..ok }, "seat_test.damping_settle_s"),
            (SeatTestConfig { runs: 0, ..ok }, "seat_test.runs"),
            (SeatTestConfig { damping_stroke_fraction: 1.5, ..ok }, "seat_test.damping_stroke_fraction"),
            (SeatTestConfig { light_mass_kg: f64::NAN, ..ok }, "seat_test.light_mass_kg"),
        ] {
            let e = cfg.validate("seat_test").unwrap_err().to_string();
            assert!(e.contains(key), "{e}");
        }
    }

    #[test]
    fn the_refined_peak_of_a_parabola_in_log_f_is_its_vertex() {
        let f: Vec<f64> = (0..9).map(|i| 1.0 * 1.2f64.powi(i)).collect();
        let y: Vec<f64> = f.iter().map(|x| 3.0 - (x.ln() - 1.9f64.ln()).powi(2)).collect();
        let (fp, yp) = refined_peak(&f, &y);
        assert!((fp - 1.9).abs() < 1e-9 && (yp - 3.0).abs() < 1e-9, "{fp} {yp}");
    }

    #[test]
    fn the_simulated_passive_seat_meets_the_linear_prediction_and_its_runs_agree() {
        // Field off the ER seat is the linear seat (k_e, c_e): the simulated SEAT of three
        // seeded runs is the PSD prediction within the scatter of a 120 s estimate.
        let system = System::default();
        let class = SpectralClass::by_name("EM3").unwrap();
        let plan = SeatTestPlan { cfg: SeatTestConfig::default(), seed: 1, travel_limit_m: 0.05 };
        let (input, masses) =
            seat_values(&system, &class, ControllerKind::Passive, &[55.0, 98.0], &plan, &|| {}).unwrap();
        assert!((input.rms_m_s2 - 1.73).abs() < 1e-9);
        for m in &masses {
            assert!(m.seat.runs_within_tolerance, "{:?}", m.seat.runs);
            let off = m.seat.seat_value / m.seat_value_linear_prediction - 1.0;
            assert!(
                off.abs() < 0.03,
                "{} kg: {} vs {}",
                m.driver_mass_kg,
                m.seat.seat_value,
                m.seat_value_linear_prediction
            );
        }
        // A heavier person lowers the seat's resonance: a different SEAT.
        assert!((masses[0].seat.seat_value - masses[1].seat.seat_value).abs() > 0.01);
    }

    #[test]
    fn the_passive_damping_peak_is_the_linear_seats() {
        let system = System::default();
        let cfg = SeatTestConfig { damping_points: 41, ..SeatTestConfig::default() };
        let plan = SeatTestPlan { cfg, seed: 1, travel_limit_m: 0.05 };
        let d = damping_test(&system, ControllerKind::Passive, &plan, &|| {}).unwrap();
        let lin = system.with_driver_mass(75.0).unwrap();
        let seat = lin.er_seat();
        let t = seat.floor_transmissibility(d.peak_hz).norm();
        assert!((d.peak_transmissibility / t - 1.0).abs() < 0.01, "{} vs {t}", d.peak_transmissibility);
        assert!(
            (d.peak_hz / d.linear_resonance_hz - 1.0).abs() < 0.05,
            "{} {}",
            d.peak_hz,
            d.linear_resonance_hz
        );
        assert!((d.amplitude_m - 0.02).abs() < 1e-12);
    }
}
