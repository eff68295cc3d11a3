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

    insertion = "depth" in res.outputs
    if insertion:  # beside the time histories: the tissue's axial force against the inserted length
        fig, axes = plt.subplots(2, 2, figsize=(12, 6), gridspec_kw={"width_ratios": [3, 2]})
        (ax1, ax3), (ax2, ax4) = axes
        ax2.sharex(ax1)
        _plot_insertion(res, ax3, ax4)
    else:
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


def _plot_insertion(res: SimulationResult, ax_force, ax_layer) -> None:
    """Okamura, Simone and O'Leary's (2004) view: the tissue's axial force on the needle and its
    parts (membranes before puncture, cutting, friction) against the inserted length, with the
    punctures marked; below it the tip's layer."""
    o = res.outputs
    depth = o["depth"] * 1e3
    total = o["friction"] + o["cutting"] + o["membrane"]
    ax_force.plot(depth, total, "-", lw=1.2, label="total (axial)")
    for name, style in (("membrane", "--"), ("cutting", "-."), ("friction", ":")):
        ax_force.plot(depth, o[name], style, lw=1.0, label=name)
    for name in (n for n in o if n.startswith("ruptured_")):
        hit = np.flatnonzero(np.diff(o[name]) > 0)
        for k in hit[:1]:
            ax_force.axvline(depth[k + 1], color="0.6", lw=0.8)
            ax_force.annotate(f"{name[9:]} punctured", (depth[k + 1], total[k]), fontsize=7, rotation=90, va="top")
    ax_force.set_ylabel("tissue force on the needle [N]\n(resisting insertion)")
    ax_force.set_title("insertion force against depth")
    ax_force.legend(loc="best", fontsize=7)
    ax_force.grid(True, alpha=0.3)
    ax_layer.plot(depth, o["layer"], "-", lw=1.0)
    ax_layer.set_xlabel("inserted length [mm]")
    ax_layer.set_ylabel("tip layer (-1: outside)")
    ax_layer.grid(True, alpha=0.3)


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
