"""Faults of the process around a model: concurrent first use, a killed generation or compilation,
Ctrl-C. Each runs real processes (the CLI in subprocesses) on a models root of its own."""

from __future__ import annotations

import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _default_sigint() -> None:  # a child of a background job inherits SIGINT ignored: restore it
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _cli(root: Path, *args: str, **kw) -> subprocess.Popen:
    env = {**os.environ, "NEEDLEGEN_MODELS": str(root)}
    return subprocess.Popen(
        [sys.executable, "-m", "needlegen.cli", *args],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=_default_sigint,
        **kw,
    )


def _leftovers(root: Path) -> list[Path]:
    return [p for p in root.rglob("*") if p.name.startswith((".tmp-", ".old-"))]


@pytest.mark.slow
def test_two_processes_needing_a_missing_model_derive_it_once(tmp_path):
    procs = [_cli(tmp_path, "generate", "--modes", "3", "--no-compile", "--out", str(tmp_path)) for _ in range(2)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    reused = [out for out, _ in outs if "up to date: reused" in out]
    assert len(reused) == 1, outs  # the second waited for the first and reused its model
    # first use of a missing model from two simulations at once: both run, results equal
    procs = [
        _cli(
            tmp_path,
            "simulate",
            "paper-fixed",
            "--modes",
            "2",
            "--t-end",
            "1.2",
            "--no-plot",
            "--out",
            str(tmp_path / f"r{i}"),
        )
        for i in range(2)
    ]
    outs = [p.communicate(timeout=600) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    assert (tmp_path / "r0" / "paper-fixed.csv").read_bytes() == (tmp_path / "r1" / "paper-fixed.csv").read_bytes()
    assert not _leftovers(tmp_path)


def _timed(root: Path, *args: str) -> float:
    t0 = time.perf_counter()
    proc = _cli(root, *args)
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    return time.perf_counter() - t0


@pytest.mark.slow
def test_a_generation_or_compilation_killed_at_a_random_point_is_recovered(tmp_path):
    """SIGKILL at seeded random points over the measured length of a generation over an existing
    model (``--force``: derivation, writing, the replace of the old folder) and of a compilation;
    each time the folder is complete (old or new) or absent, and the next run recovers it."""
    rng = random.Random(15)
    root = tmp_path / "models"
    clean = REPO / "generated" / "ritz-n01"
    files = ("model.c", "model_aux.c", "casadi.json", "metadata.json")
    gen = ["generate", "--modes", "1", "--force", "--no-compile", "--out", str(root)]
    comp = ["generate", "--modes", "1", "--out", str(root)]
    t_gen = _timed(root, *gen)
    shutil.rmtree(root / "ritz-n01" / "build", ignore_errors=True)
    t_comp = _timed(root, *comp)
    folder = root / "ritz-n01"
    for what, args, length in [("generate", gen, t_gen)] * 3 + [("compile", comp, t_comp)] * 3:
        if what == "compile":
            shutil.rmtree(folder / "build", ignore_errors=True)
        proc = _cli(root, *args)
        time.sleep(rng.uniform(0.4, 1.0) * length)
        proc.send_signal(signal.SIGKILL)
        proc.communicate()
        if folder.exists():  # complete (the old or the new model: the same bytes) or absent, never half
            for name in files:
                assert (folder / name).read_bytes() == (clean / name).read_bytes()
        rerun = _cli(root, *comp)
        _, err = rerun.communicate(timeout=600)
        assert rerun.returncode == 0, err
        assert not _leftovers(root), _leftovers(root)
        for name in files:
            assert (folder / name).read_bytes() == (clean / name).read_bytes()
    sim = _cli(root, "simulate", "paper-fixed", "--modes", "1", "--no-plot", "--out", str(tmp_path / "a"))
    session = Path(os.environ["NEEDLEGEN_MODELS"])
    ref = _cli(session, "simulate", "paper-fixed", "--modes", "1", "--no-plot", "--out", str(tmp_path / "b"))
    for p in (sim, ref):
        assert p.wait(timeout=600) == 0
    assert (tmp_path / "a" / "paper-fixed.csv").read_bytes() == (tmp_path / "b" / "paper-fixed.csv").read_bytes()


def test_stale_temporaries_of_a_dead_writer_are_removed_when_the_lock_is_taken(tmp_path):
    from needlegen.store.locks import model_lock

    junk = [
        tmp_path / ".tmp-ritz-n01~abc123",
        tmp_path / ".old-ritz-n01~xyz",
        tmp_path / "ritz-n01" / "build" / ".tmp-build-q",
    ]
    other = tmp_path / ".tmp-ritz-n01-1234567890~abc"  # another model's (ritz-n01-<hash>): not touched
    for p in (*junk, other):
        p.mkdir(parents=True)
        (p / "half.c").write_text("/* half */")
    with model_lock(tmp_path, "ritz-n01"):
        assert not any(p.exists() for p in junk)
    assert other.exists()


@pytest.mark.slow
def test_ctrl_c_ends_with_one_line_and_writes_nothing(tmp_path):
    proc = _cli(
        Path(os.environ["NEEDLEGEN_MODELS"]),
        "simulate",
        "paper-fixed",
        "--modes",
        "4",
        "--t-end",
        "300",
        "--integrator",
        "generalised-alpha",  # about 30 s here (the exponential step would finish within the 3 s)
        "--no-plot",
        "--out",
        str(tmp_path),
    )
    time.sleep(3.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert err.strip().splitlines()[-1].startswith("needlegen: interrupted") and "Traceback" not in err
    assert not list(tmp_path.iterdir())
