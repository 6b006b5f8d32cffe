"""The Dask sweep on a 2-process LocalCluster equals the serial sweep row for row."""

from __future__ import annotations

from typing import Iterator

import numpy as np
import pandas as pd
import pytest

import cableride

distributed = pytest.importorskip("distributed")
import cableride.dask  # noqa: E402


@pytest.fixture(scope="module")
def client() -> Iterator["distributed.Client"]:
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


AXES = {
    "command.distance": np.linspace(2.0, 3.0, 11),
    "shaper.kind": ["zv", "zvd", "ei"],
    "command.max_velocity": [-0.1, 0.3, 0.45],  # -0.1: failing points travel too
}


@pytest.mark.parametrize("points_per_task", [None, 1, 7, 1000])
def test_dask_sweep_equals_serial(client: "distributed.Client", points_per_task: int) -> None:
    serial = cableride.sweep(axes=AXES, **{"robot.damping_ratio": 0.01})
    dist = cableride.dask.sweep(
        axes=AXES, client=client, points_per_task=points_per_task, **{"robot.damping_ratio": 0.01}
    )
    assert (serial["status"] == "error").any()
    pd.testing.assert_frame_equal(dist, serial)


def test_batches_cover_the_grid_once() -> None:
    parts = cableride.dask.batches(10, 3)
    assert [list(r) for r in parts] == [[0, 1, 2], [3, 4, 5], [6, 7, 8], [9]]
    with pytest.raises(ValueError, match="points_per_task = 0"):
        cableride.dask.batches(10, 0)


def test_bad_sweep_fails_before_submitting(client: "distributed.Client") -> None:
    with pytest.raises(ValueError, match="unknown key"):
        cableride.dask.sweep(axes={"command.bogus": [1.0]}, client=client)
