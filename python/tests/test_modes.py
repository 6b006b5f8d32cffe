"""``cableride.modes`` against the CLI's ``modes --json`` (same library, other front end): equal
to the last printed digit (exact f64 after the JSON round trip), one position and a map."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cableride
from conftest import Cli, read_table

TOP = ("rocking_rigid_path_hz", "conductor", "mass_per_length_kg_per_m", "axial_stiffness_n",
       "span_m", "sag_m", "unstretched_length_m", "horizontal_tension_n", "segments",
       "robot_mass_kg", "rocking_moment_kg_m", "rocking_inertia_kg_m2", "roll_inertia_source",
       "position_source")
POSITION = ("at_x_m", "material_position_m", "pivot_x_m", "pivot_y_m", "axis_slope_deg",
            "roll_inertia_kg_m2", "roll_fixed_pivot_hz")


def _same_position(p: cableride.ModesAtPosition, ref: dict) -> None:  # type: ignore[type-arg]
    for key in POSITION:
        assert getattr(p, key) == ref[key], key
    for family in ("in_plane", "out_of_plane"):
        modes = ref[f"{family}_modes"]
        assert getattr(p, f"coupled_{family}_hz").tolist() == ref[f"coupled_{family}_hz"]
        assert getattr(p, f"coupled_{family}_hz").tolist() == [m["frequency_hz"] for m in modes]
        robot = getattr(p, f"{family}_robot_participation").tolist()
        cable = getattr(p, f"{family}_cable_participation").tolist()
        assert robot == [m["robot_participation"] for m in modes]
        assert cable == [m["cable_participation"] for m in modes]
        share = getattr(p, f"{family}_rocking_share").tolist()
        assert share == [m["rocking_share"] for m in modes]


def test_modes_at_one_position_match_cli(cli: Cli) -> None:
    ref = cli.json("modes", "--at-x", "91.5", "--count", "5", "--set", "cable.conductor=aster570",
                   "--set", "cable.segments=60")
    got = cableride.modes(at_x=91.5, count=5,
                          overrides={"cable.conductor": "aster570", "cable.segments": 60})
    for key in TOP:
        assert getattr(got, key) == ref[key], key
    assert len(got.positions) == 1
    p = got.positions[0]
    _same_position(p, ref)
    assert p.cable_alone_in_plane_hz.tolist() == ref["cable_alone_in_plane_hz"]
    assert p.cable_alone_out_of_plane_hz.tolist() == ref["cable_alone_out_of_plane_hz"]
    # Participations are fractions summing to 1 (physics.md §15; tolerance 1e-9).
    for family in ("in_plane", "out_of_plane"):
        total = getattr(p, f"{family}_robot_participation") + getattr(p, f"{family}_cable_participation")
        assert np.all(np.abs(total - 1.0) < 1e-9)


def test_modes_map_matches_cli_json_and_csv(cli: Cli, tmp_path: Path) -> None:
    out = tmp_path / "map.csv"
    ref = cli.json("modes", "--along-span", "6", "--count", "3", "--set", "cable.conductor=drake",
                   "--out", str(out))
    got = cableride.modes(along_span=6, count=3, overrides={"cable.conductor": "drake"})
    assert got.position_source == ref["position_source"] == "along span"
    assert len(got.positions) == len(ref["map"]) == 6
    for p, r in zip(got.positions, ref["map"]):
        _same_position(p, r)
        assert p.cable_alone_in_plane_hz.size == 0
    table = read_table(out)
    frame = got.to_pandas()
    assert list(frame.columns) == list(table.columns)
    for col in table.columns:
        assert frame[col].tolist() == table[col].tolist(), col


def test_modes_default_position_and_scenario_dict(cli: Cli) -> None:
    # Without at_x the robot stands where the ride starts; a dict scenario is the same as --set.
    ref = cli.json("modes", "--count", "2", "--set", "robot.m_act=30")
    got = cableride.modes({"robot": {"m_act": 30.0}}, count=2)
    assert got.position_source == "ride start"
    _same_position(got.positions[0], ref)
    assert got.rocking_rigid_path_hz == ref["rocking_rigid_path_hz"]


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        ({"at_x": 1e6}, "at_x = 1000000 m is outside (0,"),
        ({"at_x": float("nan")}, "at_x = NaN m"),
        ({"along_span": 0}, "along_span = 0 is outside [1, 10000]"),
        ({"along_span": 10**6}, "along_span = 1000000 is outside [1, 10000]"),
        ({"along_span": -1}, "along_span = -1 is outside"),
        ({"along_span": 2.5}, "along_span = 2.5 is not an integer"),
        ({"count": 0}, "count = 0 is outside [1, 50]"),
        ({"at_x": 10.0, "along_span": 3}, "along_span = 3: give at_x (one position) or along_span (a map), not both"),
        ({"overrides": {"cable.axial_stiffness": 1e4}}, "cable.axial_stiffness = 10000: the conductor"),
        ({"overrides": {"robot.roll_inertia": 1.0}}, "robot.roll_inertia = 1 kg m² is outside"),
    ],
)
def test_modes_bad_input_names_the_argument(kwargs: dict, needle: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(ValueError) as e:
        cableride.modes(**kwargs)
    assert needle in str(e.value) and "\n" not in str(e.value), str(e.value)
