"""Python-package benchmarks (docs/performance.md, "Python"): overhead of one default ride,
a 10 000-frequency sensitivity curve, the Fig. 65 sweep vs the CLI, and the Dask sweep.

    python bench/python_bench.py [--cli target/release/cableride] [--skip-dask] [--dask-points N]

Wall times: the best (minimum) of several repeats, which is the least disturbed by other
processes on a shared machine; medians are printed beside them.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
from typing import Callable, List, Tuple

import numpy as np

import cableride
from cableride import _core

FIG65 = {"command.distance": "2:3.5:0.01", "command.max_velocity": "0.3:0.6:0.01"}


def best_and_median(f: Callable[[], object], number: int, repeat: int) -> Tuple[float, float]:
    """Seconds per call: (minimum, median) over ``repeat`` timings of ``number`` calls."""
    times = [t / number for t in timeit.repeat(f, number=number, repeat=repeat)]
    return min(times), statistics.median(times)


def wall(f: Callable[[], object], repeat: int) -> List[float]:
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        out.append(time.perf_counter() - t0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=None, help="the cableride binary (release) for the sweep comparison")
    ap.add_argument("--skip-dask", action="store_true")
    ap.add_argument("--dask-points", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    print(f"cableride {cableride.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} CPUs")

    # 1. One default ride: the whole Python call, the compiled call alone (dicts of numbers),
    # and the difference, which is the Python layer's cost (dataclasses, argument handling).
    full = best_and_median(lambda: cableride.simulate(), number=200, repeat=15)
    core = best_and_median(lambda: _core.simulate(None, []), number=200, repeat=15)
    print(f"default ride: cableride.simulate() {full[0]*1e6:.1f} µs (median {full[1]*1e6:.1f}), "
          f"_core.simulate {core[0]*1e6:.1f} µs (median {core[1]*1e6:.1f}), "
          f"Python layer {(full[0]-core[0])*1e6:.2f} µs")

    # 2. A vectorised sensitivity curve of 10 000 frequencies.
    zvd = cableride.shaper("zvd", frequency_hz=0.4747)
    f = np.linspace(0.2, 0.8, 10_000)
    sens = best_and_median(lambda: cableride.residual_vibration(zvd, f, 0.02), number=50, repeat=15)
    print(f"sensitivity, 10 000 frequencies: {sens[0]*1e3:.3f} ms (median {sens[1]*1e3:.3f})")

    # 3. The Fig. 65 sweep (151 × 31 points, unshaped + ZV) on 2 threads: Python vs the CLI.
    py = wall(lambda: cableride.sweep(axes=FIG65, threads=2), args.repeat)
    print(f"Fig. 65 sweep, cableride.sweep(threads=2): best {min(py):.3f} s, median {statistics.median(py):.3f} s")
    if args.cli:
        tmp = tempfile.mkdtemp()
        cmd = [args.cli, "sweep", "--threads", "2", "--out", tmp]
        for k, v in FIG65.items():
            cmd += ["--axis", f"{k}={v}"]

        def run_cli() -> None:
            shutil.rmtree(tmp, ignore_errors=True)
            subprocess.run(cmd, check=True, capture_output=True)

        cli = wall(run_cli, args.repeat)
        print(f"Fig. 65 sweep, CLI --threads 2: best {min(cli):.3f} s, median {statistics.median(cli):.3f} s; "
              f"Python/CLI {min(py)/min(cli):.3f} (best), {statistics.median(py)/statistics.median(cli):.3f} (median)")
        shutil.rmtree(tmp, ignore_errors=True)

    if args.skip_dask:
        return
    # 4. The Dask sweep of ~1e5 points on a 2-worker LocalCluster (1 thread each) vs serial,
    # and 1 -> 2 workers.
    from cableride import dask as cableride_dask
    from distributed import Client, LocalCluster

    n_v = 100
    n_d = max(1, args.dask_points // n_v)
    axes = {"command.distance": np.linspace(2.0, 3.5, n_d), "command.max_velocity": np.linspace(0.3, 0.6, n_v)}
    points = n_d * n_v
    # Serial and distributed runs alternate, so a burst of load from other processes hits
    # both alike; the best of each is reported.
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            client.run(lambda: __import__("cableride"))  # import on the workers first
            ppt = max(1, points // (8 * workers))
            serial, dist = [], []
            for _ in range(3):
                serial += wall(lambda: cableride.sweep(axes=axes, threads=workers), 1)
                dist += wall(lambda: cableride_dask.sweep(axes=axes, client=client, points_per_task=ppt), 1)
            s, d = min(serial), min(dist)
            print(f"{points} points, {workers} worker(s) x 1 thread, {ppt} points/task: dask best {d:.2f} s "
                  f"(median {statistics.median(dist):.2f}); serial cableride.sweep(threads={workers}) best {s:.2f} s "
                  f"(median {statistics.median(serial):.2f}); dask overhead {(d - s) / s * 100:+.1f} %")


if __name__ == "__main__":
    main()
