"""The exported C library's step against the Python Stepper and the floor, side by side.

    python benchmarks/c_export.py [--models ritz-4 fem-4] [--steps 20000]

Each model is exported (``needlegen export c``, case paper-moving) into a temporary folder and
built by its Makefile with the flags the Python runtime builds its library with on this machine
(``needlegen.store.build.host_flags``). A C host program linked with the static library times,
per step, with the base kinematics changing at every step (written by the host):

- ``floor``: the generated generalised-alpha ``step`` function called directly in a loop (its
  buffers prepared once, nothing else: no input checks, no tick bookkeeping, no divergence test);
- ``ng_step``: one ``ng_set_base`` + ``ng_step`` per step (the checked interface), with the
  generalised-alpha step (GA) and, where the model has it, the exponential step (exp);
- ``ng_tick 10``: ``ng_set_base`` + ``ng_tick(m, 10, 1)`` per tick, per step, likewise.

In the same process (Python), per step: ``Stepper.step()`` and ``Stepper.tick(substeps=10)``
of the same model and scheme. Each figure is the best of 5 repeats after a warm-up
(``clock_gettime(CLOCK_MONOTONIC)`` in C, ``time.perf_counter`` in Python). The host links the
library's objects (the static archive hides the generated ``step`` it calls for the floor).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import needlegen as ng
from needlegen.embed import export_c
from needlegen.store.build import host_flags

MODELS = {"ritz-4": dict(modes=4), "ritz-12": dict(modes=12), "fem-4": dict(basis="fem", elements=4)}
MODELS["fem-8"] = dict(basis="fem", elements=8)

HOST = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>
#include "needlegen_model.h"

typedef double casadi_real;
typedef long long int casadi_int;
int step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int step_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void base(double t, double* b) {
  memset(b, 0, NG_B * sizeof(double));
  b[3] = b[7] = b[11] = 1.0;
  b[2] = 0.01 * sin(20.0 * t), b[14] = 0.2 * cos(20.0 * t), b[20] = -4.0 * sin(20.0 * t);
}

int main(int argc, char** argv) {
  long n = atol(argv[1]), k;
  int rep, j;
  double best[5] = {1e9, 1e9, 1e9, 1e9, 1e9}, t0, *B = malloc(sizeof(double) * NG_B * (n + 1));
  for (k = 0; k <= n; ++k) base(k * 1e-3, B + NG_B * k);
  for (rep = 0; rep < 6; ++rep) {
    /* floor: the generated step alone */
    ng_model* m = ng_new();
    casadi_int sa, sr, si, sw;
    step_work(&sa, &sr, &si, &sw);
    const casadi_real** arg = calloc(sa, sizeof *arg);
    casadi_real** res = calloc(sr, sizeof *res);
    casadi_int* iw = calloc(si + 1, sizeof *iw);
    casadi_real* w = calloc(sw + 1, sizeof *w);
    double *x = calloc(ng_n_state(), sizeof(double)), *x1 = calloc(ng_n_state(), sizeof(double));
    double y[64], t1 = 0.0, integ[2] = {1e-3, 0.9}, u[3] = {0, 0, 0}, p[256];
    for (j = 0; j < ng_n_params(); ++j) p[j] = ng_param(m, j);
    ng_set_integrator(m, NG_GENERALISED_ALPHA); /* the initial state of the generalised-alpha step */
    ng_set_step(m, 1e-3, 0.9);
    ng_set_base(m, B);
    if (ng_reset(m, 0.0, NULL, NULL)) return printf("reset failed: %s\n", ng_error(m)), 1;
    memcpy(x, ng_state(m), ng_n_state() * sizeof(double));
    arg[0] = x, arg[1] = &t1, arg[2] = integ, arg[4] = p, arg[5] = u;
    res[0] = x1, res[1] = y;
    t0 = now();
    for (k = 1; k <= n; ++k) {
      t1 = k * 1e-3;
      arg[3] = B + NG_B * k;
      step(arg, res, iw, w, 0);
      memcpy(x, x1, ng_n_state() * sizeof(double));
    }
    if (rep) best[0] = fmin(best[0], (now() - t0) / n);
    /* ng_step and ng_tick of 10 substeps, each scheme */
    for (j = 0; j < 2; ++j) {
      if (ng_set_integrator(m, j) != NG_OK) continue; /* no exponential step */
      ng_set_step(m, 1e-3, 0.9);
      ng_set_base(m, B);
      if (ng_reset(m, 0.0, NULL, NULL)) return printf("reset failed: %s\n", ng_error(m)), 1;
      t0 = now();
      for (k = 1; k <= n; ++k) {
        ng_set_base(m, B + NG_B * k);
        if (ng_step(m)) return printf("step failed: %s\n", ng_error(m)), 1;
      }
      if (rep) best[1 + 2 * j] = fmin(best[1 + 2 * j], (now() - t0) / n);
      ng_set_step(m, 1e-4, 0.9);
      ng_set_base(m, B);
      if (ng_reset(m, 0.0, NULL, NULL)) return printf("reset failed: %s\n", ng_error(m)), 1;
      t0 = now();
      for (k = 1; k <= n / 10; ++k) {
        ng_set_base(m, B + NG_B * k);
        if (ng_tick(m, 10, 1)) return printf("tick failed: %s\n", ng_error(m)), 1;
      }
      if (rep) best[2 + 2 * j] = fmin(best[2 + 2 * j], (now() - t0) / (10 * (n / 10)));
    }
    free(arg), free(res), free(iw), free(w), free(x), free(x1);
    ng_free(m);
  }
  for (j = 0; j < 5; ++j) printf("%.6g ", best[j] < 1e9 ? best[j] * 1e6 : NAN);
  printf("\n");
  return 0;
}
"""


def python_costs(model: ng.Model, steps: int, integrator: str) -> tuple[float, float]:
    """us per step of Stepper.step() and Stepper.tick(substeps=10), best of 5 after a warm-up."""
    t = np.arange(steps + 1) * 1e-3
    B = np.zeros((steps + 1, 24))
    B[:, 3] = B[:, 7] = B[:, 11] = 1.0
    B[:, 2], B[:, 14], B[:, 20] = 0.01 * np.sin(20 * t), 0.2 * np.cos(20 * t), -4.0 * np.sin(20 * t)
    best = [np.inf, np.inf]
    for rep in range(6):
        st = model.stepper(dt=1e-3, b0=B[0], integrator=integrator)
        b = st.b
        t0 = time.perf_counter()
        for k in range(1, steps + 1):
            b[:] = B[k]
            st.step()
        one = (time.perf_counter() - t0) / steps
        st = model.stepper(dt=1e-4, b0=B[0], integrator=integrator)
        b = st.b
        t0 = time.perf_counter()
        for k in range(1, steps // 10 + 1):
            b[:] = B[k]
            st.tick(substeps=10)
        tick = (time.perf_counter() - t0) / (10 * (steps // 10))
        if rep:
            best = [min(best[0], one), min(best[1], tick)]
    return best[0] * 1e6, best[1] * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", nargs="+", default=["ritz-4", "fem-4"], choices=list(MODELS))
    ap.add_argument("--steps", type=int, default=20000)
    args = ap.parse_args()
    flags = " ".join(host_flags())
    cc = subprocess.run(["cc", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, {platform.python_version()}, {cc}; CFLAGS {flags}")
    print()
    print("| model | scheme | floor (GA step alone) | ng_step | ng_tick 10 | Stepper.step() | Stepper.tick(10) |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.models:
            model = ng.load(**MODELS[name])
            out = export_c(model, Path(tmp) / name, ng.cases.paper_moving())
            subprocess.run(["make", "-s", "-j2", "-C", str(out), f"CFLAGS={flags}"], check=True)
            (out / "bench.c").write_text(HOST)
            exe = out / "bench"
            objs = [str(out / o) for o in ("model.o", "model_aux.o", "needlegen_model.o", "needlegen_linalg.o")]
            cmd = ["cc", "-O2", *host_flags(), f"-I{out}", str(out / "bench.c"), *objs]
            subprocess.run([*cmd, "-o", str(exe), "-lm"], check=True)
            run = subprocess.run([str(exe), str(args.steps)], capture_output=True, text=True, check=True)
            floor, ga_one, ga_tick, exp_one, exp_tick = map(float, run.stdout.split())
            for scheme, one, tick in (("generalised-alpha", ga_one, ga_tick), ("exponential", exp_one, exp_tick)):
                if np.isnan(one):
                    continue
                py_one, py_tick = python_costs(model, args.steps, scheme)
                print(
                    f"| {model.model_id} | {scheme} | {floor:.3g} us | {one:.3g} us | {tick:.3g} us | "
                    f"{py_one:.3g} us | {py_tick:.3g} us |"
                )


if __name__ == "__main__":
    main()
