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


def _cli(root: Path, *args: str, **kw) -> subprocess.Popen:
    env = {**os.environ, "NEEDLEGEN_MODELS": str(root)}
    return subprocess.Popen(
        [sys.executable, "-m", "needlegen.cli", *args],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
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


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_generation_or_compilation_killed_at_a_random_point_is_recovered(tmp_path, seed):
    rng = random.Random(seed)
    root = tmp_path / "models"
    clean = REPO / "generated" / "ritz-n01"
    for what in ("generate", "compile"):
        if what == "generate":  # killed while deriving, rendering or writing the model folder
            args = ["generate", "--modes", "1", "--force", "--no-compile", "--out", str(root)]
        else:  # the model is there: killed while compiling it
            shutil.rmtree(root / "ritz-n01" / "build", ignore_errors=True)
            args = ["generate", "--modes", "1", "--out", str(root)]
        proc = _cli(root, *args)
        time.sleep(rng.uniform(0.3, 4.0) if what == "generate" else rng.uniform(0.6, 2.5))
        proc.send_signal(signal.SIGKILL)
        proc.communicate()
        folder = root / "ritz-n01"
        if folder.exists():  # complete or absent, never half-written
            for name in ("model.c", "model_aux.c", "casadi.json", "metadata.json"):
                assert (folder / name).read_bytes() == (clean / name).read_bytes()
        rerun = _cli(root, "generate", "--modes", "1", "--out", str(root))
        out, err = rerun.communicate(timeout=600)
        assert rerun.returncode == 0, err
        assert not _leftovers(root), _leftovers(root)
        for name in ("model.c", "model_aux.c", "casadi.json", "metadata.json"):
            assert (folder / name).read_bytes() == (clean / name).read_bytes()
    sim = _cli(root, "simulate", "paper-fixed", "--modes", "1", "--no-plot", "--out", str(tmp_path / "a"))
    ref = _cli(
        Path(os.environ["NEEDLEGEN_MODELS"]),
        "simulate",
        "paper-fixed",
        "--modes",
        "1",
        "--no-plot",
        "--out",
        str(tmp_path / "b"),
    )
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
