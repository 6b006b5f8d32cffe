"""Every Python function against the same case run through the CLI (same library, other front
end): equal to the last printed digit (exact f64 equality after the JSON/CSV round trip)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import cableride
from conftest import Cli, axis_args, read_table


# ------------------------------------------------------------------------------ shaping


@pytest.mark.parametrize("kind", ["zv", "zvd", "zvdd", "mzv", "ei", "ei2", "ei3", "umzv"])
def test_standard_shaper_matches_cli(cli: Cli, kind: str) -> None:
    ref = cli.json("shaper", kind, "--frequency-hz", "0.4747", "--damping", "0.02", "--vtol", "0.04")
    s = cableride.shaper(kind, frequency_hz=0.4747, damping=0.02, vtol=0.04)
    assert s.kind == ref["kind"]
    assert s.times_s.tolist() == [i["time_s"] for i in ref["impulses"]]
    assert s.amplitudes.tolist() == [i["amplitude"] for i in ref["impulses"]]
    assert s.duration_s == ref["duration_s"]


def test_si_shaper_matches_cli(cli: Cli) -> None:
    ref = cli.json("shaper", "si", "--band-hz", "0.40", "0.55", "--damping", "0.01")
    s = cableride.shaper("si", band_hz=(0.40, 0.55), damping=0.01)
    assert s.times_s.tolist() == [i["time_s"] for i in ref["impulses"]]
    assert s.amplitudes.tolist() == [i["amplitude"] for i in ref["impulses"]]
    assert s.frequency_hz == ref["frequency_hz"]


def test_custom_shaper_matches_cli(cli: Cli) -> None:
    ref = cli.json("shaper", "custom", "--impulses", "0:0.5,1.05:0.5")
    s = cableride.shaper("custom", times_s=[0.0, 1.05], amplitudes=[0.5, 0.5])
    assert s.times_s.tolist() == [i["time_s"] for i in ref["impulses"]]
    assert s.duration_s == ref["duration_s"]


def test_sensitivity_matches_cli_table(cli: Cli, tmp_path: Path) -> None:
    out = tmp_path / "sens.csv"
    cli.run("shaper", "zvd", "ei", "--frequency-hz", "0.4747", "--damping", "0.01",
            "--sensitivity", "--points", "301", "--out", str(out))
    table = read_table(out)
    for kind in ("zvd", "ei"):
        rows = table[table["shaper"] == kind]
        s = cableride.shaper(kind, frequency_hz=0.4747, damping=0.01)
        f, v = s.sensitivity_curve(0.5 * 0.4747, 1.5 * 0.4747, 301, damping=0.01)
        assert f.tolist() == rows["frequency_hz"].tolist()
        assert v.tolist() == rows["residual_vibration"].tolist()
        # The vectorised form on an arbitrary frequency array gives the same numbers.
        v2 = cableride.residual_vibration(s, rows["frequency_hz"].to_numpy(), damping=0.01)
        assert v2.tolist() == rows["residual_vibration"].tolist()


def test_recommend_matches_cli(cli: Cli) -> None:
    ref = cli.json("shaper", "recommend", "--band-hz", "0.40", "0.55", "--damping", "0.02")
    got = cableride.recommend((0.40, 0.55), damping=0.02)
    assert len(got) == len(ref["ranking"])
    for c, r in zip(got, ref["ranking"]):
        assert (c.rank, c.kind, c.meets_tolerance) == (r["rank"], r["kind"], r["meets_tolerance"])
        assert c.design_frequency_hz == r["design_frequency_hz"]
        assert c.duration_s == r["duration_s"]
        assert c.max_residual_vibration == r["max_residual_vibration"]
        assert c.negative_impulses == r["negative_impulses"]
        assert c.shaper.times_s.tolist() == [i["time_s"] for i in r["impulses"]]
        assert c.shaper.amplitudes.tolist() == [i["amplitude"] for i in r["impulses"]]


def test_command_shaping_closed_forms() -> None:
    # Closed forms (physics.md §7): a bang-coast-bang move of d at v, a lasts v/a + d/v and ends
    # at d; shaping adds the shaper's duration and keeps the end point.
    move = cableride.bang_coast_bang(3.0, 0.3, 1.0)
    assert move.end_time_s == pytest.approx(0.3 + 10.0, rel=1e-15)
    zv = cableride.shaper("zv", frequency_hz=0.4747)
    shaped = move.shaped(zv)
    assert shaped.end_time_s == pytest.approx(move.end_time_s + zv.duration_s, rel=1e-15)
    t_end = np.array([shaped.end_time_s + 1.0])
    assert shaped.position(t_end)[0] == pytest.approx(3.0, abs=1e-12)
    assert shaped.velocity(t_end)[0] == pytest.approx(0.0, abs=1e-12)
    # Mid-coast the shaped command is at v_max; its steps rebuild it exactly.
    assert shaped.velocity(np.array([5.0]))[0] == pytest.approx(0.3, rel=1e-12)
    again = cableride.command_from_steps(shaped.step_times_s, shaped.step_accelerations_m_per_s2)
    t = np.linspace(0.0, 12.0, 97)
    assert again.position(t).tolist() == shaped.position(t).tolist()


def test_streaming_filter() -> None:
    # The library's documented case: ZV at 1 Hz (impulses 0 and 0.5 s) sampled at 0.25 s.
    zv = cableride.shaper("zv", frequency_hz=1.0)
    f = cableride.StreamingFilter(zv, 0.25, 0.0)
    assert f.process(np.ones(4)).tolist() == [0.5, 0.5, 1.0, 1.0]
    # Block by block equals the whole signal at once (shape_samples) bit for bit.
    x = np.sin(np.linspace(0.0, 20.0, 5000))
    g = cableride.StreamingFilter(zv, 0.01, x[0])
    y = np.concatenate([g.process(x[:1234]), g.process(x[1234:])])
    assert y.tolist() == zv.shape_samples(0.01, x).tolist()


# ------------------------------------------------------------------------------ catenary, cable


@pytest.mark.parametrize(
    "flags, build",
    [
        (["--span", "137.1", "--sag", "2.5"], lambda: cableride.Catenary.from_span_sag(137.1, 2.5)),
        (["--length", "274", "--sag", "9.7"], lambda: cableride.Catenary.from_length_sag(274.0, 9.7)),
        (["--span", "100", "--length", "101"], lambda: cableride.Catenary.from_span_length(100.0, 101.0)),
        (["--span", "100", "--height-difference", "10", "--sag", "3"],
         lambda: cableride.Catenary.inclined_from_span_sag(100.0, 10.0, 3.0)),
        (["--span", "100", "--height-difference", "-8", "--length", "102"],
         lambda: cableride.Catenary.inclined_from_span_length(100.0, -8.0, 102.0)),
    ],
)
def test_catenary_matches_cli(cli: Cli, tmp_path: Path, flags: list, build) -> None:  # type: ignore[no-untyped-def]
    ref = cli.json("catenary", *flags)
    c = build()
    assert c.span_m == ref["span_m"]
    assert c.height_difference_m == ref["height_difference_m"]
    assert c.sag_m == ref["sag_m"] and c.midspan_sag_m == ref["midspan_sag_m"]
    assert (c.a_m, c.b, c.c_m) == (ref["a_m"], ref["b"], ref["c_m"])
    assert c.length_m == ref["arc_length_m"]
    assert c.lowest_point_x_m == ref["lowest_point_x_m"]
    assert c.support_slope_angles_deg == (ref["support_slope_left_deg"], ref["support_slope_right_deg"])
    assert c.min_radius_of_curvature_m == ref["min_radius_of_curvature_m"]
    w = ref["weight_per_length_n_per_m"]
    assert c.horizontal_tension_n(w) == ref["horizontal_tension_n"]
    assert c.support_tensions_n(w) == (ref["support_tension_left_n"], ref["support_tension_right_n"])
    out = tmp_path / "profile.csv"
    cli.run("catenary", *flags, "--points", "101", "--out", str(out))
    prof = read_table(out)
    x = prof["x_m"].to_numpy()
    assert c.y(x).tolist() == prof["y_m"].tolist()
    assert c.slope_deg(x).tolist() == prof["slope_deg"].tolist()
    assert c.radius_of_curvature_m(x).tolist() == prof["radius_of_curvature_m"].tolist()
    assert c.arc_length_m(x).tolist() == prof["arc_length_m"].tolist()
    assert c.tension_n(x, w).tolist() == prof["tension_n"].tolist()


@pytest.mark.parametrize(
    "model, extra",
    [
        ("two-spring", []),
        ("two-spring-corrected", []),
        ("beam", []),
        ("string", []),
        ("lumped-mass", ["--segments", "20", "--distance", "20"]),
    ],
)
def test_cable_response_matches_cli(cli: Cli, tmp_path: Path, model: str, extra: list) -> None:  # type: ignore[type-arg]
    out = tmp_path / "resp.csv"
    ref = cli.json("cable", "response", "--preset", "table4", "--model", model, *extra, "--out", str(out))
    kw: dict = {}  # type: ignore[type-arg]
    if extra:
        kw = {"segments": 20, "distance": 20.0}
    r = cableride.cable_response(model, "table4", **kw)
    assert r.model == ref["model"]
    assert r.max_deflection_under_load_m == ref["max_deflection_under_load_m"]
    assert np.array_equal(r.residual_amplitude_m, ref["residual_amplitude_m"], equal_nan=True) or (
        r.residual_amplitude_m == ref["residual_amplitude_m"]
    )
    assert r.span_m == ref["span_m"] and r.speed_m_per_s == ref["speed_m_per_s"]
    assert len(r.time_s) == ref["samples"]
    table = read_table(out)
    assert r.time_s.tolist() == table["time_s"].tolist()
    cols = [c for c in table.columns if "deflection" in c]
    assert r.deflection_down_m.tolist() == table[cols[0]].tolist()


@pytest.mark.parametrize("reference, other", [("beam", "two-spring"), ("string", "two-spring-corrected")])
def test_cable_compare_matches_cli(cli: Cli, reference: str, other: str) -> None:
    ref = cli.json("cable", "compare", "--preset", "table4", "--reference", reference, "--other", other)
    got = cableride.cable_compare(reference, other, "table4")
    for key in ("reference_model", "other_model", "span_m", "speed_m_per_s", "grid_start_x_m",
                "grid_end_x_m", "rmse_m", "rmse_over_span_percent_as_published",
                "rmse_over_reference_peak", "reference_peak_m", "other_peak_m"):
        assert getattr(got, key) == ref[key], key
    assert len(got.load_x_m) == ref["grid_points"]


@pytest.mark.parametrize("preset", ["table4", "aster570"])
def test_cable_static_matches_cli(cli: Cli, preset: str) -> None:
    ref = cli.json("cable", "static", "--preset", preset, "--load-position", "0.3")
    got = cableride.cable_static(preset, load_position=0.3, profile_points=11)
    for key in ("deflection_under_load_m", "horizontal_tension_n", "unloaded_horizontal_tension_n",
                "unstretched_length_m", "support_tension_left_n", "support_tension_right_n",
                "irvine_lambda_squared", "load_mass_kg", "span_m"):
        assert getattr(got, key) == ref[key], key
    assert got.linear_deflection_m == ref["linear_theory"]["linear_deflection_m"]
    assert got.profile_deflection_m is not None and len(got.profile_deflection_m) == 11


@pytest.mark.parametrize("preset", ["table4", "drake"])
def test_cable_modes_match_cli(cli: Cli, preset: str) -> None:
    ref = cli.json("cable", "modes", "--preset", preset, "--count", "4")
    got = cableride.cable_modes(preset, count=4)
    for key in ("irvine_lambda_squared", "horizontal_tension_n", "wave_speed_m_per_s"):
        assert getattr(got, key) == ref[key], key
    for key in ("in_plane_symmetric_hz", "in_plane_antisymmetric_hz", "out_of_plane_hz"):
        assert getattr(got, key).tolist() == ref[key], key


# ------------------------------------------------------------------------------ rides, sweeps


RUN_FIELDS = [
    "command_duration_s", "time_penalty_s", "transient_peak_deg", "residual_amplitude_deg",
    "residual_peak_to_peak_deg", "residual_window_max_deg", "residual_window_peak_to_peak_deg",
    "linear_transient_peak_deg", "linear_residual_amplitude_deg", "rotates", "quiet_time_s",
    "accepted_steps", "rejected_steps", "rhs_evaluations",
]


@pytest.mark.parametrize(
    "sets",
    [
        [],
        ["command.max_velocity=0.4", "shaper.kind=zvd"],
        ["shaper.kind=ei", "robot.damping_ratio=0.02", "command.distance=2.5"],
        ["cable.model=loaded", "cable.conductor=aster570", "shaper.kind=si", "shaper.band_hz=[0.4, 0.55]"],
        # The coupled ride (physics.md §18), coarse so the debug build stays quick.
        ["cable.model=coupled", "cable.conductor=drake", "cable.segments=24", "cable.damping_ratio=0.01"],
    ],
)
def test_simulate_matches_cli(cli: Cli, sets: list) -> None:  # type: ignore[type-arg]
    ref = cli.json("simulate", *[a for s in sets for a in ("--set", s)])
    overrides = dict(s.split("=", 1) for s in sets)
    r = cableride.simulate(**overrides)
    for key in ("natural_frequency_hz", "equilibrium_angle_deg", "shaper_frequency_hz",
                "shaper_damping", "start_arc_length_m"):
        assert getattr(r, key) == ref[key], key
    assert len(r.runs) == len(ref["runs"])
    for run, rr in zip(r.runs, ref["runs"]):
        assert run.shaper == rr["shaper"]
        for key in RUN_FIELDS:
            assert getattr(run, key) == rr[key], key


def test_simulate_scenario_file_and_series_match_cli(cli: Cli, tmp_path: Path) -> None:
    path = cableride_root() / "scenarios" / "transition-riding.toml"
    ref = cli.json("simulate", str(path))
    r = cableride.simulate(str(path))
    assert [run.residual_amplitude_deg for run in r.runs] == [x["residual_amplitude_deg"] for x in ref["runs"]]
    # Time series: the CLI's --out tables (sampled every 0.01 s when the scenario says 0).
    out = tmp_path / "ride"
    cli.run("simulate", "--set", "shaper.kind=zvd", "--out", str(out))
    r = cableride.simulate(**{"shaper.kind": "zvd", "solver.sample_interval": 0.01})
    for run in r.runs:
        table = read_table(out / f"rocking_{run.shaper}.csv")
        for col in ("time_s", "theta_deg", "theta_minus_eq_deg", "theta_rate_deg_per_s",
                    "command_acceleration_m_per_s2", "command_velocity_m_per_s",
                    "pivot_acceleration_x_m_per_s2", "pivot_acceleration_y_m_per_s2", "l_act_m"):
            got = getattr(run, col)
            assert got is not None and got.tolist() == table[col].tolist(), col


def cableride_root() -> Path:
    return Path(__file__).resolve().parents[2]


def assert_same_table(got: pd.DataFrame, ref: pd.DataFrame) -> None:
    assert list(got.columns) == list(ref.columns)
    assert len(got) == len(ref)
    for col in ref.columns:
        a, b = got[col].tolist(), ref[col].tolist()
        if ref[col].dtype.kind == "f":
            assert np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float), equal_nan=True), col
        else:
            assert [str(x) for x in a] == [str(x) for x in b], col


def test_sweep_matches_cli_table(cli: Cli, tmp_path: Path) -> None:
    axes = ["command.distance=2:3:0.25", "shaper.kind=zv,zvd,ei", "command.max_velocity=0.3,0.45"]
    cli.run("sweep", *axis_args(axes), "--out", str(tmp_path / "s"))
    ref = read_table(tmp_path / "s" / "sweep.csv")
    got = cableride.sweep(axes={
        "command.distance": "2:3:0.25",
        "shaper.kind": ["zv", "zvd", "ei"],
        "command.max_velocity": np.array([0.3, 0.45]),
    })
    assert_same_table(got, ref)


def test_sweep_file_with_failing_points_matches_cli(cli: Cli, tmp_path: Path) -> None:
    # A sweep file's own axes come first; a point whose scenario is rejected is a row with
    # status = error and the library's message.
    sweep_file = tmp_path / "sweep.toml"
    sweep_file.write_text(
        '[command]\nmax_acceleration = 1.0\n\n[sweep]\naxes = [\n'
        '  { key = "command.max_velocity", values = [-0.1, 0.3] },\n'
        '  { key = "command.distance", from = 2.0, to = 2.2, step = 0.1 },\n]\n'
    )
    cli.run("sweep", str(sweep_file), "--axis", "shaper.kind=zv,zvd", "--set", "robot.damping_ratio=0.01",
            "--out", str(tmp_path / "s"))
    ref = read_table(tmp_path / "s" / "sweep.csv")
    got = cableride.sweep(str(sweep_file), axes={"shaper.kind": ["zv", "zvd"]},
                          **{"robot.damping_ratio": 0.01})
    assert (ref["status"] == "error").any()
    assert_same_table(got, ref)


def test_sweep_threads_do_not_change_rows() -> None:
    axes = {"command.distance": np.linspace(2.0, 3.0, 9), "shaper.kind": ["zv", "ei"]}
    one = cableride.sweep(axes=axes, threads=1)
    two = cableride.sweep(axes=axes, threads=2)
    pd.testing.assert_frame_equal(one, two)


# ------------------------------------------------------------------------------ identify


def _record(cli: Cli, tmp_path: Path) -> pd.DataFrame:
    rec = tmp_path / "rec.csv"
    cli.run("simulate", "--record", str(rec), "--noise-deg", "0.02", "--seed", "7")
    return read_table(rec)


def test_identify_fit_matches_cli(cli: Cli, tmp_path: Path) -> None:
    rec = _record(cli, tmp_path)
    ref = cli.json("identify", str(tmp_path / "rec.csv"), "--from", "12")
    got = cableride.identify(rec["time_s"].to_numpy(), rec["theta_deg"].to_numpy(), from_s=12.0)
    m, rm = got.primary, ref["modes"][0] if "modes" in ref else ref
    for key in ("frequency_hz", "damping_ratio"):
        assert getattr(m, key) == rm[key], key
    assert list(m.frequency_hz_ci95) == rm["frequency_hz_ci95"]
    assert list(m.damping_ratio_ci95) == rm["damping_ratio_ci95"]


def test_identify_spectrum_matches_cli(cli: Cli, tmp_path: Path) -> None:
    rec = _record(cli, tmp_path)
    ref = cli.json("identify", str(tmp_path / "rec.csv"), "--method", "spectrum", "--from", "12")
    got = cableride.identify_spectrum(rec["time_s"].to_numpy(), rec["theta_deg"].to_numpy(), from_s=12.0)
    assert got.frequency_hz == ref["frequency_hz"]
    assert got.bin_width_hz == ref["bin_width_hz"]
    assert got.half_power_bandwidth_hz == ref["half_power_bandwidth_hz"]
    assert got.damping_ratio == ref["damping_ratio"]
    assert got.segments == ref["segments"]


# ------------------------------------------------------------------------------ planning


def test_plan_matches_cli(cli: Cli) -> None:
    ref = cli.json("plan", "--distance", "3", "--max-velocity", "0.3", "--max-acceleration", "1",
                   "--band-hz", "0.42723", "0.52217", "--damping", "0", "--residual-deg", "0.5")
    got = cableride.plan((0.42723, 0.52217), residual_deg=0.5, distance_m=3.0,
                         max_velocity_m_per_s=0.3, max_acceleration_m_per_s2=1.0, damping=0.0)
    o, ro = got.optimum, ref["optimum"]
    assert o.duration_s == ro["duration_s"]
    assert o.worst_residual_deg == ro["worst_residual_deg"]
    assert o.nonlinear_residual_deg == ro["nonlinear_residual_deg"]
    assert (got.source, got.source_candidate) == (ro["source"], ro["source_candidate"])
    accel = np.cumsum(o.command.step_accelerations_m_per_s2)
    assert o.command.step_times_s.tolist() == [s["time_s"] for s in ro["steps"]]
    assert accel.tolist() == [s["acceleration_m_per_s2"] for s in ro["steps"]]
    assert len(got.candidates) == len(ref["candidates"])
    for c, rc in zip(got.candidates, ref["candidates"]):
        assert (c.name, c.within_limits, c.meets_tolerance) == (rc["name"], rc["within_limits"], rc["meets_tolerance"])
        assert (c.duration_s, c.worst_residual_deg) == (rc["duration_s"], rc["worst_residual_deg"])
        assert c.nonlinear_residual_deg == rc["nonlinear_residual_deg"]
    for key in ("tolerance_deg", "lower_bound_s", "gain_deg_per_m_s2"):
        assert getattr(got, key) == ref[key], key
