"""An animation of a run (``needlegen simulate --animate``): the deformed needle, the tissue layers
and the cut track, in two views of F (top: x-y, side: x-z), as GIF (Pillow) or MP4 (ffmpeg).

Every drawn point comes from the run: the shaft's centreline from the model's generated
``centreline`` function at each frame's q, placed by the base pose (r = R + A u); the layer
boundaries are the planes (r - p_s(t)) . e_in = D_k of the case's ``[tissue]`` table, moved with
its ``motion``; the track is drawn through the tip's positions at the output times at which the
cut front advanced (where the tissue track's nodes take their points), moved with the tissue.
Lateral scales are stretched to show millimetre deflections of a 200 mm needle; the axes say so.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import CaseError
from .files import atomic_write

if TYPE_CHECKING:
    from ..runtime.model import Model
    from ..simulation.cases import Case
    from .result import SimulationResult

__all__ = ["animate_result", "check_writer", "ANIMATION_FORMATS"]

#: file formats of :func:`animate_result` (by the path's suffix)
ANIMATION_FORMATS = ("gif", "mp4")
_VIEWS = ((0, 1, "top view (x-y)"), (0, 2, "side view (x-z)"))


def animate_result(
    res: SimulationResult,
    model: Model,
    case: Case,
    path: Path,
    params: dict[str, float] | None = None,
    frames: int = 100,
) -> Path:
    """Write the animation of ``res`` (a run of ``case`` with ``model``, with the parameter values
    ``params`` over the case's, as given to ``simulate``) to ``path`` (.gif or .mp4)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter

    path = Path(path)
    fmt = path.suffix.lower().lstrip(".")
    check_writer(fmt)
    idx = np.unique(np.linspace(0, res.t.size - 1, max(2, min(frames, res.t.size))).round().astype(int))
    scene = _scene(res, model, case, idx, params or {})
    fig, axes = plt.subplots(2, 1, figsize=(8, 6))
    lines = []
    for ax, (i, j, title) in zip(axes, _VIEWS):
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(f"{'xyz'[i]} [mm]")
        ax.set_ylabel(f"{'xyz'[j]} [mm] (stretched)")
        lo, hi = scene["limits"][i], scene["limits"][j]
        ax.set_xlim(*lo)
        ax.set_ylim(*hi)
        ax.grid(True, alpha=0.3)
        (needle,) = ax.plot([], [], "-", color="C0", lw=1.6, label="needle")
        (handle,) = ax.plot([], [], "-", color="0.3", lw=5.0, solid_capstyle="butt", label="handle")
        (track,) = ax.plot([], [], ":", color="C3", lw=1.0, label="track")
        bounds = [
            ax.plot([], [], "-", color="C2", lw=0.8, alpha=0.7, label="layer boundaries" if k == 0 else None)[0]
            for k in range(len(scene["depths"]))
        ]
        lines.append((i, j, needle, handle, track, bounds, lo, hi))
    axes[0].legend(loc="upper left", fontsize=7)
    stamp = fig.suptitle("")
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.95))

    def draw(k: int) -> list:
        out: list[Any] = [stamp]
        stamp.set_text(f"{res.case}: t = {res.t[idx[k]]:.3f} s ({res.model_id})")
        for i, j, needle, handle, track, bounds, lo, hi in lines:
            pts, hnd = scene["needle"][k], scene["handle"][k]
            needle.set_data(pts[:, i], pts[:, j])
            handle.set_data(hnd[:, i], hnd[:, j])
            tr = scene["track"][k]
            track.set_data(tr[:, i], tr[:, j])
            for line, D in zip(bounds, scene["depths"]):
                line.set_data(*_plane_in_view(scene["surface"][k], scene["e_in"], D, i, j, lo, hi))
            out += [needle, handle, track, *bounds]
        return out

    anim = FuncAnimation(fig, draw, frames=len(idx), blit=False)
    span = float(res.t[idx[-1]] - res.t[idx[0]]) or 1.0
    fps = int(np.clip(round(len(idx) / span), 5, 30))
    writer = PillowWriter(fps=fps) if fmt == "gif" else FFMpegWriter(fps=fps)
    try:
        return atomic_write(path, lambda tmp: anim.save(tmp, writer=writer, dpi=90))
    except (subprocess.CalledProcessError, RuntimeError) as exc:  # ffmpeg or Pillow refused
        raise CaseError(f"writing the animation {path.name} failed ({exc}); try --animate gif") from None
    finally:
        plt.close(fig)


def check_writer(fmt: str) -> None:
    """Refuse a format :func:`animate_result` cannot write here, naming the fix (:class:`CaseError`)."""
    if fmt not in ANIMATION_FORMATS:
        raise CaseError(f"animation format {fmt!r}: choose gif or mp4")
    if fmt == "mp4" and shutil.which("ffmpeg") is None:
        raise CaseError("an MP4 animation needs ffmpeg on the PATH (not found): install it or use --animate gif")


def _scene(
    res: SimulationResult, model: Model, case: Case, idx: np.ndarray, params: dict[str, float] | None = None
) -> dict[str, Any]:
    """Everything drawn, in mm and F, at the frames ``idx``."""
    b = case.trajectory().kinematics(res.t)
    p = model.parameters(case.params, **(params or {}))
    values = model.params.as_dict(p)
    A = b[:, 3:12].reshape(-1, 3, 3)
    R = b[:, 0:3]
    L = values["L"]
    needle, handle = [], []
    for k in idx:
        u = model.centreline(res.q[k], p)
        needle.append(R[k] + u @ A[k].T)
        a = A[k][:, 0]
        handle.append(np.array([R[k] - 0.15 * L * a, R[k]]))
    from ..loads.tissue import Tissue

    tissue = next((ld for ld in model.spec.all_loads if isinstance(ld, Tissue)), None)
    tip_abs = R + np.einsum("nij,j->ni", A, np.array([L, 0.0, 0.0])) + res.tip
    if tissue is not None:
        d = _motion(tissue, res.t, values)
        e_in = -np.array(tissue.surface_normal, dtype=float)
        surface = np.array(tissue.surface_point, dtype=float) + d
        D = [0.0]
        for ly in tissue.layers:
            if ly.finite:
                D.append(D[-1] + values[f"{ly.name}_thickness"])
        front = res.outputs.get("front", np.zeros(res.t.size))
        cut = np.flatnonzero(np.diff(front, prepend=front[0]) > 0)
        fixed = tip_abs[cut] - d[cut]  # in tissue coordinates: the track moves with the tissue
        track = [fixed[cut <= k] + d[k] for k in idx]
        surf = surface[idx]
    else:
        e_in, D = np.array([1.0, 0.0, 0.0]), []
        track = [np.zeros((0, 3)) for _ in idx]
        surf = np.zeros((idx.size, 3))
    mm = 1e3
    every = np.concatenate([np.concatenate(needle), np.concatenate(handle)])
    limits = []
    for c in range(3):
        lo, hi = float(every[:, c].min()), float(every[:, c].max())
        pad = max(0.05 * (hi - lo), 2e-3)
        limits.append(((lo - pad) * mm, (hi + pad) * mm))
    return {
        "needle": [x * mm for x in needle],
        "handle": [x * mm for x in handle],
        "track": [x * mm for x in track],
        "surface": surf * mm,
        "e_in": e_in,
        "depths": [v * mm for v in D],
        "limits": limits,
    }


def _motion(tissue, t: np.ndarray, values: dict[str, float]) -> np.ndarray:
    """The tissue's translation d(t) [m] (n_t, 3) from its formulas (CasADi, no SymPy at run time)."""
    import casadi as ca

    from ..spec.expressions import build_casadi, parse

    ts = ca.SX.sym("t")
    env = {"t": ts, **{k: ca.DM(v) for k, v in values.items()}}
    d = ca.vertcat(*[build_casadi(parse(txt, set(env), what="tissue motion"), env) for txt in tissue.motion])
    f = ca.Function("motion", [ts], [d]).map(t.size)
    return np.asarray(f(t.reshape(1, -1))).T


def _plane_in_view(point: np.ndarray, e_in: np.ndarray, depth: float, i: int, j: int, lo, hi) -> tuple:
    """The line where the plane (r - point) . e_in = depth meets the view's plane (coordinate i, j; the
    third at the point's value), clipped to the view: two points, or none when the plane is parallel
    to the view."""
    ni, nj = e_in[i], e_in[j]
    c = depth + point[i] * ni + point[j] * nj
    if abs(nj) > abs(ni) and abs(nj) > 1e-9:
        xs = np.array(lo)
        return xs, (c - ni * xs) / nj
    if abs(ni) > 1e-9:
        ys = np.array(hi)
        return (c - nj * ys) / ni, ys
    return [], []
