"""Plots of simulation results (matplotlib, headless Agg backend)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .files import atomic_write

if TYPE_CHECKING:
    from .result import SimulationResult

__all__ = ["plot_result", "plot_sensitivities"]


def plot_result(res: SimulationResult, path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for k, (name, style) in enumerate((("x", ":"), ("y", "--"), ("z", "-"))):
        if k == 2 or np.any(res.F[:, k] != 0):
            ax1.plot(res.t, res.F[:, k], style, lw=1.0, label=f"$F_{name}$")
    ax1.set_ylabel("reaction force [N]\n(base on shaft, in F)")
    ax1.legend(loc="best", fontsize=8)
    ax1.set_title(f"{res.case}: reaction force at the handle ({res.model_id})")
    ax1.grid(True, alpha=0.3)
    for k, (name, style) in enumerate((("x", ":"), ("y", "--"), ("z", "-"))):
        if k == 2 or np.any(res.tip[:, k] != 0):
            ax2.plot(res.t, res.tip[:, k] * 1e3, style, lw=1.0, label=f"tip$_{name}$")
    ax2.set_ylabel("tip deflection [mm]\n(elastic, in F)")
    ax2.legend(loc="best", fontsize=8)
    ax2.set_xlabel("t [s]")
    ax2.grid(True, alpha=0.3)
    return _save(fig, path)


def plot_sensitivities(res: SimulationResult, path: Path) -> Path:
    """Sensitivities of Fz and tip_z against time, scaled by the parameter value: p dy/dp."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, col, unit, scale in ((axes[0], "Fz", "N", 1.0), (axes[1], "tip_z", "mm", 1e3)):
        for name, d in res.sens[col].items():
            pv = res.param_values.get(name, 1.0)
            ax.plot(res.t, pv * d * scale, lw=1.0, label=f"{name}" if name in res.param_values else f"d/d {name}")
        ax.set_ylabel(f"p d({col})/dp [{unit}]")
        ax.legend(loc="best", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0].set_title(f"{res.case}: sensitivities ({res.model_id})")
    axes[1].set_xlabel("t [s]")
    return _save(fig, path)


def _save(fig, path: Path) -> Path:
    import matplotlib.pyplot as plt

    fig.tight_layout()
    try:
        return atomic_write(Path(path), lambda tmp: fig.savefig(tmp, dpi=120, format="png"))
    finally:
        plt.close(fig)
