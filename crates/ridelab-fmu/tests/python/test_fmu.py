"""The seat FMU in a real importer (FMPy): it validates, it simulates, and it equals the Rust
block driven with the same held inputs (`ridelab cosim`) and the stepped sine of `ridelab sine`;
so does the FMU of a user's seat (a dyno-table damper packed into its resources, friction, end
stops), whose parameters include the elements' keys."""

import csv
import json
import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[4]
RIDELAB = os.environ.get("RIDELAB", str(ROOT / "target" / "release" / "ridelab"))
AMP, FREQ, DT, T_END = 0.02, 1.6, 1e-3, 10.0
OUTPUTS = ["q1_m", "q2_m", "travel_m", "cushion_accel_m_s2", "damper_force_n", "demand_n", "field_kv_mm"]


def ridelab(*args):
    out = subprocess.run([RIDELAB, *args], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout


@pytest.fixture(scope="module", params=["passive", "smc"])
def fmu(request, tmp_path_factory):
    path = tmp_path_factory.mktemp("fmu") / f"seat_{request.param}.fmu"
    summary = json.loads(ridelab("fmu", str(path), "--controller", request.param, "--json"))
    assert summary["outputs"] == OUTPUTS and summary["inputs"] == ["floor_m", "floor_velocity_m_s"]
    return request.param, path


def floor_sine():
    t = np.arange(0.0, T_END + DT / 2, DT)
    w = 2 * np.pi * FREQ
    signal = np.zeros(len(t), dtype=[("time", float), ("floor_m", float), ("floor_velocity_m_s", float)])
    signal["time"], signal["floor_m"], signal["floor_velocity_m_s"] = t, AMP * np.sin(w * t), AMP * w * np.cos(w * t)
    return signal


def simulate(path, **kw):
    return simulate_fmu(str(path), start_time=0.0, stop_time=T_END, output_interval=DT, input=floor_sine(),
                        output=OUTPUTS, **kw)


def test_the_fmu_validates(fmu):
    _, path = fmu
    assert validate_fmu(str(path)) == []


def assert_equals_cosim(result, tmp_path, outputs, *args):
    """The FMU's outputs equal `ridelab cosim ARGS` driven with the same held floor sine."""
    inp = tmp_path / "floor.csv"
    with open(inp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "floor_m", "floor_velocity_m_s"])
        for row in floor_sine():
            w.writerow([repr(float(x)) for x in row])
    ridelab("cosim", str(inp), *args, "--out", str(tmp_path / "ref"))
    ref = np.genfromtxt(tmp_path / "ref" / "cosim.csv", delimiter=",", names=True)
    # FMPy records the start as well; the block's rows begin after the first step.
    got = result[1:]
    assert len(got) == len(ref)
    assert np.allclose(got["time"], ref["time_s"], rtol=0, atol=1e-9)
    for name in outputs:
        scale = max(np.abs(ref[name]).max(), 1e-300)
        err = np.abs(got[name] - ref[name]).max() / scale
        assert err <= 1e-12, f"{args} {name}: {err:.2e}"


def test_fmpy_equals_the_rust_block_with_the_same_held_inputs(fmu, tmp_path):
    controller, path = fmu
    assert_equals_cosim(simulate(path), tmp_path, OUTPUTS, "--controller", controller)


USERS_SEAT = """[damper]
model = "table"

[damper.table]
file = "dyno.csv"
command_signal = "current_a"
command_unit = "A"

[seat.friction]
force_n = 60.0

[seat.end_stops]
model = "hunt-crossley"
gap_m = 0.006

[control]
controller = "skyhook"
"""


def test_the_fmu_of_a_users_seat_carries_its_table_and_its_elements_keys(tmp_path):
    shutil.copy(ROOT / "crates/ridelab/tests/data/damper_table_mr.csv", tmp_path / "dyno.csv")
    (tmp_path / "seat.toml").write_text(USERS_SEAT)
    path = tmp_path / "users_seat.fmu"
    summary = json.loads(ridelab("fmu", str(path), "--config", str(tmp_path / "seat.toml"), "--json"))
    outputs = OUTPUTS[:-1] + ["current_a"]
    assert summary["outputs"] == outputs and summary["damper"] == "table"
    for key in ["seat.friction.force_n", "seat.end_stops.gap_m", "seat.end_stops.stiffness_n_m"]:
        assert key in summary["parameters"], key
    assert "fluid.alpha_pa" not in summary["parameters"], "the table damper reads no ER fluid"
    with zipfile.ZipFile(path) as z:
        assert z.read("resources/damper_table.csv") == (tmp_path / "dyno.csv").read_bytes()
        assert 'file = "damper_table.csv"' in z.read("resources/scenario.toml").decode()
    assert validate_fmu(str(path)) == []
    # The packed FMU needs nothing beside it: the scenario's own directory is gone.
    (tmp_path / "dyno.csv").rename(tmp_path / "moved.csv")
    result = simulate_fmu(str(path), start_time=0.0, stop_time=T_END, output_interval=DT, input=floor_sine(),
                          output=outputs)
    assert np.abs(result["travel_m"]).max() > 0.006, "the seat reaches its buffers"
    assert np.abs(result["current_a"]).max() > 0.0
    (tmp_path / "moved.csv").rename(tmp_path / "dyno.csv")
    assert_equals_cosim(result, tmp_path, outputs, "--config", str(tmp_path / "seat.toml"))
    free = simulate_fmu(str(path), start_time=0.0, stop_time=T_END, output_interval=DT, input=floor_sine(),
                        output=outputs, start_values={"seat.friction.force_n": 0.0})
    assert np.abs(free["q1_m"] - result["q1_m"]).max() > 1e-3, "the friction parameter changed nothing"


def fitted_amplitude(t, y):
    """The amplitude of the fundamental at FREQ by least squares."""
    w = 2 * np.pi * FREQ
    a = np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)])
    c = np.linalg.lstsq(a, y, rcond=None)[0]
    return float(np.hypot(c[0], c[1]))


def test_the_q2_amplitude_is_that_of_ridelab_sine(fmu):
    controller, path = fmu
    result = simulate(path)
    late = result["time"] > T_END / 2
    amp = fitted_amplitude(result["time"][late], result["q2_m"][late])
    sine = json.loads(ridelab("sine", "--controller", controller, "--json"))
    expected = sine["passive"]["q2_amplitude_m"] if controller == "passive" else sine["q2_amplitude_m"]
    assert abs(amp / expected - 1) < 5e-3, f"{controller}: FMU {amp} vs ridelab sine {expected}"


def test_parameters_arrive_and_bad_use_is_an_error(fmu):
    controller, path = fmu
    light = simulate(path)["q2_m"]
    heavy = simulate(path, start_values={"seat.driver_mass_kg": 65.0})["q2_m"]
    assert np.abs(heavy - light).max() > 1e-3, "the driver mass parameter changed nothing"
    with pytest.raises(Exception):
        simulate(path, start_values={"seat.driver_mass_kg": -5.0})
    with pytest.raises(Exception):
        simulate_fmu(str(path), stop_time=1.0, output_interval=1.5e-3, input=floor_sine(), output=OUTPUTS)


def test_implausible_inputs_and_overlong_steps_are_fmi2error_and_stated_in_the_model_description(fmu):
    import time
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    _, path = fmu
    md = read_model_description(str(path))
    inputs = {v.name: v for v in md.modelVariables if v.causality == "input"}
    assert (float(inputs["floor_m"].min), float(inputs["floor_m"].max)) == (-1.0, 1.0)
    assert (float(inputs["floor_velocity_m_s"].min), float(inputs["floor_velocity_m_s"].max)) == (-10.0, 10.0)
    assert "longer than 1000.0 s" in md.description
    unzipped = extract(str(path))
    slaves = []
    for name in ("refused", "twin"):
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName=name)
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        slaves.append(slave)
    refused, twin = slaves
    vr = inputs["floor_m"].valueReference
    q2 = [v.valueReference for v in md.modelVariables if v.name == "q2_m"]
    for s in slaves:
        s.setReal([vr], [0.01])
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    for bad in (1e300, -1.5, float("inf")):
        with pytest.raises(Exception):
            refused.setReal([vr], [bad])
    t0 = time.monotonic()
    with pytest.raises(Exception):
        refused.doStep(currentCommunicationPoint=0.1, communicationStepSize=1e9)
    assert time.monotonic() - t0 < 5.0, "refused at once, not run"
    for s in slaves:
        s.doStep(currentCommunicationPoint=0.1, communicationStepSize=1.0)
    assert refused.getReal(q2) == twin.getReal(q2), "the refused calls changed nothing"
    for s in slaves:
        s.terminate()
        s.freeInstance()
