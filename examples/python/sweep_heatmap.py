"""The thesis's Fig. 65 as a heatmap: residual rocking over move distance × top speed, unshaped
and ZV-shaped, from `cableride.sweep` (a pandas DataFrame with the CLI's table columns).

    python examples/python/sweep_heatmap.py [OUT_DIR] [--coarse]
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import cableride  # noqa: E402


def main(out_dir: Path, coarse: bool) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    step = "0.1" if coarse else "0.01"
    table = cableride.sweep(axes={
        "command.distance": f"2:3.5:{step}",
        "command.max_velocity": f"0.3:0.6:{step}",
    })
    ok = table[table["status"] == "ok"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, (shaper, rows) in zip(axes, ok.groupby("shaper")):
        grid = rows.pivot(index="command.max_velocity", columns="command.distance",
                          values="residual_amplitude_deg")
        mesh = ax.pcolormesh(grid.columns, grid.index, grid.to_numpy(), shading="nearest")
        ax.set(title=f"shaper: {shaper}", xlabel="distance (m)")
        fig.colorbar(mesh, ax=ax, label="residual amplitude (deg)")
    axes[0].set_ylabel("max velocity (m/s)")
    fig.savefig(out_dir / "fig65.png", dpi=100)
    table.to_csv(out_dir / "sweep.csv", index=False)
    print(f"{table['point'].nunique()} points, {len(table)} rows -> {out_dir / 'fig65.png'}")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--coarse"]
    main(Path(args[0]) if args else Path("sweep-heatmap"), "--coarse" in sys.argv)
