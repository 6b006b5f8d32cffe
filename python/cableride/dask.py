"""Sweeps on a Dask ``distributed`` cluster (``pip install .[dask]``).

The grid is cut into contiguous batches of points (``points_per_task``), one task each; every
task runs its batch with the compiled sweep (each point is a pure function of the scenario and
its index), and the batches are concatenated in point order, so the table equals
:func:`cableride.sweep`'s row for row.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, List, Mapping, Optional

from . import AxisValues, ScenarioLike, SweepSpec, _sweep_spec, _sweep_table, _wrap_error, _core

if TYPE_CHECKING:
    import pandas as pd
    from distributed import Client

__all__ = ["sweep", "batches"]


def batches(points: int, points_per_task: int) -> List[range]:
    """Contiguous point ranges of at most ``points_per_task`` points covering ``0..points``."""
    if points_per_task < 1:
        raise ValueError(f"points_per_task = {points_per_task} is outside [1, ∞)")
    return [range(a, min(a + points_per_task, points)) for a in range(0, points, points_per_task)]


def _run_batch(spec: SweepSpec, start: int, stop: int, threads: int) -> "pd.DataFrame":
    """One task: the sweep's points ``start..stop`` (runs on a worker)."""
    return _sweep_table(spec, start, stop, threads)


def sweep(
    scenario: ScenarioLike = None,
    /,
    axes: Optional[Mapping[str, AxisValues]] = None,
    *,
    client: Optional["Client"] = None,
    points_per_task: Optional[int] = None,
    threads_per_task: int = 1,
    **overrides: Any,
) -> "pd.DataFrame":
    """:func:`cableride.sweep` on a Dask cluster: the same DataFrame, row for row.

    ``client``: a ``distributed.Client`` (default: the current one, ``distributed.get_client()``);
    ``points_per_task``: points per task (default: about 4 tasks per worker thread, at most
    5000 points); ``threads_per_task``: rayon threads inside each task (1 suits one Dask
    thread per core).
    """
    import pandas as pd
    from distributed import get_client

    sc, spec = _sweep_spec(scenario, axes, overrides)
    try:
        total = _core.sweep_points(*spec)
    except ValueError as exc:
        raise _wrap_error(sc, exc) from None
    client = client if client is not None else get_client()
    if points_per_task is None:
        slots = max(1, sum(client.nthreads().values()))  # type: ignore[no-untyped-call]
        points_per_task = max(1, min(5000, -(-total // (4 * slots))))
    parts = batches(total, int(points_per_task))
    futures = client.map(
        _run_batch,
        [spec] * len(parts),
        [r.start for r in parts],
        [r.stop for r in parts],
        [threads_per_task] * len(parts),
        pure=False,
    )
    frames: List["pd.DataFrame"] = client.gather(futures)  # type: ignore[no-untyped-call]
    return pd.concat(frames, ignore_index=True)
