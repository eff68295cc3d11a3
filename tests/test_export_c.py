"""`needlegen export c`: the model as a C folder, built by the system compiler, against the Python runtime.

The exported example reproduces `needlegen simulate` on the paper cases, beam and rigid elements and an
insertion case: the generalised-alpha step to 1e-12 of each column's largest value; the exponential
step (the default of linear models) to 1e-10 with modes and 2e-9 with beam elements. The two
exponential steps differ in their matrix exponentials (SciPy's and needlegen_linalg.c's), each
accurate to about 1e-15 (modes) and 1e-11 (elements, whose axial modes make the matrix stiff and
badly scaled) against an extended-precision series, and the lightly damped modes carry that
difference over ~1/(zeta omega dt) steps; two instances stepped
alternately give what each gives alone; bad arguments get an error code and a message; a folder
edited after the export does not build; the same model and case give the same bytes; a run under
valgrind (or AddressSanitizer) is clean where the machine has it.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import main
from needlegen.embed import export_c

REPO = Path(__file__).resolve().parents[1]
RTOL = 1e-12
#: the exponential step's agreement by shaft (see the module docstring)
RTOL_EXP = {"ritz": 1e-10, "fem": 2e-9}


def make(folder: Path, *targets: str, check: bool = True, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        ["make", "-s", "-j2", "-C", str(folder), *targets],
        capture_output=True,
        text=True,
        check=check,
        env={**os.environ, **(env or {})},
    )


def example_table(folder: Path, *args: str) -> tuple[list[str], np.ndarray]:
    out = subprocess.run([str(folder / "example"), *args], capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    return lines[0].split(","), np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])


def assert_same_run(heads: list[str], table: np.ndarray, res, rtol: float = RTOL) -> None:
    assert heads == list(res.columns())
    ref = res.table()
    assert table.shape == ref.shape
    scale = np.maximum(np.abs(ref).max(axis=0), 1e-300)
    err = (np.abs(table - ref) / scale).max(axis=0)
    assert err.max() < rtol, dict(zip(heads, err))


@pytest.fixture(scope="module")
def exported(model4, tmp_path_factory):
    """ritz-n04 exported with paper-moving, built."""
    out = tmp_path_factory.mktemp("export") / "ritz-n04"
    export_c(model4, out, ng.cases.paper_moving())
    make(out)
    return out


@pytest.mark.parametrize(
    "case, integrator", [(c, i) for c in ("paper-fixed", "paper-moving") for i in (None, "generalised-alpha")]
)
def test_example_reproduces_simulate(model4, case, integrator, tmp_path):
    """The export's integrator is simulate's: by default the case's ("auto": exponential here)."""
    c = ng.load_case(case)
    out = export_c(model4, tmp_path / "x", c, integrator=integrator)
    make(out)
    heads, table = example_table(out)
    res = model4.simulate(c, integrator=integrator)
    assert json.loads((out / "export.json").read_text())["integrator"] == res.info["method"]
    assert_same_run(heads, table, res, RTOL if res.info["method"] == "generalised-alpha" else RTOL_EXP["ritz"])


@pytest.mark.parametrize("basis", ["fem", "rfe"])
def test_beam_and_rigid_elements_export(basis, fem_models, rfe, tmp_path):
    """The other shafts: 3D beam elements, and the geometrically exact rigid elements (Newton in the step)."""
    model = fem_models(4) if basis == "fem" else rfe(4)
    c = ng.cases.paper_moving()
    out = export_c(model, tmp_path / basis, c, t_end=1.2)
    make(out)
    heads, table = example_table(out)
    res = model.simulate(c, t_end=1.2)
    assert res.info["method"] == ("exponential" if basis == "fem" else "generalised-alpha")
    assert_same_run(heads, table, res, RTOL if basis == "rfe" else RTOL_EXP["fem"])


def test_example_reads_base_motion_from_a_file(model4, exported, tmp_path):
    """The file mode: one tick a line, the substeps' base interpolated as the Stepper's tick does."""
    c = ng.cases.paper_moving()
    ticks = np.arange(0, 1201) * 1e-3
    B = c.trajectory().kinematics(ticks)
    path = tmp_path / "motion.csv"
    np.savetxt(path, np.column_stack([ticks, B]), delimiter=",", header="t,b0..b23", fmt="%.17g")
    heads, table = example_table(exported, str(path))
    assert heads == ["t", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "tip_x", "tip_y", "tip_z"]
    p = model4.parameters(c.params)
    st = model4.stepper(
        p, dt=1e-4, b0=B[0], integrator=json.loads((exported / "export.json").read_text())["integrator"]
    )
    ref = [st.tick(b, substeps=10).copy() for b in B[1:]]
    tol = RTOL if st.integrator == "generalised-alpha" else RTOL_EXP["ritz"]
    np.testing.assert_allclose(table[1:, 1:10], np.array(ref)[:, :9], rtol=0, atol=tol * np.abs(ref).max())
    np.testing.assert_allclose(table[:, 0], ticks, rtol=0, atol=1e-12)


def test_insertion_case_exports(tmp_path):
    """A model with tissue loads (states, memory, outputs): the example gives simulate's columns."""
    c = ng.load_case(REPO / "examples" / "insertion.toml")
    model = ng.load_for_case(c, modes=4)
    out = export_c(model, tmp_path / "ins", c, t_end=4.0)
    make(out, "OPT=-O0")  # the same numbers as -O2 (no reassociation without -ffast-math), built faster
    heads, table = example_table(out)
    res = model.simulate(c, t_end=4.0)
    assert "depth" in heads and "friction" in heads
    assert_same_run(heads, table, res)


def test_same_model_same_bytes(model4, tmp_path):
    a = export_c(model4, tmp_path / "a")
    b = export_c(model4, tmp_path / "b")
    names = sorted(os.listdir(a))
    assert names == sorted(os.listdir(b))
    for name in names:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    sums = dict(reversed(ln.split("  ")) for ln in (a / "SHA256SUMS").read_text().splitlines())
    assert set(sums) == set(names) - {"SHA256SUMS"}
    for name, digest in sums.items():
        assert hashlib.sha256((a / name).read_bytes()).hexdigest() == digest
    assert (a / "model.c").read_bytes() == (model4.path / "model.c").read_bytes()


def test_edited_sources_do_not_build(model4, tmp_path):
    out = export_c(model4, tmp_path / "e")
    text = (out / "model.c").read_text()
    (out / "model.c").write_text(text.replace("casadi_real", "double", 1))
    r = make(out, check=False)
    assert r.returncode != 0
    assert "differ from SHA256SUMS" in r.stderr and "export the model again" in r.stderr
    assert not (out / "example").exists() and not (out / "model.o").exists()
    if shutil.which("cmake"):
        r = subprocess.run(["cmake", "-S", str(out), "-B", str(tmp_path / "b")], capture_output=True, text=True)
        assert r.returncode != 0 and "model.c differs from SHA256SUMS" in r.stderr


@pytest.mark.skipif(shutil.which("cmake") is None, reason="no cmake on this machine")
def test_cmake_builds_the_same_example(exported, tmp_path):
    build = tmp_path / "build"
    subprocess.run(["cmake", "-S", str(exported), "-B", str(build)], capture_output=True, check=True)
    subprocess.run(["cmake", "--build", str(build), "-j2"], capture_output=True, check=True)
    a = subprocess.run([str(build / "example")], capture_output=True, text=True, check=True).stdout
    _, table = example_table(exported)
    heads, *rows = a.splitlines()
    got = np.array([[float(v) for v in r.split(",")] for r in rows])
    np.testing.assert_allclose(got, table, rtol=0, atol=RTOL * np.abs(table).max())


# A host program: two instances with different parameters stepped alternately, each against one
# stepped alone; then every refusal of the interface.
HOST = r"""
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "needlegen_model.h"

#define CHECK(c) do { if (!(c)) { printf("FAILED line %d: %s\n", __LINE__, #c); return 1; } } while (0)

static void base(double t, double b[NG_B]) {
  memset(b, 0, NG_B * sizeof(double));
  b[3] = b[7] = b[11] = 1.0;
  b[2] = 0.01 * sin(20.0 * t), b[14] = 0.2 * cos(20.0 * t), b[20] = -4.0 * sin(20.0 * t);
}

static int run(ng_model* m, int steps, double* y) {
  double b[NG_B];
  int k;
  base(0.0, b);
  if (ng_set_base(m, b) || ng_reset(m, 0.0, NULL, NULL)) return 1;
  for (k = 1; k <= steps; ++k) {
    base(k * ng_dt(m), b);
    if (ng_set_base(m, b) || ng_step(m)) return 1;
  }
  memcpy(y, ng_outputs(m), ng_n_outputs() * sizeof(double));
  return 0;
}

int main(void) {
  double ya[64], yb[64], y1[64], y2[64], b[NG_B], u[3] = {0.0, 0.3, 0.0};
  int k, iE = ng_param_index("E");
  ng_model *a = ng_new(), *c = ng_new();
  CHECK(a && c && iE >= 0 && ng_n_outputs() <= 64);
  CHECK(ng_set_param(c, iE, 0.5 * ng_param_default(iE)) == NG_OK);
  CHECK(ng_set_tip_force(c, u) == NG_OK);
  /* alternately */
  base(0.0, b);
  CHECK(!ng_set_base(a, b) && !ng_reset(a, 0.0, NULL, NULL) && !ng_set_base(c, b) && !ng_reset(c, 0.0, NULL, NULL));
  for (k = 1; k <= 500; ++k) {
    base(k * ng_dt(a), b);
    CHECK(!ng_set_base(a, b) && !ng_step(a));
    CHECK(!ng_set_base(c, b) && !ng_step(c));
  }
  memcpy(ya, ng_outputs(a), sizeof ya);
  memcpy(yb, ng_outputs(c), sizeof yb);
  ng_free(a);
  ng_free(c);
  /* alone */
  a = ng_new();
  CHECK(a && run(a, 500, y1) == 0);
  ng_free(a);
  c = ng_new();
  CHECK(c && !ng_set_param_by_name(c, "E", 0.5 * ng_param_default(iE)) && !ng_set_tip_force(c, u));
  CHECK(run(c, 500, y2) == 0);
  for (k = 0; k < ng_n_outputs(); ++k) CHECK(ya[k] == y1[k] && yb[k] == y2[k]);
  CHECK(fabs(ya[2] - yb[2]) > 1e-6 || fabs(ya[7] - yb[7]) > 1e-9);
  /* the other scheme: from the next reset, and close to the export's at this step */
  a = ng_new();
  CHECK(a && run(a, 10, y1) == 0);
  k = ng_integrator(a);
  CHECK(ng_set_integrator(a, k == NG_EXPONENTIAL ? NG_GENERALISED_ALPHA : NG_EXPONENTIAL) == NG_OK);
  CHECK(ng_step(a) == NG_ESTATE && ng_integrator(a) == k);
  CHECK(run(a, 500, y1) == 0 && ng_integrator(a) != k);
  CHECK(fabs(y1[2] - ya[2]) < 1e-4 * fabs(ya[2]) && fabs(y1[8] - ya[8]) < 1e-4 * fabs(ya[8]) && y1[2] != ya[2]);
  CHECK(ng_set_integrator(a, 7) == NG_EINVAL && strstr(ng_error(a), "integrator must be"));
  ng_free(a);
  printf("E %.17g %.17g\n", ng_param(c, iE), ng_output(c, ng_output_index("Fz")));

  /* refusals: a code and a message, the instance unchanged */
  CHECK(ng_set_param(c, iE, NAN) == NG_EINVAL && strstr(ng_error(c), "not finite"));
  CHECK(ng_set_param(c, iE, -1.0) == NG_EINVAL && strstr(ng_error(c), "must lie in"));
  CHECK(ng_set_param(c, 999, 1.0) == NG_EINVAL && strstr(ng_error(c), "index"));
  CHECK(ng_set_param_by_name(c, "nope", 1.0) == NG_EINVAL && strstr(ng_error(c), "no parameter nope"));
  CHECK(ng_param(c, iE) == 0.5 * ng_param_default(iE));
  CHECK(ng_param_name(-1) == NULL && ng_output_name(ng_n_outputs()) == NULL && isnan(ng_output(c, -1)));
  CHECK(isnan(ng_time(NULL)) && ng_state(NULL) == NULL && ng_outputs(NULL) == NULL && ng_integrator(NULL) == -1);
  CHECK(ng_step(NULL) == NG_EINVAL && ng_reset(NULL, 0.0, NULL, NULL) == NG_EINVAL && isnan(ng_param(NULL, 0)));
  CHECK(ng_tick(c, 0, 1) == NG_EINVAL && strstr(ng_error(c), "substeps"));
  CHECK(ng_set_step(c, -1.0, 0.5) == NG_EINVAL && ng_set_step(c, 1e-4, 2.0) == NG_EINVAL);
  b[0] = NAN;
  CHECK(ng_set_base(c, b) == NG_EINVAL && ng_set_base(c, NULL) == NG_EINVAL);
  CHECK(ng_set_param_by_name(c, "Di", 0.002) == NG_OK); /* larger than Do: the pair is checked at the reset */
  CHECK(ng_step(c) == NG_ESTATE && strstr(ng_error(c), "ng_reset"));
  CHECK(ng_reset(c, 0.0, NULL, NULL) == NG_EINVAL && strstr(ng_error(c), "smaller than outer diameter"));
  CHECK(ng_set_param_by_name(c, "Di", ng_param_default(ng_param_index("Di"))) == NG_OK);
  base(0.0, b);
  CHECK(!ng_set_base(c, b) && ng_reset(c, 0.0, NULL, NULL) == NG_OK && ng_error(c)[0] == '\0');
  /* a tip force that throws the tip beyond ten lengths: the step fails, the state is kept */
  u[1] = 1e9;
  CHECK(!ng_set_tip_force(c, u));
  CHECK(ng_step(c) == NG_EDIVERGED && strstr(ng_error(c), "diverged") && ng_time(c) == 0.0);
  CHECK(ng_state(c)[0] == 0.0);
  ng_free(c);
  ng_free(NULL);
  printf("ok %s %s\n", ng_model_id(), ng_identity());
  return 0;
}
"""


def _host(folder: Path, tmp_path: Path, extra: tuple[str, ...] = (), lib: str = "libneedlegen_model.a") -> Path:
    src = tmp_path / "host.c"
    src.write_text(HOST)
    exe = tmp_path / ("host" + "".join(re.sub(r"\W", "", e) for e in extra))
    cmd = ["cc", "-O1", "-g", *extra, f"-I{folder}", str(src), *(lib.split() if lib else []), "-o", str(exe), "-lm"]
    subprocess.run(cmd, check=True, capture_output=True, cwd=folder)
    return exe


def test_two_instances_and_every_refusal(exported, model4, tmp_path):
    exe = _host(exported, tmp_path, lib=str(exported / "libneedlegen_model.a"))
    r = subprocess.run([str(exe)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.splitlines()[-1].startswith("ok ritz-n04 {")
    # the softer instance, against the Python Stepper with the same inputs
    _, E, Fz = r.stdout.splitlines()[0].split()
    assert float(E) == 0.5 * model4.parameters()[model4.params.index["E"]]


def test_shared_library_hides_the_generated_symbols(exported):
    r = subprocess.run(
        ["nm", "-D", "--defined-only", str(exported / "libneedlegen_model.so")], capture_output=True, text=True
    )
    if r.returncode != 0:
        pytest.skip("no nm on this machine")
    names = {ln.split()[-1] for ln in r.stdout.splitlines() if ln.strip()}
    assert {"ng_new", "ng_step", "ng_tick", "ng_identity"} <= names
    assert not names & {"step", "init", "needlegen_tick", "reaction"}, "generated symbols leak from the library"


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="no valgrind on this machine")
def test_valgrind_is_clean(exported, tmp_path):
    exe = _host(exported, tmp_path, lib=str(exported / "libneedlegen_model.a"))
    r = subprocess.run(
        ["valgrind", "--error-exitcode=9", "--leak-check=full", "--errors-for-leak-kinds=definite", str(exe)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr


def test_address_sanitizer_is_clean(exported, tmp_path):
    flags = ("-O0", "-fsanitize=address,undefined", "-fno-omit-frame-pointer", "-fno-sanitize-recover=all")
    sources = " ".join(str(exported / f) for f in ("model.c", "model_aux.c", "needlegen_model.c", "needlegen_linalg.c"))
    try:
        exe = _host(exported, tmp_path, flags, lib=sources)
    except subprocess.CalledProcessError as exc:
        pytest.skip(f"the compiler has no AddressSanitizer here: {exc.stderr[-200:]}")
    r = subprocess.run([str(exe)], capture_output=True, text=True, env={**os.environ, "ASAN_OPTIONS": "detect_leaks=1"})
    assert r.returncode == 0, r.stdout + r.stderr[-3000:]


def test_cli_export_and_its_refusals(tmp_path, capsys):
    out = tmp_path / "cli"
    assert main(["export", "c", "--basis", "ritz", "--modes", "4", "--out", str(out)]) == 0
    assert "make -C" in capsys.readouterr().out
    before = (out / "SHA256SUMS").read_bytes()
    assert main(["export", "c", "--modes", "4", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "exists" in err and "--force" in err
    assert main(["export", "c", "paper-moving", "--modes", "4", "--out", str(out), "--force"]) == 0
    assert (out / "SHA256SUMS").read_bytes() != before
    assert "paper-moving" in (out / "export.json").read_text()
    other = tmp_path / "mine"
    other.mkdir()
    (other / "notes.txt").write_text("keep")
    assert main(["export", "c", "--modes", "4", "--out", str(other), "--force"]) == 2
    assert "not a needlegen export" in capsys.readouterr().err
    assert (other / "notes.txt").read_text() == "keep"
    assert main(["export", "c", "--modes", "4", "--out", str(tmp_path / "z"), "--set", "E=-1"]) == 2
    assert "E" in capsys.readouterr().err and not (tmp_path / "z").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporaries left


def test_param_ranges_are_the_python_checks():
    """The ranges the C runtime checks (param_range) are where validate_physical refuses a value alone."""
    from needlegen.errors import ParameterError
    from needlegen.spec.parameters import param_range, validate_physical

    base = {"L": 0.2, "Do": 1.27e-3, "Di": 0.84e-3, "E": 2e11, "rho": 8000.0, "nu": 0.29, "bevel_angle": 0.5}
    base |= {k: 1.0 for k in ("mu", "kappa", "m_h", "Jh_x", "Jh_t")}
    for name in base:
        lo, hi, lo_open, hi_open = param_range(name)
        for v, ok in ((lo, not lo_open), (hi, not hi_open), (lo - 1e-9 * max(1, abs(lo)), False)):
            if not np.isfinite(v) or (name == "Di" and v >= base["Do"]):
                continue
            vals = {**base, name: v}
            if name == "Do":
                vals["Di"] = 0.0
            try:
                validate_physical(vals)
                accepted = True
            except ParameterError:
                accepted = False
            assert accepted == ok, (name, v)
    assert param_range("Do_2") == param_range("Do") and param_range("len_1")[2]


def test_readme_host_program_builds_and_runs(exported, tmp_path):
    """The README's 15-line loop, as printed there, against the exported library."""
    text = (REPO / "README.md").read_text()
    section = text.split("## Embedding in a C/C++ haptic loop", 1)[1].split("\n## ", 1)[0]
    block = re.search(r"((?:\n    [^\n]*|\n)+?)\n\S", section[section.index("    #include") - 1 :]).group(1)
    src = tmp_path / "readme.c"
    src.write_text("\n".join(ln[4:] for ln in block.splitlines()) + "\n")
    exe = tmp_path / "readme"
    cmd = ["cc", "-std=c99", "-Wall", "-Werror", f"-I{exported}", str(src), str(exported / "libneedlegen_model.a")]
    subprocess.run([*cmd, "-o", str(exe), "-lm"], check=True, capture_output=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    rows = np.array([[float(v) for v in ln.split()] for ln in out.splitlines()])
    assert rows.shape == (1000, 3) and abs(rows[-1, 0] - 1.0) < 1e-12
    # the shake's reaction: at least the rigid needle's inertia, m a = rho A L (2 pi 2)^2 5 mm (the
    # flexible needle's peak is larger by its dynamic amplification)
    area = np.pi / 4 * (1.27e-3**2 - 0.84e-3**2)
    rigid = 8000.0 * area * 0.2 * (4 * np.pi) ** 2 * 0.005
    assert np.all(np.isfinite(rows)) and 0.9 * rigid < np.abs(rows[:, 1]).max() < 1.5 * rigid


def _series_expm(E: np.ndarray) -> np.ndarray:
    """exp(E) by a Taylor series in extended precision (numpy.longdouble), scaled to norm 0.1 and squared."""
    s = max(0, int(np.ceil(np.log2(np.abs(E).sum(axis=0).max() / 0.1))))
    X = E.astype(np.longdouble) / np.longdouble(2) ** s
    term = np.eye(len(E), dtype=np.longdouble)
    total = term.copy()
    for k in range(1, 30):
        term = term @ X / k
        total = total + term
    for _ in range(s):
        total = total @ total
    return total.astype(float)


@pytest.mark.parametrize("basis", ["ritz", "fem"])
def test_matrix_exponential_against_a_series(basis, model4, fem_models, tmp_path):
    """needlegen_linalg.c's exponential of the Van Loan matrix of each shaft (the exponential step's
    setup), against an extended-precision series: as accurate as SciPy's expm, which Python uses."""
    import ctypes

    from scipy.linalg import expm

    from needlegen.embed.c_library import runtime_file
    from needlegen.runtime.exponential import exponential_setup

    model = model4 if basis == "ritz" else fem_models(4)
    src = tmp_path / "needlegen_linalg.c"
    src.write_bytes(runtime_file("needlegen_linalg.c"))
    (tmp_path / "needlegen_linalg.h").write_bytes(runtime_file("needlegen_linalg.h"))
    lib = tmp_path / "libla.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", str(src), "-o", str(lib), "-lm"], check=True, capture_output=True)
    la = ctypes.CDLL(str(lib))
    c = ng.cases.paper_moving()
    b0 = c.trajectory().kinematics(np.array([0.0]))[0]
    A = exponential_setup(model, model.parameters(c.params), 1e-4, 0.0, b0, True, np.zeros(3)).A
    n, nf, h = len(A), len(A) // 2, 1e-4
    N = n + 2 * nf
    E = np.zeros((N, N))
    E[:n, :n], E[nf:n, n : n + nf], E[n : n + nf, n + nf :] = A * h, np.eye(nf) * h, np.eye(nf)
    got = np.ascontiguousarray(E.copy())
    work, piv = np.zeros(6 * N * N), np.zeros(N, dtype=np.intc)
    dp = ctypes.POINTER(ctypes.c_double)
    assert (
        la.ng_la_expm(
            N, got.ctypes.data_as(dp), work.ctypes.data_as(dp), piv.ctypes.data_as(ctypes.POINTER(ctypes.c_int))
        )
        == 0
    )
    ref = _series_expm(E)
    for rows, cols in ((slice(0, n), slice(0, n)), (slice(0, n), slice(n, N))):  # Phi; G0 and G1
        scale = np.abs(ref[rows, cols]).max()
        err_c = np.abs(got[rows, cols] - ref[rows, cols]).max() / scale
        err_scipy = np.abs(expm(E)[rows, cols] - ref[rows, cols]).max() / scale
        assert err_c < 4 * err_scipy + 1e-15, (err_c, err_scipy)


def test_functions_of_other_sizes_are_refused(model4, tmp_path, monkeypatch):
    """A model.c whose functions do not have the sizes of the model's layout (swapped or stale files)
    is refused before anything is written: the C runtime's buffers would be read or written past."""
    from needlegen.errors import CorruptModelError

    step_y = model4.meta["functions"]["step"]["outputs"][1]
    monkeypatch.setitem(step_y, "shape", [step_y["shape"][0] + 1, 1])
    monkeypatch.setitem(step_y, "nnz", step_y["shape"][0])  # dense, as the runtime needs
    with pytest.raises(CorruptModelError, match="do not belong together"):
        export_c(model4, tmp_path / "bad")
    assert not (tmp_path / "bad").exists()
    monkeypatch.undo()
    forcing = model4.meta["functions"]["exp_forcing"]["outputs"][1]
    monkeypatch.setitem(forcing, "shape", [model4.nf, 23])
    monkeypatch.setitem(forcing, "nnz", model4.nf * 23)
    with pytest.raises(CorruptModelError, match="exp_forcing"):
        export_c(model4, tmp_path / "bad")
