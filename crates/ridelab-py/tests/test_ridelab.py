"""The Python package against the command line (the same numbers for the same inputs), against
closed forms, and as a user would call it: errors name the key, threads scale, Ctrl-C stops."""

import json
import os
import signal
import subprocess
import threading
import time
import _thread
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import ridelab

ROOT = Path(__file__).resolve().parents[3]
RIDELAB = os.environ.get("RIDELAB", str(ROOT / "target" / "release" / "ridelab"))


def cli(*args):
    out = subprocess.run([RIDELAB, *map(str, args), "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def plain(v):
    """numpy arrays back to lists, to compare with the CLI's JSON."""
    if isinstance(v, dict):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, list):
        return [plain(x) for x in v]
    return v


def test_scenario_keys_validate_like_a_file(tmp_path):
    s = ridelab.Scenario()
    assert s["seat.driver_mass_kg"] == 50.0 and s["control.controller"] == "smc"
    s["seat.driver_mass_kg"] = 65
    assert s["seat.driver_mass_kg"] == 65.0
    with pytest.raises(ValueError, match=r"seat\.driver_mass_kg must be > 0, got -5"):
        s["seat.driver_mass_kg"] = -5
    assert s["seat.driver_mass_kg"] == 65.0
    with pytest.raises(ValueError, match="seat.nope"):
        s["seat.nope"] = 1
    p = tmp_path / "s.toml"
    p.write_text(s.to_toml())
    assert ridelab.Scenario.from_toml(p)["seat.driver_mass_kg"] == 65.0
    d = ridelab.Scenario.from_dict({"seat": {"driver_mass_kg": 70}, "ride.road": "paved"})
    assert d["seat.driver_mass_kg"] == 70.0 and d["ride.road"] == "paved"


def test_ride_summary_is_the_command_lines_and_history_adds_up():
    r = ridelab.ride(controller="smc", road="paved", duration_s=10, driver_mass=65, seed=3)
    assert r.summary == cli("ride", "--road", "paved", "--controller", "smc", "--duration", 10,
                            "--driver-mass", 65, "--seed", 3)
    p = ridelab.ride(controller="smc", road="paved", duration_s=2, prediction=True, history=False).summary
    assert "passive_prediction_rms_m_s2" not in r.summary
    assert p == cli("ride", "--road", "paved", "--controller", "smc", "--duration", 2, "--prediction")
    h = r.history
    assert len(h["time_s"]) == 10_000 and h["time_s"][1] == pytest.approx(1e-3)
    rms = float(np.sqrt(np.mean(h["cushion_accel_m_s2"] ** 2)))
    assert rms == pytest.approx(r.summary["cushion"]["rms_m_s2"], rel=1e-12)
    assert set(h) >= {"time_s", "cushion_accel_m_s2", "floor_accel_m_s2", "travel_m", "field_kv_mm", "q2_m"}
    assert len(r.psd["freq_hz"]) == len(r.psd["density_m2_s4_hz"]) > 100


@pytest.mark.parametrize("name,args,kwargs", [
    ("transmissibility", ["--controller", "skyhook"], {"controller": "skyhook"}),
    ("sine", ["--controller", "smc", "--freq", 2.0], {"controller": "smc", "freq": 2.0}),
    ("damper", [], {}),
    ("durability", ["--duration", 60], {"duration": 60}),
    ("modes", ["--driver-mass", 65], {"driver_mass": 65}),
    ("surface", ["--design-surface"], {"design_surface": True}),
])
def test_each_experiment_returns_the_command_lines_json(name, args, kwargs):
    f = {"damper": ridelab.damper_test}.get(name, getattr(ridelab, name, None))
    got, want = f(**kwargs), cli(name, *args)
    assert plain(got) == want
    assert list(got) == list(want), "the keys in the command line's order"


def test_mr_dampers_and_occupants_are_the_command_lines():
    v = ridelab.damper_test(damper="mr-spencer", voltages=[0, 1, 2], freq=[2.5], amplitude=0.015)
    assert plain(v) == cli("damper", "--damper", "mr-spencer", "--voltages", "0,1,2", "--freq", "2.5", "--amplitude", 0.015)
    assert [l["command"] for l in v["levels"]] == [0.0, 1.0, 2.0]
    o = ridelab.occupant("wan-schimmels")
    assert plain(o) == cli("occupant", "--model", "wan-schimmels")
    assert o["unverified"] and 2.0 < o["apparent_mass_peak_hz"] < 10.0
    r = ridelab.ride(damper="mr-spencer", occupant="boileau-rakheja", controller="skyhook", duration_s=10, history=False)
    assert r.summary["coil_voltage"]["rms_v"] > 0 and r.summary["head"]["rms_m_s2"] > 0


def test_the_users_seat_keys_and_a_table_damper_are_the_command_lines(tmp_path):
    # The seat's elements by key, and a dyno table found beside its scenario file.
    data = ROOT / "crates" / "ridelab" / "tests" / "data"
    for f in ("damper_table_mr.toml", "damper_table_mr.csv"):
        (tmp_path / f).write_text((data / f).read_text())
    config = tmp_path / "damper_table_mr.toml"
    s = ridelab.Scenario.from_toml(config)
    s["seat.friction.force_n"] = 60.0
    s["seat.end_stops.model"] = "hunt-crossley"
    s["seat.spring.model"] = "air"
    r = ridelab.ride(scenario=s, road="paved", duration_s=10, history=False)
    sets = ["--set", "seat.friction.force_n=60", "--set", "seat.end_stops.model=hunt-crossley",
            "--set", "seat.spring.model=air"]
    assert plain(r.summary) == cli("ride", "--config", config, *sets, "--road", "paved", "--duration", 10)
    assert r.summary["current"]["rms_a"] > 0 and "end_stops" in r.summary["travel"]
    v = ridelab.damper_test(scenario=ridelab.Scenario.from_toml(config), currents=[0, 1], freq=[2])
    assert [l["command"] for l in v["levels"]] == [0.0, 1.0]
    with pytest.raises(ValueError, match="damper.table.file"):
        ridelab.Scenario((data / "damper_table_mr.toml").read_text().replace("damper_table_mr.csv", "nowhere.csv"))


def test_the_seat_test_standards_are_the_command_lines():
    sp = ridelab.spectrum("EM7", duration_s=60, seed=2)
    assert plain(sp) == cli("spectrum", "EM7", "--duration", 60, "--seed", 2)
    assert sp["g0_consistent"] is False and sp["signal"]["band_rms_m_s2"] == pytest.approx(2.36, rel=1e-12)
    st = ridelab.seat_test("EM3", controller="skyhook", driver_mass=75, duration_s=30, seat_limit=2.0)
    assert plain(st) == cli("seat-test", "--class", "EM3", "--controller", "skyhook", "--driver-mass", 75,
                            "--duration", 30, "--seat-limit", 2.0)
    assert len(st["masses"]) == 1 and st["acceptance"]["seat_pass"] is True
    with pytest.raises(ValueError, match="class"):
        ridelab.seat_test("XX9")


def test_identify_gives_back_the_examples_parameters():
    data = pd.read_csv(ROOT / "examples" / "data" / "cushion.csv", comment="#")
    r = ridelab.identify("cushion", data)
    k2 = next(p for p in r["params"] if p["key"] == "seat.k2_n_m")
    assert abs(k2["value"] - 8228.78) < 4 * k2["stderr"]
    assert r["params"] == cli("identify", "cushion", ROOT / "examples" / "data" / "cushion.csv")["params"]
    with pytest.raises(ValueError, match="column displacement_m"):
        ridelab.identify("cushion", {"time_s": [0, 1]})


def test_validate_takes_a_dataframe_and_gives_the_command_lines_numbers():
    path = ROOT / "examples" / "data" / "seat_test_measured.csv"
    data = pd.read_csv(path, comment="#")
    truth = {"seat.friction.force_n": 45, "damper.ce_ns_m": 1100, "seat.end_stops.model": "hunt-crossley",
             "seat.end_stops.gap_m": 0.02}
    s = ridelab.Scenario()
    for k, v in truth.items():
        s[k] = v
    r = ridelab.validate(data, scenario=s, controller="passive")
    sets = [a for k, v in truth.items() for a in ("--set", f"{k}={v}")]
    c = cli("validate", path, "--controller", "passive", *sets)
    assert r["nrmse"] == c["nrmse"] and r["seat_value"] == c["seat_value"]
    assert np.array_equal(r["transmissibility"]["coherence"], np.asarray(c["transmissibility"]["coherence"]))
    assert r["nrmse"] < 0.04
    assert list(r["psd"].columns) == ["freq_hz", "measured", "predicted"]
    assert len(r["time"]) == len(data)
    with pytest.raises(ValueError, match="cushion_accel_m_s2"):
        ridelab.validate({"time_s": data["time_s"], "floor_accel_m_s2": data["floor_accel_m_s2"]})


def test_fit_finds_the_examples_friction_and_its_scenario_validates():
    path = ROOT / "examples" / "data" / "seat_test_measured.csv"
    data = pd.read_csv(path, comment="#")
    s = ridelab.Scenario()
    s["seat.end_stops.model"] = "hunt-crossley"
    s["seat.end_stops.gap_m"] = 0.02
    r = ridelab.fit(data, {"seat.friction.force_n": (0, 150), "damper.ce_ns_m": (500, 2500)}, scenario=s,
                    controller="passive")
    c = cli("fit", path, "--controller", "passive", "--set", "seat.end_stops.model=hunt-crossley", "--set",
            "seat.end_stops.gap_m=0.02", "--fit", "seat.friction.force_n=0:150", "--fit", "damper.ce_ns_m=500:2500")
    assert [p["value"] for p in r["params"]] == [p["value"] for p in c["params"]]
    friction = r["table"].set_index("key").loc["seat.friction.force_n"]
    assert abs(friction["value"] - 45) < 3 * friction["stderr"]
    assert ridelab.validate(data, scenario=r["scenario"], controller="passive")["nrmse"] < 0.03
    with pytest.raises(ValueError, match="control.controller"):
        ridelab.fit(data, {"control.controller": (0, 1)})


def test_comfort_and_weighting_have_their_closed_forms():
    fs, f0, a = 1000.0, 4.0, 1.5
    t = np.arange(0, 60, 1 / fs)
    w4 = float(ridelab.weighting("Wk", [f0])[0])
    assert w4 == pytest.approx(0.967, rel=5e-3)  # ISO 2631-1 Table 3
    r = ridelab.comfort(a * np.sin(2 * np.pi * f0 * t), fs)
    assert r["aw_m_s2"] == pytest.approx(a * w4 / np.sqrt(2), rel=1e-2)
    with pytest.raises(ValueError, match="weighting"):
        ridelab.comfort(t, fs, weighting="Wq")


def test_compare_is_a_dataframe_of_the_command_lines_rows():
    df = ridelab.compare(controllers=["passive", "skyhook", "smc"], roads=["paved"], driver_masses=[50],
                         seeds=1, duration_s=5)
    rows = cli("compare", "--controllers", "passive,skyhook,smc", "--roads", "paved", "--driver-masses", 50,
               "--seeds", 1, "--duration", 5)
    assert list(df["controller"]) == ["passive", "skyhook", "smc"]
    assert df.to_dict("records") == rows["rows"]
    assert df.loc[0, "aw_rel_passive"] == 1.0
    smc = next(s for s in rows["summary"] if s["controller"] == "smc")
    assert smc["aw_m_s2"]["mean"] == df.loc[df.controller == "smc", "aw_m_s2"].mean()


def test_the_seat_block_gives_the_steady_sine_response():
    b = ridelab.SeatBlock(controller="passive")
    assert b.inputs == ["floor_m", "floor_velocity_m_s"] and "field_kv_mm" in b.outputs
    amp, w, q2 = 0.02, 2 * np.pi * 1.6, []
    for k in range(10_000):
        t = k * 1e-3
        out = b.step(1e-3, floor_m=amp * np.sin(w * t), floor_velocity_m_s=amp * w * np.cos(w * t))
        if t > 5:
            q2.append(out["q2_m"])
    expected = cli("sine")["passive"]["q2_amplitude_m"]
    assert 0.5 * (max(q2) - min(q2)) == pytest.approx(expected, rel=5e-3)
    with pytest.raises(ValueError, match="whole multiple"):
        b.step(1.5e-3)
    b.reset()
    assert b.time_s == 0.0


def test_reproduce_writes_the_report(tmp_path):
    r = ridelab.reproduce(tmp_path, quick=True)
    assert (tmp_path / "report.html").exists() and len(r["audit"]) > 10


def test_bad_input_raises_value_error_naming_the_key():
    with pytest.raises(ValueError, match="controller"):
        ridelab.ride(controller="nope", duration_s=2)
    with pytest.raises(ValueError, match=r"ride\.duration_s"):
        ridelab.ride(duration_s=-1)
    with pytest.raises(ValueError, match="road"):
        ridelab.ride(road="gravel")


def test_the_docstrings_list_the_registries_names():
    # The names come from the Rust registries; `ridelab config` documents the same keys' names.
    config = subprocess.run([RIDELAB, "config"], capture_output=True, text=True, check=True).stdout
    for names in (ridelab._core.DAMPERS, ridelab._core.OCCUPANTS, ridelab._core.CONTROLLERS):
        assert names and all(f'``"{n}"``' in ridelab.ride.__doc__ and n in config for n in names)
    assert "{" not in ridelab.ride.__doc__


def test_bad_arguments_raise_value_error_naming_the_argument():
    # The experiments are the application layer's requests: an argument is named as Python
    # names it, not as the command line's flag, and a NaN is judged as a value.
    with pytest.raises(ValueError, match=r"^driver_mass: seat\.driver_mass_kg must be > 0, got -1"):
        ridelab.sine(driver_mass=-1)
    with pytest.raises(ValueError, match=r"^driver_mass must be a finite number, got nan"):
        ridelab.sine(driver_mass=float("nan"))
    with pytest.raises(ValueError, match=r"^controller: "):
        ridelab.transmissibility(controller="nope")
    with pytest.raises(ValueError, match=r"^duration: sine\.duration_s"):
        ridelab.sine(duration=-1)
    with pytest.raises(ValueError, match=r"^sample_rate_hz: must be >= 4"):
        ridelab.spectrum("EM3", sample_rate_hz=10)
    with pytest.raises(ValueError, match=r"^c must be 4 finite numbers"):
        ridelab.surface(c=[1.0, 2.0])
    with pytest.raises(ValueError, match=r"^fields is for a damper commanded in kV/mm.*\(use voltages\)"):
        ridelab.damper_test(damper="mr-spencer", fields=[0, 1])
    with pytest.raises(ValueError, match=r"^seat_limit must be > 0, got -1"):
        ridelab.seat_test("EM3", seat_limit=-1)
    with pytest.raises(ValueError, match=r"^seeds must be a whole number from 1 to 9223372036854775807, got -1"):
        ridelab.compare(seeds=-1)
    with pytest.raises(ValueError, match=r"^vary: damper\.ce_ns_m needs bounds"):
        ridelab.optimize(vary={"damper.ce_ns_m": (5.0, 1.0)})


def test_arguments_that_are_not_finite_or_out_of_range_are_value_errors_naming_them():
    with pytest.raises(ValueError, match=r"^duration_s must be a finite number, got nan$"):
        ridelab.ride(duration_s=float("nan"))
    s = ridelab.Scenario()
    with pytest.raises(ValueError, match=r"^seat\.driver_mass_kg must be a finite number, got inf$"):
        s["seat.driver_mass_kg"] = float("inf")
    assert s["seat.driver_mass_kg"] == 50.0, "left unchanged"
    with pytest.raises(ValueError, match=r"^seed must be a whole number from 0 to 9223372036854775807, got 1180591620717411303424$"):
        ridelab.ride(duration_s=2, seed=2**70)
    with pytest.raises(ValueError, match=r"^seed must be .* got 18446744073709551615$"):
        ridelab.ride(duration_s=2, seed=2**64 - 1)
    assert ridelab.ride(duration_s=2, seed=2**63 - 2, history=False).summary["seed"] == 2**63 - 2, "exact, not rounded"
    with pytest.raises(ValueError, match=r"^seeds must be a whole number from 1 to .*, got -1$"):
        ridelab.sweep(grid={"damper.ce_ns_m": [400, 800]}, seeds=-1)
    with pytest.raises(ValueError, match=r"^controller must be a string, got 5$"):
        ridelab.ride(duration_s=2, controller=5)
    with pytest.raises(ValueError, match=r"^driver_masses must be a finite number, got inf$"):
        ridelab.compare(driver_masses=[50, float("inf")])
    assert ridelab.Scenario({"seat": {"driver_mass_kg": 60}})["seat.driver_mass_kg"] == 60
    with pytest.raises(ValueError, match=r"^compare: 20000 rides are 600100000000 ride-steps, beyond max_ride_steps 100000000000"):
        ridelab.compare(seeds=10000, duration_s=30000, controllers=["smc"], roads=["paved"], driver_masses=[50])


def test_a_refused_seat_block_step_leaves_the_block_as_it_was():
    block, twin = ridelab.SeatBlock(controller="smc"), ridelab.SeatBlock(controller="smc")
    for b in (block, twin):
        b.step(0.1, floor_m=0.01, floor_velocity_m_s=0.0)
    bad = [dict(floor_m=float("nan")), dict(floor_m=1e300), dict(floor_m=0.02, floor_velocity_m_s=float("inf")),
           dict(floor_velocity_m_s=-10.5)]
    for inputs in bad:
        with pytest.raises(ValueError, match="floor_"):
            block.step(1e-3, **inputs)
    with pytest.raises(ValueError, match=r"at most 1000000 internal steps"):
        block.step(1e9, floor_m=0.02)
    assert block.time_s == twin.time_s
    assert block.step(0.1) == twin.step(0.1), "the same state and held inputs as the twin that was never refused"


def test_ctrl_c_stops_one_long_ride_in_a_fresh_interpreter():
    script = (
        "import time, ridelab\n"
        "print('ready', flush=True)\n"
        "t0 = time.perf_counter()\n"
        "try:\n"
        "    ridelab.ride(duration_s=30000, history=False)\n"
        "    print('finished', flush=True)\n"
        "except KeyboardInterrupt:\n"
        "    print(f'interrupted {time.perf_counter() - t0:.3f}', flush=True)\n"
    )
    import sys
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    t_signal = time.perf_counter()
    out, err = child.communicate(timeout=60)
    assert out.startswith("interrupted"), f"stdout {out!r}, stderr {err[-2000:]!r}"
    assert time.perf_counter() - t_signal < 3.0, "stopped within about a second, not at the ride's end"
    assert "PanicException" not in err


def test_a_long_call_releases_the_gil():
    # While a ride computes in another thread, this thread keeps running Python: a call that held
    # the GIL would stop it for the whole ride (no timing is asserted, only that it ran at all).
    done = threading.Event()
    worker = threading.Thread(target=lambda: (ridelab.ride(road="paved", duration_s=600, history=False), done.set()))
    worker.start()
    time.sleep(0.005)  # let the worker enter the library
    spins = 0
    while not done.is_set():
        spins += 1
    worker.join()
    assert spins > 1000, f"this thread ran {spins} loop iterations during the ride"


def test_ctrl_c_stops_a_long_call():
    # Python's own SIGINT handler, whatever this process inherited (a background job ignores SIGINT).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.5, _thread.interrupt_main)
        timer.start()
        t0 = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            # Several seconds of work: 7 controllers × 2 roads × 2 masses × 10 seeds × 120 s.
            ridelab.compare(seeds=10, duration_s=120, threads=1)
        assert time.perf_counter() - t0 < 5
    finally:
        signal.signal(signal.SIGINT, previous)


def test_sweep_is_a_dataframe_of_the_command_lines_rows_with_parquet_units(tmp_path):
    grid = {"control.smc.k": [10, 100], "damper.ce_ns_m": np.linspace(400, 1600, 3)}
    pq = tmp_path / "sweep.parquet"
    df = ridelab.sweep(None, grid, controllers=["smc"], roads=["paved"], driver_masses=[50], seeds=2,
                       duration_s=4, parquet=pq)
    rows = cli("sweep", "--set", "control.smc.k=10,100", "--set", "damper.ce_ns_m=400:1600:3",
               "--controllers", "smc", "--roads", "paved", "--driver-masses", 50, "--seeds", 2, "--duration", 4)
    assert len(df) == 2 * 3 * 2
    assert list(df.columns[:3]) == ["control.smc.k", "damper.ce_ns_m", "controller"]
    assert df.to_dict("records") == rows["rows"]
    assert sorted(set(df["damper.ce_ns_m"])) == [400.0, 1000.0, 1600.0]
    pa = pytest.importorskip("pyarrow.parquet")
    table = pa.read_table(pq)
    assert table.to_pandas().to_dict("records") == df.to_dict("records")
    assert str(table.schema.field("seed").type) == "uint64" and str(table.schema.field("aw_m_s2").type) == "double"
    units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in table.schema}
    assert units["aw_m_s2"] == "m/s²" and units["damper.ce_ns_m"] == "N·s/m" and units["field_mean_kv_mm"] == "kV/mm"
    with pytest.raises(ValueError, match="control.smc.nope"):
        ridelab.sweep(None, {"control.smc.nope": [1]}, duration_s=1)


def test_optimize_parquet_is_its_evaluations_csv(tmp_path):
    pq = tmp_path / "evaluations.parquet"
    s = cli("optimize", "--vary", "control.lqr.force_ref_n=10:200", "--vary", "damper.ce_ns_m=300:1600",
            "--controllers", "lqr", "--roads", "paved", "--driver-masses", 65, "--duration", 4,
            "--particles", 4, "--generations", 2, "--out", tmp_path, "--parquet", pq)
    pa = pytest.importorskip("pyarrow.parquet")
    table = pa.read_table(pq)
    frame = table.to_pandas()
    from_csv = pd.read_csv(tmp_path / "optimize_evaluations.csv", keep_default_na=False)
    assert len(frame) == s["searches"][0]["evaluations"] == 1 + 4 * 3
    assert list(frame.columns) == list(from_csv.columns)
    for c in frame.columns:
        if frame[c].dtype.kind == "f":
            assert np.array_equal(frame[c].to_numpy(), from_csv[c].to_numpy(dtype=float), equal_nan=True), c
        else:
            assert frame[c].astype(str).tolist() == from_csv[c].astype(str).tolist(), c
    units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in table.schema}
    assert units["control.lqr.force_ref_n"] == "N" and units["aw_m_s2"] == "m/s²" and units["travel_rms_m"] == "m"
    assert str(table.schema.field("feasible").type) == "bool"
    assert json.loads(table.schema.metadata[b"ridelab.optimize"]) == s["search"]
    best = frame[frame["feasible"]].sort_values("objective").iloc[0]
    assert best["aw_m_s2"] == s["best"]["aw_m_s2"]


def test_optimize_is_the_command_lines_search(tmp_path):
    vary = {"control.lqr.force_ref_n": (10, 200), "damper.ce_ns_m": (300, 1600)}
    o = ridelab.optimize(None, vary, controllers=["lqr"], roads=["paved"], driver_masses=[65], duration_s=4,
                         particles=4, generations=2, front_points=1)
    s = cli("optimize", "--vary", "control.lqr.force_ref_n=10:200", "--vary", "damper.ce_ns_m=300:1600",
            "--controllers", "lqr", "--roads", "paved", "--driver-masses", 65, "--duration", 4,
            "--particles", 4, "--generations", 2, "--front-points", 1, "--out", tmp_path)
    ev = o.evaluations
    assert ev.astype(object).where(ev.notna(), None).to_dict("records") == s["rows"]  # JSON null: NaN here
    assert ev["search"].tolist().count(1) == 1 + 4 * 3 and ev["travel_limit_m"].isna().sum() == 1 + 4 * 3
    assert o.best == s["best"] and o.best["controller"] == "lqr"
    feasible = o.evaluations[o.evaluations["feasible"]]
    assert o.best["aw_m_s2"] == feasible["aw_m_s2"].min()
    from_csv = pd.read_csv(tmp_path / "optimize_evaluations.csv", keep_default_na=False)
    assert list(o.evaluations.columns) == list(from_csv.columns)
    assert "designs" in repr(o)
    with pytest.raises(ValueError, match="control.lqr.nope"):
        ridelab.optimize(None, {"control.lqr.nope": (0, 1)}, duration_s=1)


def test_the_kernels_give_the_same_rows():
    kw = dict(controllers=["passive", "lqr", "smc"], roads=["paved"], driver_masses=[50, 65], seeds=1,
              duration_s=3)
    auto = ridelab.compare(None, **kw)
    scalar = ridelab.compare(None, kernel="scalar", **kw)
    assert auto.to_dict("records") == scalar.to_dict("records")
    with pytest.raises(ValueError, match="kernel"):
        ridelab.compare(None, kernel="gpu", **kw)
