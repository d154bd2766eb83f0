"""ridelab: semi-active seat suspensions of commercial vehicles, from Python.

The models, controllers and tests of Choi & Han, "Vibration Control of an ER Seat Suspension for
a Commercial Vehicle" (ASME JDSMC 125, 2003) and beyond, at the speed of the Rust library. Every
experiment is a function that returns what ``ridelab COMMAND --json`` prints, with arrays as
numpy arrays; ``compare`` and ``sweep`` return a pandas DataFrame, ``optimize`` its designs as one (``ridelab.dask.sweep`` the
same from a Dask cluster); ``SeatBlock`` is the seat one step at a
time for a vehicle model of your own.

Units are SI (m, s, kg, N) except the electric field, in kV/mm as in the paper; every name
carries its unit (``aw_m_s2``, ``field_kv_mm``). The GIL is released while Rust computes, so
threads scale; Ctrl-C stops a long call at its next ride or frequency; an invalid input raises
``ValueError`` naming the key and the value.

The user guide (``docs/guide`` in the repository, built by ``scripts/guide``) teaches the package in
its chapter "From Python and Jupyter"; its page "Python functions" is these docstrings, so
``help(ridelab.NAME)`` and the guide say the same.

>>> import ridelab
>>> s = ridelab.Scenario()
>>> s["seat.driver_mass_kg"] = 65
>>> r = ridelab.ride(s, controller="smc", road="paved", duration_s=10)
>>> round(r.summary["cushion"]["aw_m_s2"], 2) > 0
True
"""

import math as _math
from typing import Any, Dict, Iterable, Optional

import numpy as _np

from . import _core
from ._args import checked as _checked, check as _check, _number

__all__ = [
    "Scenario",
    "RideResult",
    "SeatBlock",
    "ride",
    "transmissibility",
    "sine",
    "damper_test",
    "occupant",
    "spectrum",
    "seat_test",
    "durability",
    "modes",
    "surface",
    "identify",
    "validate",
    "fit",
    "comfort",
    "weighting",
    "reproduce",
    "compare",
    "sweep",
    "optimize",
    "OptimizeResult",
]


def _arrays(v):
    """A report as the command's JSON reads: lists (and tuples) of numbers become numpy arrays,
    recursively, and a number that is not finite is None (JSON's null)."""
    if isinstance(v, dict):
        return {k: _arrays(x) for k, x in v.items()}
    if isinstance(v, float) and not _math.isfinite(v):
        return None
    if isinstance(v, (list, tuple)):
        v = [_arrays(x) for x in v]
        if v and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
            return _np.asarray(v, dtype=float)
        return v
    return v


class Scenario:
    """Every parameter of a run; ``Scenario()`` is the paper as printed.

    Keys are the dotted names of ``ridelab config`` (``"seat.driver_mass_kg"``, kg). Setting a
    key validates the whole scenario as a file would: a bad value raises ``ValueError`` naming
    the key and the value, and the scenario is left unchanged.
    """

    def __init__(self, toml=None):
        if isinstance(toml, dict):
            self._s = Scenario.from_dict(toml)._s
        elif toml is None or isinstance(toml, str):
            self._s = _core.Scenario(toml)
        else:
            raise ValueError(f"Scenario() takes TOML text, a dict or nothing, got {type(toml).__name__}")

    @classmethod
    def from_toml(cls, path) -> "Scenario":
        """A scenario file (keys left out take the paper's values); the files it names
        (``damper.table.file``) are found beside it when relative."""
        with open(path, encoding="utf-8") as f:
            s = cls.__new__(cls)
            s._s = _core.Scenario(f.read(), str(path))
            return s

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "Scenario":
        """From nested sections (``{"seat": {"driver_mass_kg": 65}}``) or dotted keys."""
        s = cls()
        for key, value in _flatten(d):
            s[key] = value
        return s

    def to_toml(self) -> str:
        """The complete scenario as TOML, every key commented with its unit and source."""
        return self._s.to_toml()

    def copy(self) -> "Scenario":
        """An independent copy."""
        c = Scenario.__new__(Scenario)
        c._s = self._s.copy()
        return c

    def __getitem__(self, key: str):
        return self._s.get(key)

    def __setitem__(self, key: str, value) -> None:
        if isinstance(value, _np.generic):
            value = value.item()
        self._s.set(key, value)

    def __repr__(self) -> str:
        return "Scenario(driver {} kg, controller {}, road {})".format(
            self["seat.driver_mass_kg"], self["control.controller"], self["ride.road"]
        )


def _flatten(d, prefix=""):
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            yield from _flatten(v, key + ".")
        else:
            yield key, v


def _scenario(scenario) -> Scenario:
    if scenario is None:
        return Scenario()
    if isinstance(scenario, Scenario):
        return scenario.copy()
    if isinstance(scenario, dict):
        return Scenario.from_dict(scenario)
    raise TypeError(f"scenario must be a ridelab.Scenario, a dict or None, got {type(scenario).__name__}")


class RideResult:
    """One ride: ``summary`` (the dict ``ridelab ride --json`` prints), ``history`` (every step's
    time histories as numpy arrays: ``time_s``, ``road_front_m``, ``floor_m``, ``q2_m``,
    ``travel_m``, ``cushion_accel_m_s2``, ``floor_accel_m_s2`` and the damper's command,
    ``field_kv_mm`` for ER, ``coil_voltage_v`` for MR) and ``psd``
    (the cushion acceleration's Welch PSD: ``freq_hz``, ``density_m2_s4_hz``)."""

    def __init__(self, summary, history, psd):
        self.summary = summary
        self.history = history
        self.psd = psd

    def __repr__(self) -> str:
        s = self.summary
        return f"RideResult({s['controller']}, {s['road']['spec']}, a_w {s['cushion']['aw_m_s2']:.4f} m/s²)"


def _names(f):
    """Fills the registries' names into ``f``'s docstring (``{dampers}``, ``{occupants}``,
    ``{controllers}``): the lists come from the Rust side's registries, not from this file."""
    for field, names in [("dampers", _core.DAMPERS), ("occupants", _core.OCCUPANTS),
                         ("controllers", _core.CONTROLLERS)]:
        f.__doc__ = f.__doc__.replace("{" + field + "}", ", ".join(f'``"{n}"``' for n in names))
    return f


@_names
@_checked
def ride(scenario=None, controller=None, road=None, speed=None, duration_s=None, seed=None,
         driver_mass=None, history=True, prediction=False, damper=None, occupant=None) -> RideResult:
    """The truck with the seat over a road, judged by ISO 2631 (the paper's Fig. 11).

    ``None`` keeps the scenario's value. ``road`` as ``ridelab ride --road`` (``"asphalt"``,
    ``"paved"``, ``"iso8608:C"``, ``"bump:0.05:0.5"``, …; a new road takes its preset's speed
    unless ``speed`` in m/s is given), ``duration_s`` the evaluated time (s), ``driver_mass`` in kg.
    ``prediction=True`` adds ``passive_prediction_rms_m_s2`` to the summary (the passive seat's
    r.m.s. from its frequency response, about 40 ms of work whatever the ride's length), as
    ``ridelab ride --prediction``.
    ``damper`` ({dampers}) and ``occupant`` ({occupants}) set ``damper.model`` and
    ``seat.occupant``; ``controller`` is one of {controllers}.
    """
    summary, hist, psd = _core.ride(_scenario(scenario)._s, controller, road, speed, duration_s, seed, driver_mass,
                                    bool(history), bool(prediction), damper, occupant)
    return RideResult(summary, dict(hist) if history else {}, dict(psd))


@_checked
def transmissibility(scenario=None, controller=None, driver_mass=None, amplitude=None):
    """Stepped-sine transmissibility, passive and ``controller`` (Fig. 6); ``amplitude`` in m."""
    return _arrays(_core.transmissibility(_scenario(scenario)._s, controller, driver_mass, amplitude))


@_checked
def sine(scenario=None, controller=None, driver_mass=None, freq=None, amplitude=None, duration=None):
    """The response to a platform sine (Fig. 7): ``freq`` Hz, ``amplitude`` m, ``duration`` s."""
    return _arrays(_core.sine(_scenario(scenario)._s, controller, driver_mass, freq, amplitude, duration))


@_checked
def damper_test(scenario=None, damper=None, fields=None, voltages=None, freq=None, amplitude=None,
                currents=None):
    """The damper's characterisation: force against displacement and velocity (Fig. 2b), and the
    force range of each command level (``levels``). ``damper`` names the model; ``fields``
    (kV/mm, ER), ``voltages`` (V, MR) or ``currents`` (A, a dyno table's ``current_a``) and
    ``freq`` (Hz) are lists, ``amplitude`` in m."""
    lists = [None if v is None else [float(x) for x in v] for v in (fields, voltages, freq)]
    currents = None if currents is None else [float(x) for x in currents]
    return _arrays(_core.damper_test(_scenario(scenario)._s, damper, *lists, amplitude, currents))


@_checked
def occupant(model=None, scenario=None, mass=None, points=None):
    """An occupant model alone on a rigid seat: apparent mass and seat-to-head transmissibility over
    0.2-20 Hz (``points`` arrays under ``points``), with its published masses unless ``mass`` (kg)
    scales it. The four-DOF models' values are unverified (``"unverified": True``)."""
    return _arrays(_core.occupant(_scenario(scenario)._s, model, mass, points))


@_checked
def spectrum(cls: str, duration_s=None, seed=None, sample_rate_hz=None, stroke_m=None):
    """An input class of the seat-test standards (``"EM1"``..``"EM9"`` of EN ISO 7096, ``"IT1"``..``"IT4"``
    of EN 13490, ``"AG1"``..``"AG3"`` of BS ISO 5007): the target PSD's peak, the band r.m.s. target,
    a_w with Wk, whether G0 meets the target (``g0_consistent``; EM7's does not) and a seeded test
    signal's measured values under ``signal``, checked against the rig's total ``stroke_m``."""
    return _arrays(_core.spectrum(cls, duration_s, seed, sample_rate_hz, stroke_m))


@_checked
def seat_test(cls: str, scenario=None, controller=None, occupant=None, damper=None, driver_mass=None,
              duration_s=None, seed=None, seat_limit=None, damping_limit=None):
    """The laboratory seat test: SEAT (ISO 10326-1) on the class's input for the light and heavy test
    persons (or one ``driver_mass`` in kg), three seeded runs each, beside the passive seat and the
    linear prediction; and the damping test at resonance with a 75 kg inert mass (ISO 7096 5.5).
    ``seat_limit`` / ``damping_limit`` give ``acceptance`` its pass/fail."""
    return _arrays(_core.seat_test(_scenario(scenario)._s, cls, controller, occupant, damper, driver_mass,
                                   duration_s, seed, seat_limit, damping_limit))


@_checked
def durability(scenario=None, controller=None, driver_mass=None, duration=None):
    """The long resonance excitation while the fluid heats (Fig. 8); ``duration`` in s."""
    return _arrays(_core.durability(_scenario(scenario)._s, controller, driver_mass, duration))


@_checked
def modes(scenario=None, driver_mass=None):
    """Natural frequencies, damping ratios and the passive transmissibility peak."""
    return _arrays(_core.modes(_scenario(scenario)._s, driver_mass))


@_checked
def surface(scenario=None, poles=None, c=None, design_surface=False, driver_mass=None):
    """The sliding surface: designed C against the printed one and their poles (Eqs. 14-17).

    ``poles`` like ``"-10+10i,-10-10i,-60"``; ``c`` four numbers."""
    if c is not None:
        c = [float(x) for x in c]
    return _arrays(_core.surface(_scenario(scenario)._s, poles, c, bool(design_surface), driver_mass))


@_checked
def identify(kind: str, data, scenario=None, freq_hz=None):
    """Model parameters from measurements (Sections 2.1, 4.1): ``kind`` is ``fluid``, ``spring``,
    ``cushion`` or ``damper``; ``data`` a dict of arrays or a DataFrame with the columns of
    ``ridelab identify`` (``time_s``, ``displacement_m``, ``force_n``, …)."""
    columns = {str(k): _np.asarray(data[k], dtype=float).tolist() for k in data}
    return _arrays(_core.identify(_scenario(scenario)._s, kind, columns, freq_hz))


@_checked
def validate(data, scenario=None, controller=None, driver_mass=None, highpass_hz=None, segment_s=None,
             min_coherence=None):
    """The scenario's seat against a measured seat test, as ``ridelab validate MEASURED.csv``.

    ``data`` is a dict of arrays or a DataFrame with ``time_s`` (uniform, s), ``floor_accel_m_s2`` and
    ``cushion_accel_m_s2`` (m/s²), and optionally ``floor_m`` (used instead of integrating the floor
    acceleration), ``travel_m`` and the damper's command column (``field_kv_mm``, ``current_a``, …),
    which is then replayed instead of the controller. Returns the command's ``--json`` summary
    (``transmissibility`` with ``freq_hz``, ``measured``, ``predicted``, their phases, ``coherence``
    and ``scored``; ``seat_value``; ``cushion``; ``nrmse``; ``correlation``), numbers as numpy
    arrays, with ``psd`` (the cushion PSDs) and ``time`` (the signals compared, in the band) beside
    it as pandas DataFrames when pandas is installed (dicts of arrays otherwise)."""
    columns = {str(k): _np.asarray(data[k], dtype=float).tolist() for k in data}
    r = _arrays(_core.validate(_scenario(scenario)._s, columns, controller, driver_mass, highpass_hz, segment_s,
                               min_coherence))
    try:
        import pandas as pd
    except ImportError:
        return r
    for k in ("psd", "time"):
        r[k] = pd.DataFrame(r[k])
    return r


@_checked
def fit(data, fit, scenario=None, controller=None, driver_mass=None, objective="transmissibility", starts=0, seed=1,
        highpass_hz=None, segment_s=None, min_coherence=None):
    """Scenario keys fitted to a measured seat test, as ``ridelab fit MEASURED.csv --fit KEY=LO:HI …``.

    ``data`` as for :func:`validate`; ``fit`` maps each key to its bounds, ``{"seat.friction.force_n":
    (0, 150), "damper.ce_ns_m": (500, 2500)}``, each started from the scenario's value. ``objective`` is
    ``"transmissibility"`` (the complex H1 at the coherent bins, inverse-variance weighted) or ``"time"``;
    ``starts`` more starts from a Latin hypercube seeded by ``seed``. Returns the command's ``--json``
    summary (``params``: key, value, stderr, start, lo, hi, at_bound, identifiable; ``correlation``;
    ``residual_before``, ``residual_after``; …) with ``scenario``, the fitted :class:`Scenario`, and
    ``table``, the params as a pandas DataFrame when pandas is installed."""
    columns = {str(k): _np.asarray(data[k], dtype=float).tolist() for k in data}
    keys = [(str(k), float(lo), float(hi)) for k, (lo, hi) in fit.items()]
    summary, fitted = _core.fit(_scenario(scenario)._s, columns, keys, controller, driver_mass, highpass_hz,
                                segment_s, min_coherence, objective, int(starts), int(seed))
    r = _arrays(summary)
    s = Scenario.__new__(Scenario)
    s._s = fitted
    r["scenario"] = s
    try:
        import pandas as pd
    except ImportError:
        return r
    r["table"] = pd.DataFrame(r["params"])
    return r


@_checked
def comfort(accel, fs, weighting: str = "Wk"):
    """ISO 2631-1 of one acceleration (m/s²) sampled at ``fs`` Hz: a_w, MTVV, VDV, crest factor."""
    a = _np.require(_np.asarray(accel, dtype=_np.float64), _np.float64, ["C", "A"])
    return _core.comfort_eval(a, float(fs), weighting)


@_checked
def weighting(name: str, freqs):
    """|W(f)| of the ISO 2631 weighting ``name`` (Wk, Wd, Wf, Wc, We, Wj, Wb) at ``freqs`` Hz."""
    f = _np.require(_np.asarray(freqs, dtype=_np.float64), _np.float64, ["C", "A"])
    return _core.weighting_factors(name, f)


@_checked
def reproduce(out_dir, quick: bool = True, scenario=None):
    """The whole paper into ``out_dir`` (every figure, the audit, report.html); returns the summary."""
    return _arrays(_core.reproduce(_scenario(scenario)._s, str(out_dir), bool(quick)))


def _axes(grid):
    """The sweep's axes as the Rust side takes them: (key, values) in the dict's order."""
    axes = []
    for key, values in (grid or {}).items():
        if isinstance(values, (int, float, _np.number)):
            values = [values]
        axes.append((str(key), [float(v) for v in values]))
    return axes


def _grid(controllers, roads, speeds, driver_masses):
    """The grid's lists as the Rust side takes them (None: the command line's default)."""
    def strings(v):
        return None if v is None else [str(x) for x in v]

    def numbers(v):
        return None if v is None else [float(x) for x in v]

    return strings(controllers), strings(roads), numbers(speeds), numbers(driver_masses)


@_checked
def compare(scenario=None, controllers: Optional[Iterable[str]] = None, roads: Optional[Iterable[str]] = None,
            speeds=None, driver_masses=None, seeds: int = 2, duration_s: float = 60.0, threads: Optional[int] = None,
            kernel: str = "auto", max_ride_steps: Optional[float] = None):
    """Controllers over a grid of roads, speeds (m/s; 0 = the preset's), driver masses (kg) and
    seeds, in parallel: a pandas DataFrame with a row per ride, named as ``ridelab compare``'s rows
    (``aw_m_s2``, ``aw_rel_passive``, …). ``threads`` None or 0 = all cores. ``kernel`` as
    ``compare --kernel``: ``"auto"`` (the batched SIMD kernel where it covers a cell), ``"scalar"``,
    or one instruction set (``"avx512"``, ``"avx2"``, ``"portable"``); the rows are the same on every
    path. The grid's ride-steps are counted first and printed with an estimate of their time;
    beyond ``max_ride_steps`` (default 1e11) the call is refused before any ride."""
    import pandas as pd

    rows = _core.compare(_scenario(scenario)._s, *_grid(controllers, roads, speeds, driver_masses), int(seeds),
                         float(duration_s), threads, str(kernel), max_ride_steps=max_ride_steps)
    return pd.DataFrame(rows)


@_checked
def sweep(scenario=None, grid: Optional[Dict[str, Iterable[float]]] = None, controllers=None, roads=None,
          speeds=None, driver_masses=None, seeds: int = 2, duration_s: float = 60.0,
          threads: Optional[int] = None, parquet=None, shard=None, kernel: str = "auto",
          max_ride_steps: Optional[float] = None):
    """``ridelab sweep``: the compare grid at every combination of ``grid``'s values, ``grid`` a
    dict from scenario key to a list of values (``{"control.smc.k": [10, 35, 100],
    "damper.ce_ns_m": numpy.linspace(400, 1600, 7)}``; the first key outermost). A pandas
    DataFrame with a row per ride: the grid's keys, ``controller``, ``road``, ``speed_m_s``,
    ``driver_mass_kg``, ``seed`` and the metrics as the CLI's rows (``aw_m_s2``,
    ``aw_rel_passive``, …). ``parquet`` also writes the rows as Parquet (units in the fields'
    metadata); ``shard=(i, n)`` runs part i of n (see :func:`ridelab.dask.sweep`); ``kernel`` and
    ``max_ride_steps`` as in :func:`compare`."""
    import pandas as pd

    rows = _core.sweep(_scenario(scenario)._s, _axes(grid), *_grid(controllers, roads, speeds, driver_masses), int(seeds),
                       float(duration_s), threads, None if parquet is None else str(parquet),
                       None if shard is None else tuple(int(x) for x in shard), str(kernel),
                       max_ride_steps=max_ride_steps)
    return pd.DataFrame(rows)


class OptimizeResult:
    """What :func:`optimize` found: ``summary`` (what ``ridelab optimize --json`` prints: the best
    feasible design, each controller's search with its scenario design, passive reference and
    Pareto front), ``best`` (the best feasible design as a dict, None if none was feasible) and
    ``evaluations`` (a pandas DataFrame with a row per design evaluated: ``controller``,
    ``evaluation``, ``origin``, ``generation``, the varied keys, ``aw_m_s2``, ``travel_rms_m``,
    ``end_stop_hits``, ``aw_rel_passive``, ``feasible``, ``objective``, ``error``, ``search``,
    ``travel_limit_m``: the columns of ``optimize_evaluations.csv``)."""

    def __init__(self, summary, evaluations):
        self.summary = summary
        self.best = summary.get("best")
        self.evaluations = evaluations

    def __repr__(self) -> str:
        best = self.best
        what = "no feasible design" if best is None else "best a_w {:.4f} m/s² ({})".format(
            best["aw_m_s2"], best["controller"])
        return "OptimizeResult({} designs, {})".format(len(self.evaluations), what)


# The columns of ``optimize_evaluations.csv`` after the varied keys, in its order.
_OPTIMIZE_METRICS = ["aw_m_s2", "travel_rms_m", "end_stop_hits", "aw_rel_passive", "feasible", "objective",
                     "error", "search", "travel_limit_m"]


@_checked
def optimize(scenario=None, vary: Optional[Dict[str, Any]] = None, controllers=None, roads=None, speeds=None,
             driver_masses=None, seeds: int = 1, duration_s: float = 30.0,
             max_travel_rms_m: Optional[float] = None, particles: int = 16, generations: int = 10,
             search_seed: int = 1, front_points: int = 0, threads: Optional[int] = None, kernel: str = "auto",
             parquet=None, emit_toml=None, max_ride_steps: Optional[float] = None) -> OptimizeResult:
    """``ridelab optimize``: for each controller, the design of the ``vary`` keys (a dict from a
    scenario key to its bounds ``(lo, hi)``, e.g. ``{"damper.ce_ns_m": (100, 1600),
    "control.skyhook.c_sky_ns_m": (0, 5000)}``) with the lowest mean cushion a_w over the grid
    (controllers default ``["skyhook"]``, roads ``["paved"]``, driver masses ``[50, 65]``; the same
    road seeds for every design), feasible with no end-stop hit and travel r.m.s. within
    ``max_travel_rms_m``; found by a seeded particle swarm. ``front_points`` more searches under
    travel limits fill in the Pareto front (``--front-points``). ``parquet`` writes every
    evaluation as Parquet, ``emit_toml`` the best design as a scenario file; ``max_ride_steps`` as
    in :func:`compare`."""
    import pandas as pd

    if not vary:
        raise ValueError("vary must name at least one scenario key with its bounds (lo, hi)")
    bounds = []
    for key, b in vary.items():
        lo, hi = b
        bounds.append((str(key), (float(lo), float(hi))))
    out = _core.optimize(_scenario(scenario)._s, bounds, *_grid(controllers, roads, speeds, driver_masses), int(seeds),
                         float(duration_s), None if max_travel_rms_m is None else float(max_travel_rms_m),
                         int(particles), int(generations), int(search_seed), int(front_points), threads, str(kernel),
                         None if parquet is None else str(parquet), None if emit_toml is None else str(emit_toml),
                         max_ride_steps=max_ride_steps)
    frame = pd.DataFrame(out.pop("rows"))
    order = ["controller", "evaluation", "origin", "generation", *vary, *_OPTIMIZE_METRICS]
    frame = frame[[c for c in order if c in frame] + [c for c in frame if c not in order]]
    return OptimizeResult(out, frame)


class SeatBlock:
    """The seat (ER damper, driver, controller, semi-active stage) as a co-simulation block, for a
    vehicle model of your own one step at a time. Inputs (``floor_m``, ``floor_velocity_m_s``) are
    held over each step; ``step(dt, floor_m=…, floor_velocity_m_s=…)`` returns the outputs
    (``q1_m``, ``q2_m``, ``travel_m``, ``cushion_accel_m_s2``, ``damper_force_n``, ``demand_n``,
    ``field_kv_mm``) at the step's end; ``dt`` must be a whole multiple of ``sim.dt_s``."""

    def __init__(self, scenario=None, controller: str = "smc"):
        _check("controller", controller)
        self._block = _core.SeatBlock(_scenario(scenario)._s, controller)

    @property
    def inputs(self):
        """The input names."""
        return self._block.inputs

    @property
    def outputs(self):
        """The output names."""
        return self._block.outputs

    @property
    def time_s(self) -> float:
        """The block's time, s."""
        return self._block.time_s

    def step(self, dt: float, **inputs) -> Dict[str, float]:
        """Sets ``inputs`` (held from now), advances ``dt`` s, returns the outputs. An input that
        is not finite or beyond its bound (|floor_m| ≤ 1 m, |floor_velocity_m_s| ≤ 10 m/s) or a
        ``dt`` beyond 10⁶ internal steps raises ``ValueError`` and leaves the block as it was."""
        _check("dt", dt)
        for k, v in inputs.items():
            _number(k, v)
        return self._block.step(float(dt), **{k: float(v) for k, v in inputs.items()})

    def reset(self) -> None:
        """Back to rest at t = 0 with the inputs at zero."""
        self._block.reset()
