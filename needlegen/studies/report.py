"""A study's report: ``OUT/<name>.png`` (histograms of the outputs, scatter plots of outputs against
parameters, Sobol indices for a Sobol study) and ``OUT/<name>-summary.json`` (the statistics and
indices), written together (atomically)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..results.files import atomic_write, written_together
from .analysis import statistics, study_sobol
from .outputs import unit_of

if TYPE_CHECKING:
    from .execute import StudyResult

__all__ = ["write_report", "summary"]

MAX_PANELS = 6  #: parameters and outputs shown in the scatter grid


def summary(res: StudyResult) -> dict:
    """The statistics and (for a Sobol study) the indices, as plain data."""
    sob, why = study_sobol(res.study, res)
    return {
        "study": res.study.name,
        "runs": len(res),
        "failed": int(np.sum(~res.ok)),
        "statistics": statistics(res),
        "units": {s: unit_of(s) for s in res.study.summaries},
        "sobol": {s: {k: v.tolist() for k, v in d.items()} for s, d in sob.items()},
        "sobol_parameters": list(res.study.names),
        **({"sobol_note": why} if why and res.study.method == "sobol" else {}),
    }


def write_report(res: StudyResult, out: Path) -> dict:
    """Write ``OUT/<name>.png`` and ``OUT/<name>-summary.json``; the summary (:func:`summary`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    study = res.study
    data = summary(res)
    outs = list(study.summaries)[:MAX_PANELS]
    pars = list(study.names)[:MAX_PANELS]
    sob = data["sobol"]
    rows = 1 + len(outs) + (1 if sob else 0)
    cols = max(len(outs), len(pars), 1)
    fig, axes = plt.subplots(rows, cols, figsize=(2.8 * cols, 2.4 * rows), squeeze=False)
    ok = res.ok
    for ax in axes.ravel():
        ax.set_visible(False)
    for j, s in enumerate(outs):  # histograms
        ax = axes[0, j]
        ax.set_visible(True)
        v = np.asarray(res.columns[s], dtype=float)[ok]
        ax.hist(v[np.isfinite(v)], bins=min(40, max(5, int(np.sqrt(v.size)))), color="0.4")
        ax.set_xlabel(f"{s} [{unit_of(s)}]", fontsize=8)
        ax.set_ylabel("runs", fontsize=8)
        ax.tick_params(labelsize=7)
    for i, s in enumerate(outs):  # outputs against parameters
        y = np.asarray(res.columns[s], dtype=float)
        for j, p in enumerate(pars):
            ax = axes[1 + i, j]
            ax.set_visible(True)
            ax.plot(np.asarray(res.columns[p], dtype=float)[ok], y[ok], ".", ms=2, color="C0")
            if np.any(~ok):
                ax.plot(
                    np.asarray(res.columns[p], dtype=float)[~ok],
                    np.full(int(np.sum(~ok)), np.nanmin(y[ok]) if np.any(ok) else 0.0),
                    "x",
                    ms=3,
                    color="C3",
                )
            ax.set_xlabel(p, fontsize=8)
            ax.set_ylabel(s, fontsize=8)
            ax.tick_params(labelsize=7)
            ax.xaxis.set_major_locator(MaxNLocator(3))
    if sob:
        for j, s in enumerate(outs):
            ax = axes[-1, j]
            ax.set_visible(True)
            x = np.arange(len(study.names))
            d = sob[s]
            ax.bar(x - 0.2, d["S1"], 0.4, yerr=d["S1_conf"], label="S1", color="C0")
            ax.bar(x + 0.2, d["ST"], 0.4, yerr=d["ST_conf"], label="ST", color="C1")
            ax.set_xticks(x, list(study.names), fontsize=7)
            ax.set_title(f"Sobol indices of {s}", fontsize=8)
            ax.legend(fontsize=7)
    fig.suptitle(f"study {study.name}: {len(res)} runs, {data['failed']} failed", fontsize=10)
    fig.tight_layout()
    png, js = Path(out) / f"{study.name}.png", Path(out) / f"{study.name}-summary.json"
    with written_together():
        atomic_write(png, lambda tmp: fig.savefig(tmp, dpi=110, format="png"))
        text = json.dumps(data, indent=1, sort_keys=True) + "\n"
        atomic_write(js, lambda tmp: _write_text(tmp, text))
    plt.close(fig)
    return data


def _write_text(path: str, text: str) -> None:
    Path(path).write_text(text)
