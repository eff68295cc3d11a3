"""The code's own checks as tests: ruff (lint and format) and the type checker (mypy, configured in pyproject.toml)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _run(*cmd: str) -> subprocess.CompletedProcess:
    # the tools' caches outside the checkout (tests never write into it)
    env = {**os.environ, "RUFF_CACHE_DIR": str(Path.home() / ".cache" / "needlegen-ruff")}
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, env=env)


@pytest.mark.skipif(shutil.which("ruff") is None, reason="ruff is in the test extras")
def test_ruff_lint_and_format():
    lint = _run("ruff", "check", ".")
    assert lint.returncode == 0, lint.stdout + lint.stderr
    fmt = _run("ruff", "format", "--check", ".")
    assert fmt.returncode == 0, fmt.stdout + fmt.stderr


@pytest.mark.slow
def test_type_check():
    pytest.importorskip("mypy")
    res = _run(
        sys.executable,
        "-m",
        "mypy",
        "--no-error-summary",
        "--cache-dir",
        str(Path.home() / ".cache" / "needlegen-mypy"),
    )
    assert res.returncode == 0, res.stdout[-6000:] + res.stderr[-2000:]
