#!/usr/bin/env python3
"""Criterion medians of two checkouts of cableride, benchmark by benchmark, in one run.

Usage: bench/compare-trees.py OLD_TREE NEW_TREE [--target-dir-old DIR] [--target-dir-new DIR]

For each bench target the old tree's benchmarks run, then the new tree's, so both see the same
machine state; the table gives each benchmark's criterion median (point estimate) in both and
the change in per cent. Used to show that a refactor did not slow anything down.
"""
import argparse
import os
import re
import subprocess

BENCHES = [
    ("cableride-shaping", "shaping"),
    ("cableride", "catenary"),
    ("cableride", "rocking"),
    ("cableride", "cable_models"),
    ("cableride", "lumped"),
    ("cableride", "sweep"),
]
CRITERION_ARGS = ["--warm-up-time", "1", "--measurement-time", "3", "--noplot"]
UNIT_S = {"ps": 1e-12, "ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}
TIME = re.compile(r"time:\s+\[\S+ \S+ (\S+) (\S+) \S+ \S+\]")


def medians(tree, target_dir, package, bench):
    env = dict(os.environ, CARGO_TARGET_DIR=target_dir)
    out = subprocess.run(
        ["cargo", "bench", "-p", package, "--bench", bench, "--", *CRITERION_ARGS],
        cwd=tree, env=env, check=True, capture_output=True, text=True,
    ).stdout
    result, name = {}, None
    for line in out.splitlines():
        m = TIME.search(line)
        head = line[: m.start()].strip() if m else line.strip()
        if head and not head.startswith(("Benchmarking", "Found", "change:", "Performance",
                                         "No change", "Change within", "thrpt:", "Warning")) \
                and not line.startswith(" "):
            name = head
        if m and name:
            result[name] = float(m.group(1)) * UNIT_S[m.group(2)]
    return result


def show(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:.4g} {unit}"
    return f"{seconds / 1e-12:.4g} ps"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--target-dir-old", default=None)
    p.add_argument("--target-dir-new", default=None)
    a = p.parse_args()
    old_dir = a.target_dir_old or os.path.join(a.old, "target")
    new_dir = a.target_dir_new or os.path.join(a.new, "target")
    print("| benchmark | before (median) | after (median) | change |")
    print("|---|---|---|---|")
    for package, bench in BENCHES:
        before = medians(a.old, old_dir, package, bench)
        after = medians(a.new, new_dir, package, bench)
        for name in before:
            if name in after:
                change = 100.0 * (after[name] / before[name] - 1.0)
                print(f"| {name} | {show(before[name])} | {show(after[name])} | {change:+.1f} % |",
                      flush=True)
            else:
                print(f"| {name} | {show(before[name])} | (missing) | |", flush=True)
        for name in after:
            if name not in before:
                print(f"| {name} | (new) | {show(after[name])} | |", flush=True)


if __name__ == "__main__":
    main()
