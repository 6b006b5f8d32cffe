"""Shared fixtures: the CLI binary whose output the Python results are compared with.

Reference values come from the CLI (`cableride ... --json`, its CSV tables): the same Rust
library, reached through a different front end, so a Python number must equal the CLI's to the
last printed digit (JSON and CSV print floats in shortest round-trip form, so parsing them back
gives the exact f64). The binary is $CABLERIDE_CLI, else target/{release,debug}/cableride under
$CARGO_TARGET_DIR or the repository's target/ (scripts/test-all builds it with cargo test).
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any, List

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _find_cli() -> Path:
    env = os.environ.get("CABLERIDE_CLI")
    if env:
        return Path(env)
    dirs = [Path(os.environ["CARGO_TARGET_DIR"])] if os.environ.get("CARGO_TARGET_DIR") else []
    dirs.append(ROOT / "target")
    for d in dirs:
        for profile in ("release", "debug"):
            p = d / profile / "cableride"
            if p.is_file():
                return p
    raise RuntimeError(
        "no cableride binary: run `cargo build -p cableride-cli` or set CABLERIDE_CLI"
    )


class Cli:
    def __init__(self, path: Path) -> None:
        self.path = path

    def run(self, *args: str, cwd: Path | None = None) -> str:
        out = subprocess.run(
            [str(self.path), *args], capture_output=True, text=True, cwd=cwd, check=False
        )
        if out.returncode != 0:
            raise AssertionError(f"cableride {' '.join(args)} failed: {out.stderr}")
        return out.stdout

    def json(self, *args: str) -> Any:
        return json.loads(self.run(*args, "--json"))

    def error(self, *args: str) -> str:
        out = subprocess.run([str(self.path), *args], capture_output=True, text=True, check=False)
        assert out.returncode == 2, (out.returncode, out.stderr)
        return out.stderr.strip().splitlines()[0]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_find_cli())


def read_table(path: Path) -> pd.DataFrame:
    """A CLI CSV table read back exactly (round-trip floats; empty message cells as "")."""
    # pandas ≥ 3 parses round-trip by default (and deprecates the argument).
    extra = {"float_precision": "round_trip"} if int(pd.__version__.split(".")[0]) < 3 else {}
    df = pd.read_csv(path, **extra)
    if "message" in df:
        msg = df["message"].astype(object)
        df["message"] = msg.where(msg.notna(), "")
    return df


def axis_args(axes: List[str]) -> List[str]:
    return [a for spec in axes for a in ("--axis", spec)]
