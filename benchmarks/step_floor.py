"""The cost of a step against its floor, and of a haptic tick from Python, side by side.

    python benchmarks/step_floor.py [--models ritz-4 ritz-12 fem-8 fem-16] [--steps 20000]

Floor: a hand-written C update with precomputed matrices of the exponential step's size,
z <- [Phi | W0 | W1] [z; w_prev; w] + c, N steps in one call, compiled here with the model
library's compiler in three plain variants (one sum a row at -O2; the same at -O3 -march=native;
four partial sums a row at -O2, the loop the model's kernel uses); the fastest is the floor.
Against it, per step, in the same process:

- ``exp loop``: the model's compiled exponential loop (``needlegen_exp_steps``) over N steps of a
  moving base, outputs once at the end (``ExponentialStep.run``, so with its check of the block's
  orientation); ``exp + y``: the same with the outputs (``exp_out``) at every step;
- ``ga batch``: the compiled generalised-alpha batch (``batch``, ``batch_steps`` steps a call);
- ``tick k``: ``Stepper.tick(substeps=k)`` from Python, per call (generalised-alpha and
  exponential), and ``Stepper.step()``.

Each figure is the best of 5 repeats after a warm-up (wall time, ``time.perf_counter``).
"""

from __future__ import annotations

import argparse
import ctypes
import platform
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import needlegen as ng
from needlegen.runtime.exponential import ExponentialStep
from needlegen.store.build import find_compiler

MODELS = {
    "ritz-4": dict(modes=4),
    "ritz-12": dict(modes=12),
    "fem-8": dict(basis="fem", elements=8),
    "fem-16": dict(basis="fem", elements=16),
}

FLOOR_C = r"""
#include <string.h>
/* N steps of z <- M [z; w_prev; w] + c, M row-major n x (n + 2 m); v = [z; w_prev; w] */
void floor_naive(long n, long m, const double* M, const double* c, double* v, const double* W, long N, double* z1) {
  long k, i, j, cols = n + 2 * m;
  for (k = 0; k < N; ++k) {
    memcpy(v + n + m, W + k * m, m * sizeof(double));
    for (i = 0; i < n; ++i) {
      double s = c[i];
      for (j = 0; j < cols; ++j) s += M[i * cols + j] * v[j];
      z1[i] = s;
    }
    memcpy(v, z1, n * sizeof(double));
    memcpy(v + n, v + n + m, m * sizeof(double));
  }
}
void floor_sums(long n, long m, const double* M, const double* c, double* v, const double* W, long N, double* z1) {
  long k, i, j, cols = n + 2 * m;
  for (k = 0; k < N; ++k) {
    memcpy(v + n + m, W + k * m, m * sizeof(double));
    for (i = 0; i < n; ++i) {
      const double* a = M + i * cols;
      double s0 = c[i], s1 = 0, s2 = 0, s3 = 0;
      for (j = 0; j + 3 < cols; j += 4) {
        s0 += a[j] * v[j]; s1 += a[j + 1] * v[j + 1]; s2 += a[j + 2] * v[j + 2]; s3 += a[j + 3] * v[j + 3];
      }
      for (; j < cols; ++j) s0 += a[j] * v[j];
      z1[i] = (s0 + s1) + (s2 + s3);
    }
    memcpy(v, z1, n * sizeof(double));
    memcpy(v + n, v + n + m, m * sizeof(double));
  }
}
"""


def _best(fn, repeats: int = 5) -> float:
    fn()
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return min(out)


def _floors(tmp: Path) -> dict[str, ctypes.CDLL]:
    src = tmp / "floor.c"
    src.write_text(FLOOR_C)
    cc = find_compiler()
    libs = {}
    for tag, flags in (("O2", ["-O2"]), ("O3-native", ["-O3", "-march=native"])):
        so = tmp / f"floor-{tag}.so"
        subprocess.run([*cc, *flags, "-fPIC", "-shared", str(src), "-o", str(so)], check=True)
        libs[tag] = ctypes.CDLL(str(so))
    return libs


def _floor_us(libs, n: int, m: int, N: int) -> tuple[float, str]:
    rng = np.random.default_rng(0)
    M = rng.standard_normal((n, n + 2 * m)) * (0.5 / np.sqrt(n + 2 * m))
    c, v, z1 = rng.standard_normal(n), np.zeros(n + 2 * m), np.zeros(n)
    W = rng.standard_normal((N, m))
    args = [ctypes.c_long(n), ctypes.c_long(m)] + [ctypes.c_void_p(a.ctypes.data) for a in (M, c, v, W)]
    best = (np.inf, "")
    for tag, fname in (("O2", "floor_naive"), ("O3-native", "floor_naive"), ("O2", "floor_sums")):
        f = getattr(libs[tag], fname)
        t = _best(lambda f=f: f(*args, ctypes.c_long(N), ctypes.c_void_p(z1.ctypes.data))) / N * 1e6
        best = min(best, (t, f"{fname} {tag}"))
    return best


def _row(key: str, N: int, libs) -> str:
    """The table row of one model."""
    model = ng.load(**MODELS[key])
    nf = model.nf
    p = model.parameters({"F_B": 0.05})
    b0, z, u0 = ng.identity_base(), np.zeros(nf), np.zeros(3)
    B, U = np.tile(b0, (N, 1)), np.zeros((N, 3))
    B[:, 18:21] = np.sin(np.arange(N))[:, None] * [0.0, 0.1, 0.2]  # a moving base: live inputs

    e = ExponentialStep(model, p, 1e-3, 0.0, z, z, b0, u0)  # one run, continued by every call
    Y1, YN = np.empty((N, e.ny + 1)), np.empty((1, e.ny + 1))
    n, m = 2 * nf, len(e.live)
    exp_loop = _best(lambda: e.run(B, U, N, YN)) / N * 1e6
    exp_y = _best(lambda: e.run(B, U, 1, Y1)) / N * 1e6
    floor, variant = _floor_us(libs, n, m, N)
    batch = model.new_cfunction("batch")
    nb = int(model.layout["batch_steps"])
    batch.set("integ", (1e-3, 0.9))
    batch.set("p", p)
    batch.set("b1", np.tile(b0, (nb, 1)))
    ga_batch = _best(batch) / nb * 1e6
    ticks = []
    for integ in ("generalised-alpha", "exponential"):
        st = model.stepper(p, dt=1e-3, integrator=integ)
        for k in (1, 10):
            calls = max(200, N // (10 * k))
            ticks.append(_best(lambda st=st, k=k, c=calls: [st.tick(substeps=k) for _ in range(c)]) / calls * 1e6)
    st = model.stepper(p, dt=1e-3)
    ga_step = _best(lambda: [st.step() for _ in range(2000)]) / 2000 * 1e6
    cells = [f"{key:<8}", f"{n:4d}", f"{m:3d}", f"{floor:7.3f}", f"{exp_loop:9.3f}", f"{exp_loop / floor:6.2f}"]
    cells += [f"{exp_y:8.3f}", f"{ga_batch:9.3f}", *(f"{t:{w}.2f}" for t, w in zip(ticks, (9, 10, 10, 11)))]
    return " ".join([*cells, f"{ga_step:8.2f}", f" {variant}"])


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", nargs="+", default=["ritz-4", "ritz-12", "fem-8"], choices=sorted(MODELS))
    ap.add_argument("--steps", type=int, default=20000)
    args = ap.parse_args(argv)
    print(
        f"needlegen step and tick costs on {platform.machine()} {platform.processor() or ''} "
        f"(Python {platform.python_version()}); us per step (tick and step columns: us per call)"
    )
    cols = [("model", "<8"), ("n", ">4"), ("m", ">3"), ("floor", ">7"), ("exp loop", ">9"), ("ratio", ">6")]
    cols += [("exp + y", ">8"), ("ga batch", ">9"), ("ga tick1", ">9"), ("ga tick10", ">10")]
    cols += [("exp tick1", ">10"), ("exp tick10", ">11"), ("ga step", ">8")]
    print(" ".join(f"{name:{fmt}}" for name, fmt in cols) + "  floor variant")
    with tempfile.TemporaryDirectory() as tmp:
        libs = _floors(Path(tmp))
        for key in args.models:
            print(_row(key, args.steps, libs), flush=True)


if __name__ == "__main__":
    main()
