//! The experiments as the application layer's requests: each function fills in its command's
//! request from Python's arguments, runs it with the GIL released and returns its report as
//! Python objects (what `ridelab COMMAND --json` prints). Errors name the Python argument.

use crate::call::{interruptible, value_error};
use crate::PyScenario;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use ridelab::grid::batched::Kernel;
use ridelab::grid::compare::CompareGrid;
use ridelab::grid::Shard;
use ridelab::optimize::{DesignVar, SearchSettings};
use ridelab::road::RoadSpec;
use ridelab::sweep::SweepAxis;
use ridelab::test_input::SpectralClass;
use ridelab_app::commands::damper::DamperTest;
use ridelab_app::commands::durability::Durability;
use ridelab_app::commands::fit::Fit;
use ridelab_app::commands::grid::{self, Grid};
use ridelab_app::commands::identify::Identify;
use ridelab_app::commands::merge::{manifest, GridCommand};
use ridelab_app::commands::modes::Modes;
use ridelab_app::commands::occupant::{Occupant, DEFAULT_POINTS};
use ridelab_app::commands::optimize::{default_grid as optimize_grid, Optimize};
use ridelab_app::commands::reproduce::Reproduce;
use ridelab_app::commands::ride::Ride;
use ridelab_app::commands::seat_test::SeatTest;
use ridelab_app::commands::sine::Sine;
use ridelab_app::commands::spectrum::Spectrum;
use ridelab_app::commands::surface::Surface;
use ridelab_app::commands::transmissibility::Transmissibility;
use ridelab_app::commands::validate::Validate;
use ridelab_app::params::{self, Arg};
use ridelab_app::work::DEFAULT_MAX_RIDE_STEPS;
use ridelab_app::Columns;
use ridelab_app::{Caller, Control, Input, Models, Road};
use ridelab_cli::sweep_output::{read_shards, GridResult};
use ridelab_cli::{optimize_out, table_out};
use serde::Serialize;
use std::collections::HashMap;
use std::path::PathBuf;
use std::str::FromStr;

/// The name `value` of the argument `arg`, parsed; the error names the argument.
fn named<T: FromStr>(arg: &Arg, value: Option<&str>) -> PyResult<Option<T>>
where
    T::Err: std::fmt::Display,
{
    value.map(|v| v.parse().map_err(|e| value_error(format!("{}: {e}", arg.python)))).transpose()
}

/// The spectral class `cls`.
fn class(cls: &str) -> PyResult<SpectralClass> {
    SpectralClass::by_name(cls).map_err(|e| value_error(format!("{}: {e}", params::CLASS.python)))
}

/// `scenario` with the damper and occupant arguments, named for Python.
fn input(scenario: &PyScenario, damper: Option<&str>, occupant: Option<&str>) -> PyResult<Input> {
    let models = Models {
        damper: named(&params::DAMPER.arg, damper)?,
        occupant: named(&params::OCCUPANT.arg, occupant)?,
    };
    Ok(Input::new(scenario.inner.clone(), Caller::Python).with(&models))
}

/// The controller and driver arguments.
fn control(controller: Option<&str>, driver_mass: Option<f64>) -> PyResult<Control> {
    Ok(Control {
        controller: named(&params::CONTROLLER.arg, controller)?,
        design_surface: false,
        driver_mass_kg: driver_mass,
    })
}

/// Runs `f` interruptibly and hands its report to Python.
fn report<R: Serialize + Send + 'static>(
    py: Python<'_>,
    f: impl FnOnce() -> ridelab_app::Result<R> + Send + 'static,
) -> PyResult<Py<PyAny>> {
    let r = interruptible(py, move || f().map_err(anyhow::Error::from))?;
    Ok(pythonize::pythonize(py, &r).map_err(value_error)?.unbind())
}

/// `ridelab ride`: the summary (what `ridelab ride --json` prints; `prediction` adds the
/// frequency-domain passive prediction) and, with `history`, every step's time histories under
/// the signal table's names, and the cushion PSD.
#[pyfunction]
#[pyo3(signature = (scenario, controller=None, road=None, speed=None, duration_s=None, seed=None,
    driver_mass=None, history=true, prediction=false, damper=None, occupant=None))]
#[allow(clippy::too_many_arguments)]
pub fn ride<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    controller: Option<&str>,
    road: Option<String>,
    speed: Option<f64>,
    duration_s: Option<f64>,
    seed: Option<u64>,
    driver_mass: Option<f64>,
    history: bool,
    prediction: bool,
    damper: Option<&str>,
    occupant: Option<&str>,
) -> PyResult<(Py<PyAny>, Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let request = Ride {
        control: control(controller, driver_mass)?,
        road: Road { road, speed_m_s: speed, duration_s, seed, weighting_method: None },
        compare: None,
        history_decimation: Some(usize::from(history)),
        prediction,
    };
    let input = input(scenario, damper, occupant)?;
    let no_files = |spec: &RoadSpec| match spec {
        RoadSpec::File(_) => Err(format!(
            "{}: file: roads are read by the command line (`ridelab ride --road file:PATH`)",
            params::ROAD.arg.python
        )),
        _ => Ok(None),
    };
    let report = interruptible(py, move || request.run(&input, &no_files).map_err(anyhow::Error::from))?;
    let summary = pythonize::pythonize(py, &report).map_err(value_error)?.unbind();
    let ride = report.main;
    let psd = PyDict::new(py);
    psd.set_item("freq_hz", ride.cushion_psd.freq_hz.into_pyarray(py))?;
    psd.set_item("density_m2_s4_hz", ride.cushion_psd.density.into_pyarray(py))?;
    let columns = PyDict::new(py);
    if let Some(h) = ride.history {
        for (name, col) in h.columns() {
            columns.set_item(name, col.to_vec().into_pyarray(py))?;
        }
    }
    Ok((summary, columns, psd))
}

/// The grid of `compare`, `sweep` and `optimize` from Python's arguments; `None` keeps the
/// command line's default.
#[allow(clippy::too_many_arguments)]
fn grid(
    d: CompareGrid,
    controllers: Option<Vec<String>>,
    roads: Option<Vec<String>>,
    speeds: Option<Vec<f64>>,
    driver_masses: Option<Vec<f64>>,
    seeds: i64,
    duration_s: f64,
) -> PyResult<CompareGrid> {
    let controllers = match controllers {
        None => d.controllers,
        Some(names) => names
            .iter()
            .map(|n| n.parse().map_err(|e| value_error(format!("controllers: {e}"))))
            .collect::<PyResult<_>>()?,
    };
    let seeds = u64::try_from(seeds).map_err(|_| value_error(format!("seeds must be >= 1, got {seeds}")))?;
    Ok(CompareGrid {
        controllers,
        roads: roads.unwrap_or(d.roads),
        speeds_m_s: speeds.unwrap_or(d.speeds_m_s),
        driver_masses_kg: driver_masses.unwrap_or(d.driver_masses_kg),
        seeds,
        duration_s,
    })
}

/// `threads` (None or 0: all cores) and `kernel` of a grid.
fn how(threads: Option<i64>, kernel: &str) -> PyResult<(usize, Kernel)> {
    let t = threads.unwrap_or(0);
    let threads = usize::try_from(t).map_err(|_| value_error(format!("threads must be >= 0, got {t}")))?;
    Ok((threads, kernel.parse().map_err(|e| value_error(format!("kernel: {e}")))?))
}

/// `parquet`, checked before the run.
/// The file the argument `arg` names, checked as the CLI checks `--parquet` before a run.
fn target(arg: &str, path: Option<String>) -> PyResult<Option<PathBuf>> {
    path.map(|p| table_out::target(&p).map_err(|e| value_error(format!("{arg}: {e}")))).transpose()
}

/// Runs a grid request of `command` and hands its rows to Python; `out` and `parquet` get the
/// files that `--out` and `--parquet` would (a shard's manifest among them).
fn grid_rows(
    py: Python<'_>,
    command: GridCommand,
    request: Grid,
    input: Input,
    (parquet, out): (Option<PathBuf>, Option<PathBuf>),
) -> PyResult<Py<PyAny>> {
    let rows = interruptible(py, move || {
        let _lock = out.as_deref().map(ridelab_cli::OutLock::take).transpose()?;
        let r = request.run(&input)?;
        let manifest = manifest(command, r.shard, r.cells, &r.plan);
        let result = GridResult { command, keys: r.keys, rows: r.rows, plan: r.plan };
        result.files(out.as_deref(), parquet.as_deref(), manifest.as_ref())?;
        Ok(result.rows)
    })?;
    Ok(pythonize::pythonize(py, &rows).map_err(value_error)?.unbind())
}

/// `ridelab compare`: the rows, one per ride.
#[pyfunction]
#[pyo3(signature = (scenario, controllers=None, roads=None, speeds=None, driver_masses=None, seeds=2,
    duration_s=60.0, threads=None, kernel="auto", max_ride_steps=None))]
#[allow(clippy::too_many_arguments)]
pub fn compare(
    py: Python<'_>,
    scenario: &PyScenario,
    controllers: Option<Vec<String>>,
    roads: Option<Vec<String>>,
    speeds: Option<Vec<f64>>,
    driver_masses: Option<Vec<f64>>,
    seeds: i64,
    duration_s: f64,
    threads: Option<i64>,
    kernel: &str,
    max_ride_steps: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let (threads, kernel) = how(threads, kernel)?;
    let request = Grid {
        axes: Vec::new(),
        grid: grid(grid::default_grid(), controllers, roads, speeds, driver_masses, seeds, duration_s)?,
        weighting_method: None,
        threads,
        shard: Shard::default(),
        kernel,
        max_ride_steps: max_ride_steps.unwrap_or(DEFAULT_MAX_RIDE_STEPS),
    };
    grid_rows(py, GridCommand::Compare, request, input(scenario, None, None)?, (None, None))
}

/// `ridelab sweep`: the rows, one per ride, the swept keys first; with `shard = (i, n)` and
/// `out`, part i of n written into `out` as `sweep --shard I/N --out DIR` writes it (for
/// [`merge`]).
#[pyfunction]
#[pyo3(signature = (scenario, axes, controllers=None, roads=None, speeds=None, driver_masses=None, seeds=2,
    duration_s=60.0, threads=None, parquet=None, shard=None, kernel="auto", out=None, max_ride_steps=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    scenario: &PyScenario,
    axes: Vec<(String, Vec<f64>)>,
    controllers: Option<Vec<String>>,
    roads: Option<Vec<String>>,
    speeds: Option<Vec<f64>>,
    driver_masses: Option<Vec<f64>>,
    seeds: i64,
    duration_s: f64,
    threads: Option<i64>,
    parquet: Option<String>,
    shard: Option<(i64, i64)>,
    kernel: &str,
    out: Option<PathBuf>,
    max_ride_steps: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let (threads, kernel) = how(threads, kernel)?;
    let shard = match shard {
        None => Shard::default(),
        Some((i, n)) => Shard::parse(&format!("{i}/{n}")).map_err(|e| value_error(format!("shard: {e}")))?,
    };
    let request = Grid {
        axes: axes.into_iter().map(|(key, values)| SweepAxis { key, values }).collect(),
        grid: grid(grid::default_grid(), controllers, roads, speeds, driver_masses, seeds, duration_s)?,
        weighting_method: None,
        threads,
        shard,
        kernel,
        max_ride_steps: max_ride_steps.unwrap_or(DEFAULT_MAX_RIDE_STEPS),
    };
    let files = (target("parquet", parquet)?, out);
    grid_rows(py, GridCommand::Sweep, request, input(scenario, None, None)?, files)
}

/// `ridelab merge DIRS…`: the shards' rows joined into those of one run, checked to be the
/// shards of one plan; `parquet` as the run's own.
#[pyfunction]
#[pyo3(signature = (dirs, parquet=None))]
pub fn merge(py: Python<'_>, dirs: Vec<PathBuf>, parquet: Option<String>) -> PyResult<Py<PyAny>> {
    let parquet = target("parquet", parquet)?;
    let rows = interruptible(py, move || {
        let result = read_shards(&dirs)?;
        result.files(None, parquet.as_deref(), None)?;
        Ok(result.rows)
    })?;
    Ok(pythonize::pythonize(py, &rows).map_err(value_error)?.unbind())
}

/// `ridelab optimize`: the summary with every evaluation under `rows`.
#[pyfunction]
#[pyo3(signature = (scenario, vary, controllers=None, roads=None, speeds=None, driver_masses=None, seeds=1,
    duration_s=30.0, max_travel_rms_m=None, particles=16, generations=10, search_seed=1, front_points=0,
    threads=None, kernel="auto", parquet=None, emit_toml=None, max_ride_steps=None))]
#[allow(clippy::too_many_arguments)]
pub fn optimize(
    py: Python<'_>,
    scenario: &PyScenario,
    vary: Vec<(String, (f64, f64))>,
    controllers: Option<Vec<String>>,
    roads: Option<Vec<String>>,
    speeds: Option<Vec<f64>>,
    driver_masses: Option<Vec<f64>>,
    seeds: i64,
    duration_s: f64,
    max_travel_rms_m: Option<f64>,
    particles: usize,
    generations: usize,
    search_seed: u64,
    front_points: usize,
    threads: Option<i64>,
    kernel: &str,
    parquet: Option<String>,
    emit_toml: Option<String>,
    max_ride_steps: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let vary = vary
        .into_iter()
        .map(|(key, (lo, hi))| {
            if lo.is_finite() && hi.is_finite() && lo < hi {
                Ok(DesignVar { key, lo, hi })
            } else {
                Err(value_error(format!("vary: {key} needs bounds (lo, hi) with lo < hi, got ({lo}, {hi})")))
            }
        })
        .collect::<PyResult<_>>()?;
    let (threads, kernel) = how(threads, kernel)?;
    let request = Optimize {
        vary,
        grid: grid(optimize_grid(), controllers, roads, speeds, driver_masses, seeds, duration_s)?,
        max_travel_rms_m,
        search: SearchSettings { particles, generations, seed: search_seed },
        front_points,
        threads,
        kernel,
        weighting_method: None,
        max_ride_steps: max_ride_steps.unwrap_or(DEFAULT_MAX_RIDE_STEPS),
    };
    let (parquet, emit_toml) = (target("parquet", parquet)?, target("emit_toml", emit_toml)?);
    let input = input(scenario, None, None)?;
    let report = interruptible(py, move || {
        let mut r = request.run(&input)?;
        if let Some(path) = &emit_toml {
            optimize_out::emit_toml(path, &mut r)?;
        }
        if let Some(path) = &parquet {
            optimize_out::parquet(path, &r)?;
        }
        Ok(r)
    })?;
    Ok(pythonize::pythonize(py, &report).map_err(value_error)?.unbind())
}

/// `ridelab reproduce --out OUT_DIR [--quick]`: the files and the summary.
#[pyfunction]
#[pyo3(signature = (scenario, out_dir, quick))]
pub fn reproduce(
    py: Python<'_>,
    scenario: &PyScenario,
    out_dir: PathBuf,
    quick: bool,
) -> PyResult<Py<PyAny>> {
    let input = input(scenario, None, None)?;
    let summary = interruptible(py, move || {
        let _lock = ridelab_cli::OutLock::take(&out_dir).map_err(|e| anyhow::anyhow!("out_dir: {e:#}"))?;
        let report = Reproduce { quick }.run(&input)?;
        ridelab_cli::reproduce_files(&out_dir, &report)
    })?;
    Ok(pythonize::pythonize(py, &summary).map_err(value_error)?.unbind())
}

/// Python's named arrays as measured data.
struct Arrays {
    columns: HashMap<String, Vec<f64>>,
    kind: String,
}

impl Columns for Arrays {
    fn column(&self, name: &str) -> ridelab_app::Result<&[f64]> {
        self.columns
            .get(name)
            .map(Vec::as_slice)
            .ok_or_else(|| ridelab_app::Error::Input(format!("{} data needs a column {name}", self.kind)))
    }

    fn has(&self, name: &str) -> bool {
        self.columns.contains_key(name)
    }

    fn uniform_rate(&self, name: &str) -> ridelab_app::Result<f64> {
        let t = self.column(name)?;
        ridelab::table_file::uniform_rate(self.source(), name, t, &|i| self.line_of(i))
            .map_err(|e| ridelab_app::Error::Input(e.to_string()))
    }

    fn source(&self) -> &str {
        "data (row)"
    }

    fn line_of(&self, row: usize) -> u64 {
        row as u64
    }
}

/// `ridelab identify KIND`: the identification of the named columns, with its scenario
/// fragment under `toml`.
#[pyfunction]
#[pyo3(signature = (scenario, kind, columns, freq_hz=None))]
pub fn identify(
    py: Python<'_>,
    scenario: &PyScenario,
    kind: String,
    columns: HashMap<String, Vec<f64>>,
    freq_hz: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let input = input(scenario, None, None)?;
    let data = Arrays { columns, kind: kind.clone() };
    let id = interruptible(py, move || Ok(Identify { kind, freq_hz }.run(&input, &data)?))?;
    let mut v = serde_json::to_value(&id).map_err(value_error)?;
    v["toml"] = serde_json::json!(id.to_toml());
    Ok(pythonize::pythonize(py, &v).map_err(value_error)?.unbind())
}

/// `ridelab validate MEASURED.csv` of the named columns: the summary of `--json`, with the
/// cushion PSDs under `psd` and the signals compared under `time`.
#[pyfunction]
#[pyo3(signature = (scenario, columns, controller=None, driver_mass=None, highpass_hz=None, segment_s=None, min_coherence=None))]
#[allow(clippy::too_many_arguments)]
pub fn validate(
    py: Python<'_>,
    scenario: &PyScenario,
    columns: HashMap<String, Vec<f64>>,
    controller: Option<&str>,
    driver_mass: Option<f64>,
    highpass_hz: Option<f64>,
    segment_s: Option<f64>,
    min_coherence: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let input = input(scenario, None, None)?;
    let request =
        Validate { control: control(controller, driver_mass)?, highpass_hz, segment_s, min_coherence };
    let data = Arrays { columns, kind: "validate".into() };
    let r = interruptible(py, move || Ok(request.run(&input, &data)?))?;
    let mut v = r.summary();
    let c = &r.comparison;
    v["psd"] = serde_json::json!({"freq_hz": c.psd.freq_hz, "measured": c.psd.measured, "predicted": c.psd.predicted});
    let time: Vec<f64> = (0..r.measured.len()).map(|k| k as f64 * r.measured.dt_s).collect();
    v["time"] = serde_json::json!({
        "time_s": time,
        "floor_accel_m_s2": r.driven.accel_m_s2,
        "measured_cushion_accel_m_s2": r.driven.cushion_m_s2,
        "predicted_cushion_accel_m_s2": c.predicted_band_m_s2,
    });
    Ok(pythonize::pythonize(py, &v).map_err(value_error)?.unbind())
}

/// `ridelab fit MEASURED.csv --fit KEY=LO:HI …` of the named columns: the summary of `--json`
/// and the fitted scenario.
#[pyfunction]
#[pyo3(signature = (scenario, columns, keys, controller=None, driver_mass=None, highpass_hz=None, segment_s=None, min_coherence=None, objective="transmissibility", starts=0, seed=1))]
#[allow(clippy::too_many_arguments)]
pub fn fit(
    py: Python<'_>,
    scenario: &PyScenario,
    columns: HashMap<String, Vec<f64>>,
    keys: Vec<(String, f64, f64)>,
    controller: Option<&str>,
    driver_mass: Option<f64>,
    highpass_hz: Option<f64>,
    segment_s: Option<f64>,
    min_coherence: Option<f64>,
    objective: &str,
    starts: usize,
    seed: u64,
) -> PyResult<(Py<PyAny>, PyScenario)> {
    let input = input(scenario, None, None)?;
    let request = Fit {
        validate: Validate {
            control: control(controller, driver_mass)?,
            highpass_hz,
            segment_s,
            min_coherence,
        },
        keys: keys.into_iter().map(|(key, lo, hi)| ridelab::optimize::DesignVar { key, lo, hi }).collect(),
        objective: objective.parse().map_err(value_error)?,
        starts,
        seed,
    };
    let data = Arrays { columns, kind: "fit".into() };
    let r = interruptible(py, move || Ok(request.run(&input, &data)?))?;
    let summary = pythonize::pythonize(py, &r).map_err(value_error)?.unbind();
    Ok((summary, PyScenario { inner: r.fitted }))
}

/// `ridelab sine`.
#[pyfunction]
#[pyo3(signature = (scenario, controller=None, driver_mass=None, freq=None, amplitude=None, duration=None))]
pub fn sine(
    py: Python<'_>,
    scenario: &PyScenario,
    controller: Option<&str>,
    driver_mass: Option<f64>,
    freq: Option<f64>,
    amplitude: Option<f64>,
    duration: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let request = Sine {
        control: control(controller, driver_mass)?,
        freq_hz: freq,
        amplitude_m: amplitude,
        duration_s: duration,
    };
    let input = input(scenario, None, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab transmissibility`.
#[pyfunction]
#[pyo3(signature = (scenario, controller=None, driver_mass=None, amplitude=None))]
pub fn transmissibility(
    py: Python<'_>,
    scenario: &PyScenario,
    controller: Option<&str>,
    driver_mass: Option<f64>,
    amplitude: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let request = Transmissibility { control: control(controller, driver_mass)?, amplitude_m: amplitude };
    let input = input(scenario, None, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab durability`.
#[pyfunction]
#[pyo3(signature = (scenario, controller=None, driver_mass=None, duration=None))]
pub fn durability(
    py: Python<'_>,
    scenario: &PyScenario,
    controller: Option<&str>,
    driver_mass: Option<f64>,
    duration: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let request = Durability { control: control(controller, driver_mass)?, duration_s: duration };
    let input = input(scenario, None, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab modes`.
#[pyfunction]
#[pyo3(signature = (scenario, driver_mass=None))]
pub fn modes(py: Python<'_>, scenario: &PyScenario, driver_mass: Option<f64>) -> PyResult<Py<PyAny>> {
    let request = Modes { driver_mass_kg: driver_mass };
    let input = input(scenario, None, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab surface`.
#[pyfunction]
#[pyo3(signature = (scenario, poles=None, c=None, design_surface=false, driver_mass=None))]
pub fn surface(
    py: Python<'_>,
    scenario: &PyScenario,
    poles: Option<String>,
    c: Option<Vec<f64>>,
    design_surface: bool,
    driver_mass: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let request = Surface { poles, c, design_surface, driver_mass_kg: driver_mass };
    let input = input(scenario, None, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab occupant`.
#[pyfunction]
#[pyo3(signature = (scenario, model=None, mass=None, points=None))]
pub fn occupant(
    py: Python<'_>,
    scenario: &PyScenario,
    model: Option<&str>,
    mass: Option<f64>,
    points: Option<usize>,
) -> PyResult<Py<PyAny>> {
    let request = Occupant {
        model: named(&params::OCCUPANT_MODEL.arg, model)?,
        mass_kg: mass,
        points: points.unwrap_or(DEFAULT_POINTS),
    };
    let input = input(scenario, None, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab damper`.
#[pyfunction]
#[pyo3(signature = (scenario, damper=None, fields=None, voltages=None, freq=None, amplitude=None, currents=None))]
#[allow(clippy::too_many_arguments)]
pub fn damper_test(
    py: Python<'_>,
    scenario: &PyScenario,
    damper: Option<&str>,
    fields: Option<Vec<f64>>,
    voltages: Option<Vec<f64>>,
    freq: Option<Vec<f64>>,
    amplitude: Option<f64>,
    currents: Option<Vec<f64>>,
) -> PyResult<Py<PyAny>> {
    let request = DamperTest {
        fields_kv_mm: fields,
        voltages_v: voltages,
        currents_a: currents,
        freqs_hz: freq,
        amplitude_m: amplitude,
    };
    let input = input(scenario, damper, None)?;
    report(py, move || request.run(&input))
}

/// `ridelab seat-test`.
#[pyfunction]
#[pyo3(signature = (scenario, cls, controller=None, occupant=None, damper=None, driver_mass=None,
    duration_s=None, seed=None, seat_limit=None, damping_limit=None))]
#[allow(clippy::too_many_arguments)]
pub fn seat_test(
    py: Python<'_>,
    scenario: &PyScenario,
    cls: &str,
    controller: Option<&str>,
    occupant: Option<&str>,
    damper: Option<&str>,
    driver_mass: Option<f64>,
    duration_s: Option<f64>,
    seed: Option<u64>,
    seat_limit: Option<f64>,
    damping_limit: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let request = SeatTest {
        class: class(cls)?,
        control: control(controller, driver_mass)?,
        duration_s,
        seed,
        seat_limit,
        damping_limit,
    };
    let input = input(scenario, damper, occupant)?;
    report(py, move || request.run(&input))
}

/// `ridelab spectrum`.
#[pyfunction]
#[pyo3(signature = (cls, duration_s=None, seed=None, sample_rate_hz=None, stroke_m=None))]
pub fn spectrum(
    py: Python<'_>,
    cls: &str,
    duration_s: Option<f64>,
    seed: Option<u64>,
    sample_rate_hz: Option<f64>,
    stroke_m: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let d = Spectrum::new(class(cls)?);
    let request = Spectrum {
        duration_s: duration_s.unwrap_or(d.duration_s),
        seed: seed.unwrap_or(d.seed),
        sample_rate_hz: sample_rate_hz.unwrap_or(d.sample_rate_hz),
        stroke_m: stroke_m.unwrap_or(d.stroke_m),
        ..d
    };
    report(py, move || request.run(Caller::Python))
}
