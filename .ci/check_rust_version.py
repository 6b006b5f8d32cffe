#!/usr/bin/env python3
"""Checks the workspace's declared `rust-version` against every locked dependency.

The toolchain here is fixed, so CI cannot build at the declared minimum; instead it checks that
no package in the locked graph (all features, dev-dependencies included) declares a higher
`rust-version` than ours. Exit 1, naming the packages, if one does.
"""
import json
import subprocess
import sys
import tomllib
from pathlib import Path

root = Path(__file__).resolve().parent.parent
declared = tomllib.loads((root / "Cargo.toml").read_text())["workspace"]["package"]["rust-version"]
meta = json.loads(
    subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--all-features", "--locked"],
        cwd=root, check=True, capture_output=True, text=True,
    ).stdout
)


def version(text):
    return tuple(int(part) for part in text.split("."))


too_new = sorted(
    (version(p["rust_version"]), p["name"], p["version"], p["rust_version"])
    for p in meta["packages"]
    if p.get("rust_version") and version(p["rust_version"]) > version(declared)
)
checked = sum(1 for p in meta["packages"] if p.get("rust_version"))
if too_new:
    for _, name, ver, needs in too_new:
        print(f"{name} {ver} needs Rust {needs}, above the declared rust-version {declared}")
    sys.exit(1)
print(f"rust-version {declared}: all {checked} locked packages that declare one need at most that")
