//! `ridelab._core`: the Rust side of the Python package. Thin: the experiments are the
//! application layer's requests, filled in from Python's arguments (`commands.rs`; a result is
//! the command's `--json` summary by construction, handed over as Python objects, and an error
//! names the argument); the files (Parquet, a scenario file, a shard, `reproduce`'s) are written
//! by the command line's own writers; the GIL is released while Rust computes; a Rust error is a
//! Python `ValueError`; Ctrl-C interrupts a long call between its rides or frequencies.

mod call;
mod commands;

use call::value_error;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat};
use ridelab::control::ControllerKind;
use ridelab::cosim::BoxedBlock;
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
    /// The paper's scenario, or the one in the TOML text `toml` (read from the file `path`,
    /// beside which the files it names are found; without it, from the working directory).
    #[new]
    #[pyo3(signature = (toml=None, path=None))]
    fn new(toml: Option<&str>, path: Option<&str>) -> PyResult<Self> {
        Ok(Self {
            inner: match (toml, path) {
                (Some(t), Some(p)) => {
                    Scenario::from_file_text(t, std::path::Path::new(p)).map_err(value_error)?
                }
                (Some(t), None) => parse(t)?,
                (None, _) => Scenario::default(),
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

    /// The value of `key`: a number, string, bool or list.
    fn get<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let tree = tree_of(&self.inner)?;
        let mut node = &tree;
        for part in key.split('.') {
            node = node
                .get(part)
                .ok_or_else(|| value_error(format!("no scenario key \"{key}\" (see `ridelab config`)")))?;
        }
        pythonize::pythonize(py, node).map_err(value_error)
    }

    /// Sets `key` to `value` (a number, string, bool or list) as `--set KEY=VALUE` does
    /// ([`Scenario::set_many`]: an optional key left out is created); the scenario is validated
    /// (the error names key and value) and left unchanged when it fails.
    fn set(&mut self, key: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        use ridelab::scenario::KeyValue;
        if value.is_instance_of::<PyFloat>() {
            let f: f64 = value.extract()?;
            if !f.is_finite() {
                return Err(value_error(format!("{key} must be a finite number, got {f:?}")));
            }
        }
        let v: serde_json::Value =
            pythonize::depythonize(value).map_err(|e| value_error(format!("{key}: {e}")))?;
        let text = match &v {
            serde_json::Value::String(t) => t.clone(),
            serde_json::Value::Number(_) => String::new(),
            other => {
                toml::Value::try_from(other).map_err(|e| value_error(format!("{key}: {e}")))?.to_string()
            }
        };
        let value = match v.as_f64() {
            Some(n) => KeyValue::Number(n),
            None => KeyValue::Text(&text),
        };
        self.inner.set_many(&[(key, value)]).map_err(value_error)
    }
}

/// ISO 2631-1 of one vertical acceleration sampled at `fs_hz` with `weighting`.
#[pyfunction]
fn comfort_eval(
    py: Python<'_>,
    accel: PyReadonlyArray1<'_, f64>,
    fs_hz: f64,
    weighting: &str,
) -> PyResult<Py<PyAny>> {
    let x = accel.as_slice()?.to_vec();
    let w: ridelab::comfort::Weighting = weighting.parse().map_err(value_error)?;
    let r = py.detach(|| ridelab::comfort::evaluate(&x, fs_hz, w)).map_err(value_error)?;
    Ok(pythonize::pythonize(py, &r).map_err(value_error)?.unbind())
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

/// The seat as a co-simulation block for a Python driver: inputs held over each step.
#[pyclass(unsendable)]
struct SeatBlock {
    block: Box<dyn BoxedBlock>,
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
        // Everything checked before anything changes: a refused call leaves the block as it was.
        let mut set = Vec::new();
        for (k, v) in inputs.iter().flat_map(|d| d.iter()) {
            let name: String = k.extract()?;
            let value: f64 =
                v.extract().map_err(|_| value_error(format!("{name} must be a number, got {v}")))?;
            let i = self.block.input_index(&name).map_err(value_error)?;
            self.block.check_input(i, value).map_err(value_error)?;
            set.push((i, value));
        }
        self.block.steps_in(dt_s).map_err(value_error)?;
        for (i, value) in set {
            self.block.set_input(i, value).map_err(value_error)?;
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
    // The registries' names, for the docstrings that list them.
    m.add("DAMPERS", ridelab::damper::DamperModel::NAMES.to_vec())?;
    m.add("OCCUPANTS", ridelab::occupant::OccupantModel::NAMES.to_vec())?;
    m.add("CONTROLLERS", ControllerKind::NAMES.to_vec())?;
    m.add_function(wrap_pyfunction!(comfort_eval, m)?)?;
    m.add_function(wrap_pyfunction!(weighting_factors, m)?)?;
    m.add_class::<SeatBlock>()?;
    for f in [
        wrap_pyfunction!(commands::ride, m)?,
        wrap_pyfunction!(commands::compare, m)?,
        wrap_pyfunction!(commands::sweep, m)?,
        wrap_pyfunction!(commands::merge, m)?,
        wrap_pyfunction!(commands::reproduce, m)?,
        wrap_pyfunction!(commands::identify, m)?,
        wrap_pyfunction!(commands::validate, m)?,
        wrap_pyfunction!(commands::fit, m)?,
        wrap_pyfunction!(commands::optimize, m)?,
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
