//! The experiments as the application layer's requests: each function fills in its command's
//! request from Python's arguments, runs it with the GIL released and returns its report as
//! Python objects (what `ridelab COMMAND --json` prints). Errors name the Python argument.

use crate::call::{interruptible, value_error};
use crate::PyScenario;
use pyo3::prelude::*;
use ridelab::test_input::SpectralClass;
use ridelab_app::commands::damper::DamperTest;
use ridelab_app::commands::durability::Durability;
use ridelab_app::commands::modes::Modes;
use ridelab_app::commands::occupant::{Occupant, DEFAULT_POINTS};
use ridelab_app::commands::seat_test::SeatTest;
use ridelab_app::commands::sine::Sine;
use ridelab_app::commands::spectrum::Spectrum;
use ridelab_app::commands::surface::Surface;
use ridelab_app::commands::transmissibility::Transmissibility;
use ridelab_app::params::{self, Arg};
use ridelab_app::{Caller, Control, Input, Models};
use serde::Serialize;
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
#[pyo3(signature = (scenario, damper=None, fields=None, voltages=None, freq=None, amplitude=None))]
pub fn damper_test(
    py: Python<'_>,
    scenario: &PyScenario,
    damper: Option<&str>,
    fields: Option<Vec<f64>>,
    voltages: Option<Vec<f64>>,
    freq: Option<Vec<f64>>,
    amplitude: Option<f64>,
) -> PyResult<Py<PyAny>> {
    let request =
        DamperTest { fields_kv_mm: fields, voltages_v: voltages, freqs_hz: freq, amplitude_m: amplitude };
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
