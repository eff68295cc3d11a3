"""Plots of simulation results (matplotlib, headless Agg backend)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .results import SimulationResult

__all__ = ["plot_result"]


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
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".png", dir=path.parent)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=120, format="png")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    finally:
        plt.close(fig)
    return path
