"""The arguments of ridelab's functions, checked before they reach Rust: a wrong type, a number
that is not finite or a whole number out of range raises ``ValueError`` naming the argument and
the value (Rust's conversions would raise ``OverflowError`` or ``TypeError`` without the name,
or a large seed would reach the scenario as an inexact float).

Each argument name has one kind wherever it appears (``seed`` is a seed in every function), so the
table below is the whole of it; ranges beyond the type's (a positive duration, a known controller)
are checked by the Rust side, whose errors name the argument too."""

import functools
import inspect
import math
import numbers

# A scenario's whole numbers are TOML integers (i64): the largest seed it can hold.
SEED_MAX = 2**63 - 1


def _text(name, v):
    if not isinstance(v, str):
        raise ValueError(f"{name} must be a string, got {v!r}")


def _number(name, v):
    if isinstance(v, (list, tuple)) or (hasattr(v, "shape") and getattr(v, "ndim", 0) > 0):
        for x in v:
            _number(name, x)
        return
    if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
        raise ValueError(f"{name} must be a finite number, got {v!r}")


def _whole(lo, hi):
    def check(name, v):
        if isinstance(v, bool) or not isinstance(v, numbers.Integral) or not lo <= v <= hi:
            raise ValueError(f"{name} must be a whole number from {lo} to {hi}, got {v!r}")
    return check


_WHOLE = _whole(0, SEED_MAX)

KINDS = {
    **dict.fromkeys(["controller", "road", "damper", "occupant", "model", "kind", "cls", "weighting", "name",
                     "objective", "kernel", "poles"], _text),
    **dict.fromkeys(["seed", "search_seed", "threads", "starts", "front_points"], _WHOLE),
    **dict.fromkeys(["seeds", "particles", "generations"], _whole(1, SEED_MAX)),
    **dict.fromkeys(["speed", "duration_s", "duration", "driver_mass", "mass", "amplitude", "freq", "freq_hz",
                     "fs", "dt", "highpass_hz", "segment_s", "min_coherence", "sample_rate_hz", "stroke_m",
                     "max_travel_rms_m", "seat_limit", "damping_limit", "fields", "voltages", "currents",
                     "speeds", "driver_masses", "max_ride_steps"], _number),
}


def check(name, value):
    """Checks one argument by its name's kind (None is always accepted: the scenario's value)."""
    kind = KINDS.get(name)
    if kind is not None and value is not None:
        kind(name, value)


def checked(f):
    """``f`` with its arguments checked by :data:`KINDS` before it runs."""
    sig = inspect.signature(f)

    @functools.wraps(f)
    def wrapper(*args, **kwargs):
        try:
            bound = sig.bind(*args, **kwargs)
        except TypeError as e:
            raise TypeError(f"{f.__name__}(): {e}") from None
        for name, value in bound.arguments.items():
            check(name, value)
        return f(*args, **kwargs)

    return wrapper
