"""Studies (needlegen/studies): sampling, Sobol indices, and whole studies on a real Dask LocalCluster.

Fast: the study file's checks, seeded samples (Latin hypercube strata, inverse CDFs, grids),
Sobol indices of the Ishigami function against their closed form. Slow (a LocalCluster of 2
worker processes, no mock): a grid over E whose static tip deflection is the closed form
F L^3 / (3 E I) sample by sample; a non-physical sample recorded as failed; a study stopped after
one chunk resumes with only the missing chunks and gives the same file as a fresh run on one
worker; the example study from the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import main
from needlegen.studies import parse_study, read_results, run_study
from needlegen.studies.analysis import sobol_indices
from needlegen.studies.sampling import salib_problem, samples, to_values, unit_samples

STATIC = """
name = "static"
description = "a tip load from t = 0, heavily damped (mass-proportional: every mode decays at mu / 2)"
[time]
t_end = 0.5
dt = 1e-3
output_dt = 1e-2
[params]
F_B = 0.05
t_B = 0.0
mu = 200.0
kappa = 0.0
"""


def _study(**over) -> dict:
    d = {
        "name": "s",
        "case": "paper-fixed",
        "sampling": {"method": "lhs", "samples": 20, "seed": 7},
        "parameters": {
            "E": {"distribution": "normal", "mean": 193e9, "std": 5e9},
            "F_B": {"distribution": "uniform", "low": 0.1, "high": 0.5},
        },
        "outputs": {"summaries": ["peak_force"]},
    }
    d.update(over)
    return d


def test_samples_are_seeded_and_follow_their_distributions():
    st = parse_study(_study())
    a, b = samples(st), samples(st)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, samples(parse_study(_study(sampling={"method": "lhs", "samples": 20, "seed": 8}))))
    U = unit_samples(st)  # a Latin hypercube: one sample in each of the 20 strata of every column
    for j in range(U.shape[1]):
        assert sorted(np.floor(U[:, j] * 20).astype(int)) == list(range(20))
    np.testing.assert_allclose(a[:, 1], 0.1 + 0.4 * U[:, 1], rtol=1e-15)
    from scipy import stats

    np.testing.assert_allclose(a[:, 0], stats.norm.ppf(U[:, 0], 193e9, 5e9), rtol=1e-15)
    ln = ng.studies.spec.Varied("x", "lognormal", (2.0, 0.5))
    assert to_values(ln, np.array([0.5]))[0] == pytest.approx(2.0)  # the median
    tn = ng.studies.spec.Varied("x", "truncnormal", (0.0, 1.0, -0.5, 2.0))
    v = to_values(tn, np.linspace(1e-9, 1 - 1e-9, 101))
    assert v.min() >= -0.5 and v.max() <= 2.0
    grid = parse_study(
        _study(sampling={"method": "grid"}, parameters={"E": {"values": [1e11, 2e11]}, "F_B": {"values": [1, 2, 3]}})
    )
    X = samples(grid)
    assert grid.runs() == 6 and X.tolist() == [[1e11, 1], [1e11, 2], [1e11, 3], [2e11, 1], [2e11, 2], [2e11, 3]]
    sob = parse_study(_study(sampling={"method": "sobol", "samples": 16, "seed": 1}))
    assert sob.runs() == 16 * 4 and len(samples(sob)) == 64


@pytest.mark.parametrize(
    "change, message",
    [
        ({"bogus": 1}, "unknown key"),
        ({"name": "../x"}, "plain file name"),
        ({"case": "no-such-case"}, "neither a built-in case"),
        ({"sampling": {"method": "magic"}}, "method must be one of"),
        ({"sampling": {"samples": 0}}, "whole number"),
        ({"parameters": {"E": {"distribution": "normal", "mean": 1.0}}}, "missing std"),
        ({"parameters": {"E": {"distribution": "uniform", "low": 2.0, "high": 1.0}}}, "low < high"),
        ({"parameters": {"E": {"values": [1.0]}}}, "needs \\[sampling\\] method = 'grid'"),
        ({"outputs": {"summaries": ["peak_fun"]}}, "unknown summary"),
        ({"parameters": {}}, "at least one parameter"),
        ({"name": "a\nb"}, "plain file name"),
        ({"sampling": {"method": "sobol", "samples": 20}}, "power of 2"),
        ({"sampling": {"method": "grid", "samples": 4}, "parameters": {"E": {"values": [1.0]}}}, "do not apply"),
        ({"outputs": {"summaries": ["peak_force", "peak_force"]}}, "more than once"),
        ({"run": {"workers": 3}}, "unknown key\\(s\\) workers"),
    ],
)
def test_a_bad_study_is_refused_with_the_reason(change, message):
    with pytest.raises(ng.CaseError, match=message):
        parse_study(_study(**change))


def test_sobol_indices_of_the_ishigami_function_match_the_closed_form():
    """Ishigami (a = 7, b = 0.1) on U(-pi, pi)^3: S1 = (0.3139, 0.4424, 0), ST = (0.5576, 0.4424, 0.2437)."""
    a, b = 7.0, 0.1
    st = parse_study(
        _study(
            sampling={"method": "sobol", "samples": 4096, "seed": 3},
            parameters={f"x{i}": {"distribution": "uniform", "low": -math.pi, "high": math.pi} for i in (1, 2, 3)},
        )
    )
    X = samples(st)
    Y = np.sin(X[:, 0]) + a * np.sin(X[:, 1]) ** 2 + b * X[:, 2] ** 4 * np.sin(X[:, 0])
    V = a**2 / 8 + b * math.pi**4 / 5 + b**2 * math.pi**8 / 18 + 0.5
    V1, V2 = 0.5 * (1 + b * math.pi**4 / 5) ** 2, a**2 / 8
    V13 = b**2 * math.pi**8 * (1 / 18 - 1 / 50)
    S1 = np.array([V1, V2, 0.0]) / V
    ST = np.array([V1 + V13, V2, V13]) / V
    got = sobol_indices(salib_problem(st), Y, seed=3)
    assert np.all(np.abs(got["S1"] - S1) < np.maximum(3 * got["S1_conf"], 0.02)), (got["S1"], S1)
    assert np.all(np.abs(got["ST"] - ST) < np.maximum(3 * got["ST_conf"], 0.02)), (got["ST"], ST)


@pytest.mark.slow
def test_a_study_on_a_local_cluster_matches_the_closed_form_records_failures_and_resumes(tmp_path):
    case = tmp_path / "static.toml"
    case.write_text(STATIC)
    text = {
        "name": "stiffness",
        "case": str(case),
        "model": {"basis": "ritz", "modes": 4},
        "sampling": {"method": "grid"},
        "parameters": {"E": {"values": [150e9, 175e9, 193e9, 210e9, 230e9, -1e9]}},
        "outputs": {"summaries": ["final(tip_z)", "peak_force"], "histories": ["tip_z"]},
        "run": {"chunk": 2},
    }
    study = parse_study(text)
    out = tmp_path / "a"
    first = run_study(study, out=out, workers=2, max_chunks=1)  # stopped after one chunk
    assert first.info["chunks_missing"] == 2 and first.info["chunks_run"] == 1 and not first.complete
    with pytest.raises(ng.CaseError, match="run it again to finish it"):
        len(first)
    assert not (out / "stiffness.parquet").exists() and (out / "stiffness.parts").is_dir()
    res = run_study(study, out=out, workers=2)  # resumed: only the two missing chunks run
    assert res.info["chunks_run"] == 2 and not (out / "stiffness.parts").exists()
    assert (out / "stiffness.parquet").exists() and (out / "stiffness.png").exists()
    cols = res.columns
    assert cols["status"].tolist() == ["ok"] * 5 + ["failed"]
    assert "E" in cols["error"][5] and cols["error"][:5].tolist() == [""] * 5
    assert np.isnan(cols["peak_force"][5])
    m = ng.load(modes=4)
    p = m.parameters()
    L, Do, Di = (float(p[m.params.index[k]]) for k in ("L", "Do", "Di"))
    inertia = math.pi * (Do**4 - Di**4) / 64
    closed = 0.05 * L**3 / (3 * cols["E"][:5] * inertia)  # F L^3 / (3 E I), sample by sample
    np.testing.assert_allclose(cols["final(tip_z)"][:5], closed, rtol=2e-3)
    assert len(cols["history_tip_z"][0]) == len(res.t) == 51
    again = read_results(out / "stiffness.parquet")
    np.testing.assert_array_equal(again.columns["final(tip_z)"], cols["final(tip_z)"])
    # the same study on one worker, from scratch: the same numbers
    one = run_study(study, out=tmp_path / "b", workers=1, report=False)
    for c in ("E", "final(tip_z)", "peak_force", "status"):
        np.testing.assert_array_equal(one.columns[c], cols[c])
    summary = json.loads((out / "stiffness-summary.json").read_text())
    assert summary["runs"] == 6 and summary["failed"] == 1 and summary["statistics"]["peak_force"]["n"] == 5
    # the parts of another version of the study are not mixed in (with no results file to reuse)
    (out / "stiffness.parquet").unlink()
    (out / "stiffness.parts").mkdir()
    (out / "stiffness.parts" / "study.json").write_text(json.dumps({"digest": "other"}))
    with pytest.raises(ng.CaseError, match="another version of study"):
        run_study(study, out=out, workers=1)


@pytest.mark.slow
def test_the_example_study_runs_from_the_command_line(tmp_path, capsys):
    from pathlib import Path

    example = Path(__file__).resolve().parents[1] / "examples" / "study.toml"
    assert main(["study", str(example), "--workers", "2", "--out", str(tmp_path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["runs"] == 256 and data["failed"] == 0 and data["workers"] == 2
    res = read_results(data["parquet"])
    assert len(res) == 256 and set(res.columns["status"]) == {"ok"}
    assert Path(data["png"]).exists() and Path(data["summary"]).exists()
    assert main(["study", str(tmp_path / "missing.toml")]) == 2
    assert "is not a study file" in capsys.readouterr().err


@pytest.mark.slow
def test_a_worker_without_the_clients_files_gets_the_model_shipped(tmp_path, monkeypatch):
    """The model's sources travel to a worker that cannot see the client's folder: written to a
    models root of the worker's own, compiled there, checked by hash."""
    import dataclasses

    from needlegen.studies import worker

    model = ng.load(modes=2)
    shipped = dataclasses.replace(worker.ship(model), origin=str(tmp_path / "elsewhere" / model.model_id))
    monkeypatch.setattr(worker.tempfile, "tempdir", str(tmp_path))
    monkeypatch.setattr(worker, "_LOADED", {})
    got = worker.model_of(shipped)
    assert str(tmp_path) in str(got.path) and got.meta["c_sha256"] == model.meta["c_sha256"]
    case = ng.cases.paper_fixed().with_time(t_end=0.2, dt=1e-3)
    a, b = got.simulate(case), model.simulate(case)
    np.testing.assert_array_equal(a.column("Fz"), b.column("Fz"))
    bad = dataclasses.replace(shipped, c_sha256="0" * 64)
    with pytest.raises(ng.CorruptModelError, match="not the client's"):
        worker.model_of(bad)


@pytest.mark.slow
def test_a_study_on_an_existing_scheduler(tmp_path):
    """--scheduler: a Dask scheduler started apart (here a LocalCluster of one worker, by address)."""
    from distributed import LocalCluster

    study = parse_study(_study(sampling={"method": "lhs", "samples": 8, "seed": 1}, run={"chunk": 4}))
    study = dataclasses_replace(study, case="paper-fixed")
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=":0", processes=True) as cluster:
        res = run_study(study, out=tmp_path / "a", scheduler=cluster.scheduler_address, report=False)
    assert res.info["workers"] == 1 and list(res.columns["status"]) == ["ok"] * 8
    local = run_study(study, out=tmp_path / "b", workers=1, report=False)
    np.testing.assert_array_equal(local.columns["peak_force"], res.columns["peak_force"])
    with pytest.raises(ng.CaseError, match="cannot reach the Dask scheduler"):
        run_study(study, out=tmp_path / "c", scheduler="tcp://127.0.0.1:9", report=False)
    with pytest.raises(ng.CaseError, match="cannot reach the Dask scheduler"):
        run_study(study, out=tmp_path / "c", scheduler="bogus", report=False)
    with pytest.raises(ng.CaseError, match="not both"):
        run_study(study, out=tmp_path / "c", scheduler="tcp://127.0.0.1:9", workers=2)
    with pytest.raises(ng.CaseError, match="max_chunks"):
        run_study(study, out=tmp_path / "c", max_chunks=0)
    assert not (tmp_path / "c").exists()  # refused before anything was written


def dataclasses_replace(obj, **kw):
    import dataclasses

    return dataclasses.replace(obj, **kw)
