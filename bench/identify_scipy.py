#!/usr/bin/env python3
"""Compare `cableride::identify` with scipy.optimize.curve_fit on the same records.

Not run by CI. Usage (see docs/performance.md, "Identification"):

    cargo run --release -p cableride --example identify_compare -- /tmp/cmp 200
    python3 -m venv /tmp/scipy-venv && /tmp/scipy-venv/bin/pip install numpy scipy
    /tmp/scipy-venv/bin/python bench/identify_scipy.py /tmp/cmp

curve_fit gets the start values a user would give it: the frequency of the zero-padded
periodogram's peak of the detrended record, zeta = 0.02, the amplitude from the record's
largest deviation, phase 0, offset = mean, drift = 0. Its 95 % intervals are
1.96 sqrt(diag(pcov)) (pcov scaled by the residual variance, curve_fit's default).
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import curve_fit


def model(t, f, zeta, a, phi, c, d):
    w = 2 * np.pi * f
    wd = w * np.sqrt(max(1 - zeta * zeta, 1e-12))
    return a * np.exp(-zeta * w * t) * np.cos(wd * t + phi) + c + d * t


def start_values(t, y):
    yd = y - np.polyval(np.polyfit(t, y, 1), t)
    dt = np.median(np.diff(t))
    n = 16 * len(y)
    spectrum = np.abs(np.fft.rfft(yd, n))
    freqs = np.fft.rfftfreq(n, dt)
    f0 = freqs[1 + np.argmax(spectrum[1:])]
    return [f0, 0.02, np.max(np.abs(yd)), 0.0, float(np.mean(y)), 0.0]


def main():
    root = Path(sys.argv[1])
    truth = json.loads((root / "truth.json").read_text())
    ours = json.loads((root / "ours.json").read_text())
    rows = {"ours": [], "scipy": []}
    failures = 0
    times = []
    for i, tr in enumerate(truth):
        data = np.loadtxt(root / f"record_{i:03d}.csv", delimiter=",", skiprows=1)
        t, y = data[:, 0], data[:, 1]
        start = time.perf_counter()
        try:
            p, cov = curve_fit(model, t, y, p0=start_values(t, y), maxfev=20000)
        except RuntimeError:
            failures += 1
            continue
        times.append(time.perf_counter() - start)
        se = np.sqrt(np.diag(cov))
        rows["scipy"].append((tr, p[0], p[1], (p[0] - 1.96 * se[0], p[0] + 1.96 * se[0]),
                              (p[1] - 1.96 * se[1], p[1] + 1.96 * se[1])))
        o = ours[i]
        rows["ours"].append((tr, o["frequency_hz"], o["damping_ratio"], o["frequency_hz_ci95"],
                             o["damping_ratio_ci95"]))
    print(f"records {len(truth)}, curve_fit failures {failures}")
    print("estimator | f: mean z, std z, coverage | zeta: mean z, std z, coverage | far (|z|>10)")
    for name, rs in rows.items():
        zf = np.array([(f - tr["frequency_hz"]) / tr["crb"][0] for tr, f, _, _, _ in rs])
        zz = np.array([(z - tr["damping_ratio"]) / tr["crb"][1] for tr, _, z, _, _ in rs])
        far = int(np.sum((np.abs(zf) > 10) | (np.abs(zz) > 10)))
        ok = (np.abs(zf) <= 10) & (np.abs(zz) <= 10)
        cf = np.mean([ci[0] <= tr["frequency_hz"] <= ci[1] for tr, _, _, ci, _ in rs])
        cz = np.mean([ci[0] <= tr["damping_ratio"] <= ci[1] for tr, _, _, _, ci in rs])
        print(f"{name:9} | {zf[ok].mean():+.3f}, {zf[ok].std(ddof=1):.3f}, {cf:.3f} | "
              f"{zz[ok].mean():+.3f}, {zz[ok].std(ddof=1):.3f}, {cz:.3f} | {far}")
    ours_t = np.array([o["seconds"] for o in ours])
    print(f"time per record: ours median {1e3 * np.median(ours_t):.2f} ms, "
          f"curve_fit median {1e3 * np.median(times):.2f} ms")
    print(f"mean samples per record {np.mean([tr['samples'] for tr in truth]):.0f}")


if __name__ == "__main__":
    main()
