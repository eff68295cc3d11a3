"""What is loaded is what was generated: the library's identity, the metadata's digest, thread rules.

Each fault here was accepted before (issue 15): a library copied over another model's was loaded
and gave wrong forces (or corrupted the heap), edited metadata changed results or crashed, and a
Model shared by threads returned wrong values without an error.
"""

from __future__ import annotations

import json
import shutil
import threading
from pathlib import Path

import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import main
from needlegen.runtime.cfunction import CFunction
from needlegen.store.build import library_path

REPO = Path(__file__).resolve().parents[1]


def _copy(model: ng.Model, root: Path) -> Path:
    """A copy of a built model's folder (with its library) under ``root``."""
    dst = root / model.model_id
    shutil.copytree(model.path, dst, ignore=shutil.ignore_patterns("build"))
    (dst / "build").mkdir()
    shutil.copy2(model.library, dst / "build" / model.library.name)
    record = model.library.with_suffix(".json")
    if record.exists():
        shutil.copy2(record, dst / "build" / record.name)
    return dst


@pytest.mark.parametrize("target, other", [(4, 2), (2, 4)])
def test_a_library_of_another_model_is_refused(models, tmp_path, capsys, monkeypatch, target, other):
    dst = _copy(models(target), tmp_path)
    lib = library_path(dst, json.loads((dst / "metadata.json").read_text())["c_sha256"])
    assert lib.exists()
    shutil.copy2(models(other).library, lib)  # the other model's library under this one's name
    with pytest.raises(ng.CorruptModelError, match=f"built for model 'ritz-n0{other}'"):
        ng.Model(dst)
    monkeypatch.setenv("NEEDLEGEN_MODELS", str(tmp_path))
    assert main(["simulate", "paper-fixed", "--modes", str(target), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "swapped" in err[0] and f"delete {lib}" in err[0]
    assert not (tmp_path / "out" / "paper-fixed.csv").exists()


def _set_E(meta):
    next(r for r in meta["parameters"] if r["name"] == "E")["default"] = 150e9


def _shape(meta):
    meta["functions"]["tip"]["outputs"][0]["shape"] = [30, 1]


EDITS = {
    "a parameter default": _set_E,
    "an output shape": _shape,
    "the layout deleted": lambda meta: meta.pop("layout"),
    "the step count of a batch": lambda meta: meta["layout"].update(batch_steps=7),
    "a NaN": lambda meta: meta["layout"].update(n_elastic=float("nan")),
    "not an object": lambda meta: meta.clear() or meta.update(x=[1]),
}


@pytest.mark.parametrize("what", list(EDITS))
def test_edited_metadata_is_refused(models, tmp_path, what):
    dst = _copy(models(4), tmp_path)
    ng.Model(dst)  # intact: loads
    meta = json.loads((dst / "metadata.json").read_text())
    EDITS[what](meta)
    (dst / "metadata.json").write_text(json.dumps(meta, indent=1))
    with pytest.raises(ng.CorruptModelError, match="metadata.json"):
        ng.Model(dst)
    assert not ng.list_models(tmp_path)[0].ok


def test_metadata_that_is_not_utf8_json_is_refused(models, tmp_path):
    dst = _copy(models(4), tmp_path)
    (dst / "metadata.json").write_bytes(b"\xff\xfe{")
    with pytest.raises(ng.CorruptModelError, match="not valid JSON"):
        ng.Model(dst)
    (dst / "metadata.json").write_text("[" * 100_000)
    with pytest.raises(ng.CorruptModelError, match="not valid JSON"):
        ng.Model(dst)


@pytest.mark.parametrize("content", [b"garbage", b"", b"\x7fELF" + bytes(200)])
def test_a_garbage_library_is_refused(models, tmp_path, content):
    dst = _copy(models(4), tmp_path)
    lib = dst / "build" / models(4).library.name
    lib.write_bytes(content)
    with pytest.raises(ng.CorruptModelError, match="not a loadable shared library"):
        ng.Model(dst)


def test_a_function_whose_signature_differs_from_the_metadata_is_refused(model4):
    sig = json.loads(json.dumps(model4.meta["functions"]["tip"]))
    CFunction(model4._cdll, "tip", sig)  # as recorded: fine
    sig["outputs"][0]["shape"] = [30, 1]
    with pytest.raises(ng.CorruptModelError, match="outputs"):
        CFunction(model4._cdll, "tip", sig)


def test_a_model_shared_by_threads_gives_each_thread_its_own_results(model4):
    n = 20_000
    rng = np.random.default_rng(5)
    inputs = [rng.normal(size=(3, model4.nf)) * 1e-3 for _ in range(2)]
    want = [model4.residual(0.0, *x) for x in inputs]
    wrong = [0, 0]

    def work(i):
        for _ in range(n):
            if not np.array_equal(model4.residual(0.0, *inputs[i]), want[i]):
                wrong[i] += 1

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert wrong == [0, 0]


def test_a_stepper_refuses_a_second_thread_while_it_steps(model4):
    st = model4.stepper()
    st.step()
    st._busy.acquire()  # as if another thread were inside step()
    try:
        with pytest.raises(ng.ConcurrentUseError, match="one Stepper per thread"):
            st.step()
    finally:
        st._busy.release()
    st.step()
    assert st._k == 2
