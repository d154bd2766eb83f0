//! `ridelab._core`: the Rust side of the Python package. Thin: the experiments are the
//! application layer's requests, filled in from Python's arguments ([`commands`]; a result is
//! the command's `--json` summary by construction, and an error names the argument); `compare`,
//! `sweep`, `optimize` and `reproduce` still run the command line's code (`ridelab_cli::run_json`);
//! the GIL is released while Rust computes; a Rust error is a Python `ValueError`; Ctrl-C
//! interrupts a long call between its rides or frequencies.

mod call;
mod commands;

use call::{interruptible, value_error};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use ridelab::control::ControllerKind;
use ridelab::cosim::Block;
use ridelab::ride;
use ridelab::scenario::Scenario;

fn parse(toml: &str) -> PyResult<Scenario> {
    Scenario::from_toml_str(toml, "scenario").map_err(value_error)
}

/// A scenario held parsed: keys are read and set on the Rust value (no text round trip).
#[pyclass(name = "Scenario", from_py_object)]
#[derive(Clone)]
pub struct PyScenario {
    pub(crate) inner: Scenario,
}

fn tree_of(s: &Scenario) -> PyResult<toml::Value> {
    toml::Value::try_from(s).map_err(value_error)
}

#[pymethods]
impl PyScenario {
    /// The paper's scenario, or the one in the TOML text `toml`.
    #[new]
    #[pyo3(signature = (toml=None))]
    fn new(toml: Option<&str>) -> PyResult<Self> {
        Ok(Self {
            inner: match toml {
                Some(t) => parse(t)?,
                None => Scenario::default(),
            },
        })
    }

    /// The complete scenario as commented TOML.
    fn to_toml(&self) -> String {
        self.inner.to_commented_toml()
    }

    /// An independent copy.
    fn copy(&self) -> Self {
        self.clone()
    }

    /// The value of `key` (a number, string or list), as JSON text.
    fn get(&self, key: &str) -> PyResult<String> {
        let tree = tree_of(&self.inner)?;
        let mut node = &tree;
        for part in key.split('.') {
            node = node
                .get(part)
                .ok_or_else(|| value_error(format!("no scenario key \"{key}\" (see `ridelab config`)")))?;
        }
        serde_json::to_string(node).map_err(value_error)
    }

    /// Sets `key` to the JSON value `value`; the scenario is validated (the error names key and
    /// value) and left unchanged when it fails.
    fn set(&mut self, key: &str, value: &str) -> PyResult<()> {
        let mut tree = tree_of(&self.inner)?;
        let new: toml::Value = serde_json::from_str::<serde_json::Value>(value)
            .map_err(value_error)
            .and_then(|v| toml::Value::try_from(v).map_err(value_error))?;
        let mut node = &mut tree;
        for part in key.split('.') {
            node = node
                .get_mut(part)
                .ok_or_else(|| value_error(format!("no scenario key \"{key}\" (see `ridelab config`)")))?;
        }
        *node = match (&*node, new) {
            (toml::Value::Float(_), toml::Value::Integer(i)) => toml::Value::Float(i as f64),
            (toml::Value::Integer(_), toml::Value::Float(f)) if f.fract() == 0.0 => {
                toml::Value::Integer(f as i64)
            }
            (_, v) => v,
        };
        let next: Scenario =
            tree.try_into().map_err(|e: toml::de::Error| value_error(format!("{key}: {e}")))?;
        next.validate().map_err(value_error)?;
        self.inner = next;
        Ok(())
    }
}

/// `ridelab ARGS… --json` with the scenario `toml` as `--config`, as JSON text.
#[pyfunction]
fn run_command(py: Python<'_>, scenario: &PyScenario, args: Vec<String>) -> PyResult<String> {
    use std::io::Write;
    // Created exclusively under a random name (a predictable name in a shared /tmp could be a
    // planted link); deleted when `file` drops.
    let mut file = tempfile::Builder::new()
        .prefix("ridelab-py-scenario-")
        .suffix(".toml")
        .tempfile()
        .map_err(value_error)?;
    file.write_all(scenario.inner.to_commented_toml().as_bytes()).map_err(value_error)?;
    let mut argv = args;
    argv.push("--config".into());
    argv.push(file.path().display().to_string());
    interruptible(py, move || ridelab_cli::run_json(&argv))
}

/// `ridelab ARGS… --json` for commands that take no scenario.
#[pyfunction]
fn run_plain(py: Python<'_>, args: Vec<String>) -> PyResult<String> {
    interruptible(py, move || ridelab_cli::run_json(&args))
}

/// One ride: the summary as JSON text (what `ridelab ride --json` prints; without `prediction`
/// the frequency-domain passive prediction is left out) and, with `history`, every step's time
/// histories under the signal table's names, and the cushion PSD.
#[pyfunction]
#[pyo3(signature = (scenario, controller, history, prediction))]
fn ride_run<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    controller: &str,
    history: bool,
    prediction: bool,
) -> PyResult<(String, Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    let mut s = scenario.inner.clone();
    let kind: ControllerKind = controller.parse().map_err(value_error)?;
    s.ride.history_decimation = usize::from(history);
    let result = py.detach(|| -> ridelab::Result<_> {
        let system = s.system()?;
        let (spec, _) = s.ride.road_and_speed(&system.roads)?;
        let profile = match &spec {
            ridelab::road::RoadSpec::File(_) => {
                return Err(ridelab::Error::Parse(
                    "file: roads are read by the command line; give the profile to ride() as an array".into(),
                ))
            }
            _ => None,
        };
        let (spec, road) = ride::RideRoad::plan(&system, &s.ride, profile)?;
        let r = ride::run(&system, &s.ride, system.controller(kind)?, &spec, &road)?;
        let mut summary =
            serde_json::to_value(&r.summary).map_err(|e| ridelab::Error::Parse(e.to_string()))?;
        if prediction {
            summary["passive_prediction_rms_m_s2"] =
                serde_json::json!(ride::passive_cushion_rms_prediction(&system, &s.ride)?);
        }
        Ok((summary.to_string(), r.history, r.cushion_psd))
    });
    let (summary, hist, psd) = result.map_err(value_error)?;
    let p = PyDict::new(py);
    p.set_item("freq_hz", psd.freq_hz.into_pyarray(py))?;
    p.set_item("density_m2_s4_hz", psd.density.into_pyarray(py))?;
    let d = PyDict::new(py);
    if let Some(h) = hist {
        for (name, col) in h.columns() {
            d.set_item(name, col.to_vec().into_pyarray(py))?;
        }
    }
    Ok((summary, d, p))
}

/// ISO 2631-1 of one vertical acceleration sampled at `fs_hz` with `weighting`, as JSON text.
#[pyfunction]
fn comfort_eval(
    py: Python<'_>,
    accel: PyReadonlyArray1<'_, f64>,
    fs_hz: f64,
    weighting: &str,
) -> PyResult<String> {
    let x = accel.as_slice()?.to_vec();
    let w: ridelab::comfort::Weighting = weighting.parse().map_err(value_error)?;
    let r = py.detach(|| ridelab::comfort::evaluate(&x, fs_hz, w)).map_err(value_error)?;
    serde_json::to_string(&r).map_err(value_error)
}

/// |W(f)| of the weighting `name` at `freqs_hz`.
#[pyfunction]
fn weighting_factors<'py>(
    py: Python<'py>,
    name: &str,
    freqs_hz: PyReadonlyArray1<'_, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let w: ridelab::comfort::Weighting = name.parse().map_err(value_error)?;
    let f = freqs_hz.as_slice()?;
    Ok(f.iter().map(|&f| w.factor(f)).collect::<Vec<f64>>().into_pyarray(py))
}

/// The identification `kind` of named columns, as JSON text.
#[pyfunction]
#[pyo3(signature = (scenario, kind, columns, freq_hz=None))]
fn identify_run(
    py: Python<'_>,
    scenario: &PyScenario,
    kind: &str,
    columns: std::collections::HashMap<String, Vec<f64>>,
    freq_hz: Option<f64>,
) -> PyResult<String> {
    use ridelab::identify;
    let system = scenario.inner.system().map_err(value_error)?;
    let col = |n: &str| {
        columns
            .get(n)
            .map(|v| v.as_slice())
            .ok_or_else(|| value_error(format!("{kind} data needs a column {n}")))
    };
    let r = match kind {
        "fluid" => identify::fluid(col("field_kv_mm")?, col("shear_rate_1_s")?, col("shear_stress_pa")?),
        "spring" => identify::spring(col("deflection_m")?, col("force_n")?),
        "cushion" => identify::cushion(col("time_s")?, col("displacement_m")?, col("force_n")?, freq_hz),
        "damper" => identify::damper(
            col("time_s")?,
            col("field_kv_mm")?,
            col("displacement_m")?,
            col("force_n")?,
            &system.er_damper,
        ),
        k => {
            return Err(value_error(format!(
                "identification kind must be fluid, spring, cushion or damper, got \"{k}\""
            )))
        }
    };
    let r = py.detach(|| r).map_err(value_error)?;
    let mut v = serde_json::to_value(&r).map_err(value_error)?;
    v["toml"] = serde_json::json!(r.to_toml());
    Ok(v.to_string())
}

/// The seat as a co-simulation block for a Python driver: inputs held over each step.
#[pyclass(unsendable)]
struct SeatBlock {
    block: Box<dyn Block + Send>,
}

#[pymethods]
impl SeatBlock {
    #[new]
    fn new(scenario: &PyScenario, controller: &str) -> PyResult<Self> {
        let kind: ControllerKind = controller.parse().map_err(value_error)?;
        let system = scenario.inner.system().map_err(value_error)?;
        Ok(Self { block: system.seat_block(kind).map_err(value_error)? })
    }

    /// The input names.
    #[getter]
    fn inputs(&self) -> Vec<&'static str> {
        self.block.inputs().iter().map(|s| s.name).collect()
    }

    /// The output names.
    #[getter]
    fn outputs(&self) -> Vec<&'static str> {
        self.block.outputs().iter().map(|s| s.name).collect()
    }

    /// The time, s.
    #[getter]
    fn time_s(&self) -> f64 {
        self.block.time_s()
    }

    /// Sets the named inputs, advances `dt_s` (a whole number of internal steps), returns the outputs.
    #[pyo3(signature = (dt_s, **inputs))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        dt_s: f64,
        inputs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if let Some(d) = inputs {
            for (k, v) in d.iter() {
                let name: String = k.extract()?;
                let value: f64 = v.extract()?;
                self.block.set(&name, value).map_err(value_error)?;
            }
        }
        self.block.step(dt_s).map_err(value_error)?;
        let out = PyDict::new(py);
        for (i, s) in self.block.outputs().iter().enumerate() {
            out.set_item(s.name, self.block.output(i))?;
        }
        Ok(out)
    }

    /// Back to rest at t = 0 with the inputs at zero.
    fn reset(&mut self) {
        self.block.reset();
    }
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyScenario>()?;
    m.add_function(wrap_pyfunction!(run_command, m)?)?;
    m.add_function(wrap_pyfunction!(run_plain, m)?)?;
    m.add_function(wrap_pyfunction!(ride_run, m)?)?;
    m.add_function(wrap_pyfunction!(comfort_eval, m)?)?;
    m.add_function(wrap_pyfunction!(weighting_factors, m)?)?;
    m.add_function(wrap_pyfunction!(identify_run, m)?)?;
    m.add_class::<SeatBlock>()?;
    for f in [
        wrap_pyfunction!(commands::sine, m)?,
        wrap_pyfunction!(commands::transmissibility, m)?,
        wrap_pyfunction!(commands::durability, m)?,
        wrap_pyfunction!(commands::modes, m)?,
        wrap_pyfunction!(commands::surface, m)?,
        wrap_pyfunction!(commands::occupant, m)?,
        wrap_pyfunction!(commands::damper_test, m)?,
        wrap_pyfunction!(commands::seat_test, m)?,
        wrap_pyfunction!(commands::spectrum, m)?,
    ] {
        m.add_function(f)?;
    }
    Ok(())
}
