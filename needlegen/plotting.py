"""Plots of simulation results (matplotlib, headless Agg backend)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .results import SimulationResult

__all__ = ["plot_result"]


def plot_result(res: SimulationResult, path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    ax1.plot(res.t, res.F[:, 2], lw=1.0)
    ax1.set_ylabel("$F_z$ [N]\n(base on shaft, in F)")
    ax1.set_title(f"{res.case}: reaction force at the handle ({res.model_id})")
    ax1.grid(True, alpha=0.3)
    ax2.plot(res.t, res.tip[:, 2] * 1e3, lw=1.0, color="C1")
    ax2.set_ylabel("tip $z$ deflection [mm]")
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
