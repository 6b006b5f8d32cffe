"""Nasty scalars in every numeric argument: each call returns or raises ValueError with a
one-line message — never a panic (pyo3's PanicException is a BaseException, which would fail
the test), a hang or another exception type."""

from __future__ import annotations

import itertools
from typing import Any, Callable, List

import numpy as np
import pytest

import cableride

NASTY = [float("nan"), float("inf"), -float("inf"), 0.0, -1.0, 5e-324, 1e-300, 1e300]

ZV = cableride.shaper("zv", frequency_hz=0.5)

# (name, function of the numeric arguments, the arguments' ordinary values)
CASES: List[tuple[str, Callable[..., Any], List[float]]] = [
    ("shaper zvd", lambda f, z, v: cableride.shaper("zvd", frequency_hz=f, damping=z, vtol=v), [0.5, 0.01, 0.05]),
    ("shaper ei", lambda f, z, v: cableride.shaper("ei", frequency_hz=f, damping=z, vtol=v), [0.5, 0.01, 0.05]),
    ("shaper si", lambda lo, hi, z: cableride.shaper("si", band_hz=(lo, hi), damping=z), [0.4, 0.55, 0.0]),
    ("custom", lambda t, a: cableride.shaper("custom", times_s=[0.0, t], amplitudes=[a, 1.0 - a]), [1.0, 0.5]),
    ("residual_vibration", lambda f, z: cableride.residual_vibration(ZV, [f], z), [0.5, 0.0]),
    ("sensitivity_curve", lambda a, b: ZV.sensitivity_curve(a, b, 11), [0.2, 0.8]),
    ("shape_samples", lambda dt, x: ZV.shape_samples(dt, np.array([x, 1.0])), [0.01, 0.0]),
    ("streaming", lambda dt, x0: cableride.StreamingFilter(ZV, dt, x0).process(np.ones(3)), [0.01, 0.0]),
    ("recommend", lambda lo, hi, v: cableride.recommend((lo, hi), vtol=v), [0.4, 0.55, 0.05]),
    ("bang_coast_bang", lambda d, v, a: cableride.bang_coast_bang(d, v, a), [3.0, 0.3, 1.0]),
    ("catenary span/sag", lambda s, d: cableride.Catenary.from_span_sag(s, d).y(np.array([1.0])), [100.0, 2.0]),
    ("catenary inclined", lambda s, h, l: cableride.Catenary.inclined_from_span_length(s, h, l), [100.0, 5.0, 102.0]),
    ("catenary tension", lambda x, w: cableride.Catenary.from_span_sag(100.0, 2.0).tension_n(np.array([x]), w), [10.0, 5.0]),
    ("cable beam", lambda speed, mass: cableride.cable_response("beam", speed=speed, load_mass=mass), [0.3, 90.0]),
    ("cable static", lambda x, mass: cableride.cable_static(load_position=x, load_mass=mass), [0.5, 90.0]),
    ("cable modes", lambda sag: cableride.cable_modes(sag=sag), [2.39]),
    ("simulate", lambda v, a: cableride.simulate(**{"command.max_velocity": v, "command.max_acceleration": a}), [0.3, 1.0]),
    ("simulate robot", lambda m, z: cableride.simulate(**{"robot.m_act": m, "robot.damping_ratio": z}), [10.0, 0.0]),
    ("sweep", lambda d: cableride.sweep(axes={"command.distance": [d]}), [2.0]),
    ("plan", lambda lo, r: cableride.plan((lo, 0.52), residual_deg=r, verify=False), [0.43, 0.5]),
    ("modes", lambda x, m: cableride.modes(at_x=x, count=2, overrides={"robot.m_act": m, "cable.segments": 20}), [100.0, 25.0]),
]


@pytest.mark.parametrize("name, f, ordinary", CASES, ids=[c[0] for c in CASES])
def test_nasty_scalars_never_panic(name: str, f: Callable[..., Any], ordinary: List[float]) -> None:
    f(*ordinary)  # the ordinary call works
    for position, value in itertools.product(range(len(ordinary)), NASTY):
        args = list(ordinary)
        args[position] = value
        try:
            f(*args)
        except ValueError as e:
            message = str(e)
            assert message and "\n" not in message, (name, args, message)
