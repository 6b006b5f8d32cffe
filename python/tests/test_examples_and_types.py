"""The examples run; the type stubs check a user script under mypy --strict."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("script, extra, outputs", [
    ("shaper_design.py", [], ["sensitivity.png", "shaped_move.png"]),
    ("sweep_heatmap.py", ["--coarse"], ["fig65.png", "sweep.csv"]),
])
def test_example_runs(tmp_path: Path, script: str, extra: list, outputs: list) -> None:  # type: ignore[type-arg]
    out = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / script), str(tmp_path), *extra],
        capture_output=True, text=True, check=False,
    )
    assert out.returncode == 0, out.stderr
    for name in outputs:
        assert (tmp_path / name).stat().st_size > 1000, name


USER_SCRIPT = '''
import numpy as np
import numpy.typing as npt
import pandas as pd
import cableride

s: cableride.Shaper = cableride.shaper("zvd", frequency_hz=0.4747, damping=0.01)
t: npt.NDArray[np.float64] = s.times_s
v: npt.NDArray[np.float64] = cableride.residual_vibration(s, np.linspace(0.3, 0.6, 10))
d: float = s.duration_s
c = cableride.Catenary.from_span_sag(137.1, 2.5)
y: npt.NDArray[np.float64] = c.y(np.array([0.0, 10.0]))
r: cableride.RideResult = cableride.simulate(**{"command.max_velocity": 0.4})
amp: float = r.runs[0].residual_amplitude_deg
df: pd.DataFrame = cableride.sweep(axes={"command.distance": [2.0, 2.5]}, threads=1)
best: cableride.Candidate = cableride.recommend((0.4, 0.55))[0]
m: cableride.Command = cableride.bang_coast_bang(3.0, 0.3, 1.0).shaped(best.shaper)
f = cableride.StreamingFilter(s, 0.01)
out: npt.NDArray[np.float64] = f.process(np.ones(10))
'''

BAD_SCRIPT = '''
import cableride
d: str = cableride.shaper("zv", frequency_hz=1.0).duration_s
'''


def _mypy(tmp_path: Path, text: str) -> "subprocess.CompletedProcess[str]":
    pytest.importorskip("mypy")
    p = tmp_path / "user.py"
    p.write_text(text)
    return subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--no-incremental", str(p)],
        capture_output=True, text=True, check=False, cwd=tmp_path,
    )


def test_stubs_type_check_a_user_script(tmp_path: Path) -> None:
    out = _mypy(tmp_path, USER_SCRIPT)
    assert out.returncode == 0, out.stdout + out.stderr


def test_stubs_catch_a_type_error(tmp_path: Path) -> None:
    # The check can fail: a float assigned to a str is reported.
    out = _mypy(tmp_path, BAD_SCRIPT)
    assert out.returncode == 1 and "Incompatible types" in out.stdout, out.stdout


def test_package_itself_passes_mypy_strict() -> None:
    pytest.importorskip("mypy")
    out = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--no-incremental", "-p", "cableride"],
        capture_output=True, text=True, check=False,
    )
    assert out.returncode == 0, out.stdout + out.stderr
