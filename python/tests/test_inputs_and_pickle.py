"""Bad inputs give ValueError with the library's message (never a crash); results and
scenarios pickle."""

from __future__ import annotations

import pickle
from typing import Any, Callable

import numpy as np
import pytest

import cableride
from conftest import Cli

ZV = cableride.shaper("zv", frequency_hz=0.4747)
CAT = cableride.Catenary.from_span_sag(137.1, 2.5)

BAD_ARRAYS = [
    ("complex", np.array([1.0 + 1j, 0.5])),
    ("strings", np.array(["a", "b"])),
    ("objects", np.array([object(), 1.0], dtype=object)),
    ("2-D", np.ones((2, 3))),
    ("empty", np.array([], dtype=float)),
    ("datetime", np.array(["2026-01-01"], dtype="datetime64[D]")),
]

ARRAY_FUNCTIONS: list[tuple[str, Callable[[Any], Any]]] = [
    ("residual_vibration", lambda a: cableride.residual_vibration(ZV, a)),
    ("catenary y", lambda a: CAT.y(cableride._float_array("x_m", a))),
    ("identify", lambda a: cableride.identify(a, a)),
    ("identify_spectrum", lambda a: cableride.identify_spectrum(a, a)),
    ("custom shaper", lambda a: cableride.shaper("custom", times_s=a, amplitudes=a)),
    ("command_from_steps", lambda a: cableride.command_from_steps(a, a)),
]


@pytest.mark.parametrize("fname, f", ARRAY_FUNCTIONS, ids=[n for n, _ in ARRAY_FUNCTIONS])
@pytest.mark.parametrize("bad, arr", BAD_ARRAYS, ids=[n for n, _ in BAD_ARRAYS])
def test_bad_arrays_are_value_errors(fname: str, f: Callable[[Any], Any], bad: str, arr: Any) -> None:
    with pytest.raises(ValueError):
        f(arr)


def test_integer_and_float32_arrays_are_accepted() -> None:
    f64 = cableride.residual_vibration(ZV, np.array([0.4, 0.5]))
    assert cableride.residual_vibration(ZV, np.array([0.4, 0.5], dtype=np.float32)).shape == (2,)
    assert cableride.residual_vibration(ZV, [0.4, 0.5]).tolist() == f64.tolist()
    # A strided view is copied to contiguous memory, not misread.
    wide = np.array([0.4, 9.0, 0.5, 9.0])[::2]
    assert cableride.residual_vibration(ZV, wide).tolist() == f64.tolist()


@pytest.mark.parametrize("value, needle", [
    (np.nan, "frequency_hz[1]: frequency_hz = NaN Hz is outside"),
    (-1.0, "frequency_hz[1]: frequency_hz = -1 Hz is outside (0, ∞)"),
    (np.inf, "frequency_hz[1]: frequency_hz = inf Hz is outside"),
])
def test_out_of_range_frequencies_name_the_element(value: float, needle: str) -> None:
    with pytest.raises(ValueError) as e:
        cableride.residual_vibration(ZV, np.array([0.4, value]))
    assert str(e.value).startswith(needle.split(" is outside")[0]), str(e.value)


def test_nan_in_x_and_samples() -> None:
    with pytest.raises(ValueError, match=r"x_m\[1\] = NaN m is not finite"):
        CAT.y(np.array([1.0, np.nan]))
    with pytest.raises(ValueError, match=r"samples\[0\] = inf is not finite"):
        ZV.shape_samples(0.01, np.array([np.inf, 1.0]))
    f = cableride.StreamingFilter(ZV, 0.01)
    with pytest.raises(ValueError, match="not finite"):
        f.process(np.array([np.nan]))


@pytest.mark.parametrize("args, call", [
    (["shaper", "zv", "--frequency-hz", "-2"], lambda: cableride.shaper("zv", frequency_hz=-2)),
    (["shaper", "ei", "--frequency-hz", "0.5", "--damping", "1.5"],
     lambda: cableride.shaper("ei", frequency_hz=0.5, damping=1.5)),
    (["shaper", "si", "--band-hz", "0.6", "0.4"], lambda: cableride.shaper("si", band_hz=(0.6, 0.4))),
    (["shaper", "recommend", "--band-hz", "0", "0.4"], lambda: cableride.recommend((0.0, 0.4))),
    (["catenary", "--span", "-5", "--sag", "1"], lambda: cableride.Catenary.from_span_sag(-5.0, 1.0)),
    (["simulate", "--set", "command.max_velocity=-1"],
     lambda: cableride.simulate(**{"command.max_velocity": -1.0})),
    (["simulate", "--set", "command.nonsense=1"], lambda: cableride.simulate(command__nonsense=1)),
    (["simulate", "--set", "shaper.kind=xyz"], lambda: cableride.simulate(shaper__kind="xyz")),
    (["sweep", "--axis", "command.bogus=1,2"], lambda: cableride.sweep(axes={"command.bogus": [1.0, 2.0]})),
    (["sweep", "--axis", "command.distance=3:2:0.1"], lambda: cableride.sweep(axes={"command.distance": "3:2:0.1"})),
])
def test_errors_carry_the_library_message(cli: Cli, args: list[str], call: Callable[[], Any]) -> None:
    """The Python message is the library's: the parameter, value and range, as the CLI's
    first stderr line says it (the CLI renames library names to its flags, so compare the
    value and range part)."""
    cli_line = cli.error(*args)
    with pytest.raises(ValueError) as e:
        call()
    msg = " ".join(str(e.value).split())
    assert msg and "\n" not in str(e.value)
    # The CLI names its flag (--damping, --set KEY) where the library names its parameter;
    # the value and the allowed range after " = " are the library's, the same in both.
    line = cli_line.removeprefix("error: ")
    tail = line.split(" = ", 1)[1] if " = " in line else line.rsplit(": ", 1)[-1]
    tail = " ".join(tail.split())
    assert tail in msg, (cli_line, msg)


def test_other_bad_calls() -> None:
    with pytest.raises(ValueError, match="threads = 0 is outside"):
        cableride.sweep(axes={"command.distance": [2.0]}, threads=0)
    with pytest.raises(ValueError, match="at least one axis"):
        cableride.sweep()
    with pytest.raises(ValueError, match="needs frequency_hz"):
        cableride.shaper("zv")
    with pytest.raises(ValueError, match="not a cable model"):
        cableride.cable_response("nope")
    with pytest.raises(ValueError, match="unknown case parameter"):
        cableride.cable_response("beam", spam=1.0)
    with pytest.raises(ValueError, match="scenario /nonexistent.toml"):
        cableride.simulate("/nonexistent.toml")
    with pytest.raises(ValueError, match="axis command.distance: shape"):
        cableride.sweep(axes={"command.distance": np.ones((2, 2))})


def test_bad_toml_names_file_and_line(tmp_path: Any) -> None:
    p = tmp_path / "bad.toml"
    p.write_text("[command]\nmax_velocity = 'fast'\n")
    with pytest.raises(ValueError, match=r"in scenario .*bad.toml: .*line 2"):
        cableride.simulate(str(p))


# ------------------------------------------------------------------------------ pickling


def roundtrip(x: Any) -> Any:
    return pickle.loads(pickle.dumps(x, protocol=pickle.HIGHEST_PROTOCOL))


@pytest.mark.parametrize("s", [
    cableride.shaper("ei", frequency_hz=0.47, damping=0.02, vtol=0.03),
    cableride.shaper("si", band_hz=(0.4, 0.55)),
    cableride.shaper("custom", times_s=[0.0, 1.0], amplitudes=[0.5, 0.5]),
])
def test_shaper_pickles(s: cableride.Shaper) -> None:
    t = roundtrip(s)
    assert (t.kind, t.duration_s, t.damping) == (s.kind, s.duration_s, s.damping)
    assert np.array_equal(t.frequency_hz, s.frequency_hz, equal_nan=True)
    assert t.times_s.tolist() == s.times_s.tolist() and t.amplitudes.tolist() == s.amplitudes.tolist()


def test_objects_and_results_pickle() -> None:
    c = roundtrip(CAT)
    assert (c.a_m, c.b, c.c_m) == (CAT.a_m, CAT.b, CAT.c_m)
    m = cableride.bang_coast_bang(3.0, 0.3, 1.0).shaped(ZV)
    assert roundtrip(m).step_times_s.tolist() == m.step_times_s.tolist()
    sc = cableride.Scenario({"command": {"max_velocity": 0.4}}, shaper__kind="zvd")
    assert roundtrip(sc) == sc and roundtrip(sc).to_toml() == sc.to_toml()
    r = cableride.simulate(sc, **{"solver.sample_interval": 0.05})
    r2 = roundtrip(r)
    assert r2.runs[1].residual_amplitude_deg == r.runs[1].residual_amplitude_deg
    assert r2.runs[1].theta_deg is not None and r.runs[1].theta_deg is not None
    assert r2.runs[1].theta_deg.tolist() == r.runs[1].theta_deg.tolist()
    rec = cableride.recommend((0.4, 0.55))
    assert roundtrip(rec)[0].shaper.times_s.tolist() == rec[0].shaper.times_s.tolist()
    df = cableride.sweep(sc, axes={"command.distance": [2.0, 2.5]})
    assert roundtrip(df).equals(df)


def test_scenario_forms_agree(tmp_path: Any) -> None:
    nested = cableride.simulate({"command": {"max_velocity": 0.4}, "shaper": {"kind": "zvd"}})
    dotted = cableride.simulate(**{"command.max_velocity": 0.4, "shaper.kind": "zvd"})
    dunder = cableride.simulate(command__max_velocity=0.4, shaper__kind="zvd")
    p = tmp_path / "s.toml"
    p.write_text('[command]\nmax_velocity = 0.4\n\n[shaper]\nkind = "zvd"\n')
    path = cableride.simulate(p)
    text = cableride.simulate(cableride.Scenario.from_toml(p.read_text()))
    values = {r.runs[1].residual_amplitude_deg for r in (nested, dotted, dunder, path, text)}
    assert len(values) == 1


def test_reprs_name_what_was_built() -> None:
    # The catenary's repr is the constructor call: evaluating it rebuilds the same curve.
    c = cableride.Catenary.inclined_from_span_sag(100.0, 5.0, 2.0)
    rebuilt = eval(repr(c), {"Catenary": cableride.Catenary})
    x = np.linspace(0.0, 100.0, 11)
    assert np.array_equal(rebuilt.y(x), c.y(x))
    # (non-integer values, which Rust and Python print alike)
    zv = cableride.shaper("zv", frequency_hz=0.4747, damping=0.02)
    assert repr(zv) == f"Shaper(kind='zv', frequency_hz=0.4747, damping=0.02, impulses=2, duration_s={zv.duration_s})"
    si = cableride.shaper("si", band_hz=(0.4, 0.55))
    assert repr(si).startswith("Shaper(kind='si', band_hz=(0.4, 0.55)")
    move = cableride.bang_coast_bang(3.0, 0.3, 1.0)
    assert repr(move) == f"Command(steps={len(move.step_times_s)}, end_time_s={move.end_time_s})"
