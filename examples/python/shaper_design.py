"""Shaper design for an uncertain rocking frequency: rank the shapers for the band, plot the
sensitivity curves of the best few, and shape a 3 m move with the winner.

    python examples/python/shaper_design.py [OUT_DIR]
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cableride  # noqa: E402


def main(out_dir: Path) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    # The thesis robot rocks at 0.4747 Hz; say we only know it within ±10 %.
    band = (0.4747 * 0.9, 0.4747 * 1.1)
    ranking = cableride.recommend(band, damping=0.0, vtol=0.05)
    best = ranking[0]
    print(f"band {band[0]:.4f}-{band[1]:.4f} Hz: best {best.kind}, {best.duration_s:.3f} s, "
          f"max V {best.max_residual_vibration:.4f}")
    f = np.linspace(0.2, 0.8, 2000)
    fig, ax = plt.subplots(figsize=(7, 4))
    for c in ranking[:4]:
        ax.plot(f, cableride.residual_vibration(c.shaper, f), label=f"{c.kind} ({c.duration_s:.2f} s)")
    ax.axvspan(*band, alpha=0.15, color="grey", label="uncertain band")
    ax.axhline(0.05, ls="--", color="k", lw=0.8)
    ax.set(xlabel="mode frequency (Hz)", ylabel="residual vibration V", ylim=(0, 1.05))
    ax.legend()
    fig.savefig(out_dir / "sensitivity.png", dpi=100)
    # The winner on the thesis's 3 m move: position, velocity and acceleration.
    move = cableride.bang_coast_bang(3.0, 0.3, 1.0)
    shaped = move.shaped(best.shaper)
    t = np.linspace(0.0, shaped.end_time_s + 1.0, 1500)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 6))
    for cmd, label in ((move, "unshaped"), (shaped, f"{best.kind}-shaped")):
        axes[0].plot(t, cmd.position(t), label=label)
        axes[1].plot(t, cmd.velocity(t))
        axes[2].plot(t, cmd.acceleration(t))
    axes[0].set_ylabel("x (m)")
    axes[1].set_ylabel("v (m/s)")
    axes[2].set(ylabel="a (m/s²)", xlabel="time (s)")
    axes[0].legend()
    fig.savefig(out_dir / "shaped_move.png", dpi=100)
    print(f"move: {move.end_time_s:.3f} s unshaped, {shaped.end_time_s:.3f} s shaped; "
          f"plots in {out_dir}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shaper-design"))
