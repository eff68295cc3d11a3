"""What is loaded is what was generated: the library's identity, the metadata's digest, thread rules.

Each fault here was accepted before (issue 15): a library copied over another model's was loaded
and gave wrong forces (or corrupted the heap), edited metadata changed results or crashed, and a
Model shared by threads returned wrong values without an error.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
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
    with pytest.raises(ng.CorruptModelError, match="not the library its build record describes"):
        ng.Model(dst)
    monkeypatch.setenv("NEEDLEGEN_MODELS", str(tmp_path))
    assert main(["simulate", "paper-fixed", "--modes", str(target), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "truncated or replaced" in err[0] and f"delete {lib}" in err[0]
    assert not (tmp_path / "out" / "paper-fixed.csv").exists()
    # its record copied too (the library and record of another model): the identity refuses it
    shutil.copy2(models(other).library.with_suffix(".json"), lib.with_suffix(".json"))
    with pytest.raises(ng.CorruptModelError, match="built from other C files"):
        ng.Model(dst)
    # and a record rewritten to claim this model's sources: the library's own identity refuses it
    record = json.loads(lib.with_suffix(".json").read_text())
    record["c_sha256"] = json.loads((dst / "metadata.json").read_text())["c_sha256"]
    lib.with_suffix(".json").write_text(json.dumps(record))
    with pytest.raises(ng.CorruptModelError, match=f"built for model 'ritz-n0{other}'.*swapped"):
        ng.Model(dst)
    lib.with_suffix(".json").write_text(json.dumps({**record, "c_sha256": "0" * 64}))
    assert not ng.list_models(tmp_path)[0].built
    # generate, the repair command, rebuilds it; then it loads and runs
    assert main(["generate", "--modes", str(target), "--out", str(tmp_path)]) == 0
    assert "up to date: reused" in capsys.readouterr().out
    assert ng.list_models(tmp_path)[0].built
    # (a fresh process: this one keeps the library it dlopen-ed at that path)
    code = f"import needlegen as ng; print(ng.Model({str(dst)!r}).nf)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert int(out) == 2 * target


def test_a_truncated_library_is_refused_before_it_is_loaded(models, tmp_path):
    dst = _copy(models(4), tmp_path)
    lib = dst / "build" / models(4).library.name
    data = lib.read_bytes()
    for cut in (100_000, 4096, len(data) - 1):  # dlopen of a truncated ELF file can crash the process
        lib.write_bytes(data[:cut])
        with pytest.raises(ng.CorruptModelError, match="truncated or replaced"):
            ng.Model(dst)
    lib.unlink()
    lib.with_suffix(".json").unlink()
    (dst / "build" / "x").mkdir()
    ng.Model(dst)  # missing: rebuilt from the C files


def test_a_folder_holding_another_model_is_refused(models, tmp_path, capsys, monkeypatch):
    src = _copy(models(2), tmp_path / "x")
    shutil.copytree(src, tmp_path / "ritz-n04")  # ritz-n02's folder under ritz-n04's name
    with pytest.raises(ng.CorruptModelError, match="holds model 'ritz-n02', not 'ritz-n04'"):
        ng.Model(tmp_path / "ritz-n04")
    with pytest.raises(ng.CorruptModelError, match="holds model"):
        ng.load(modes=4, root=tmp_path)
    monkeypatch.setenv("NEEDLEGEN_MODELS", str(tmp_path))
    assert main(["generate", "--modes", "4", "--no-compile", "--out", str(tmp_path)]) == 2
    assert "corrupt" in capsys.readouterr().err


def test_edited_c_with_its_recorded_hash_is_refused(models, tmp_path):
    """Editing model.c and rewriting c_sha256 to match is not enough: the identity covers the C text."""
    import hashlib

    from needlegen.store.hashing import digest_of_texts

    dst = _copy(models(4), tmp_path)
    text = (dst / "model.c").read_text()
    edited = text.replace("1.", "2.", 1)
    assert edited != text
    (dst / "model.c").write_text(edited)
    meta = json.loads((dst / "metadata.json").read_text())
    texts = {"model.c": edited, "model_aux.c": (dst / "model_aux.c").read_text()}
    meta["c_sha256"] = digest_of_texts(texts)
    meta["c_files"]["model.c"] = hashlib.sha256(edited.encode()).hexdigest()
    (dst / "metadata.json").write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n")
    with pytest.raises(ng.CorruptModelError, match="edited after generation"):
        ng.Model(dst)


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
    "a key removed": lambda meta: meta.pop("parameters"),
}


@pytest.mark.parametrize("what", list(EDITS))
def test_edited_metadata_is_refused(models, tmp_path, what):
    dst = _copy(models(4), tmp_path)
    ng.Model(dst)  # intact: loads
    meta = json.loads((dst / "metadata.json").read_text())
    EDITS[what](meta)
    (dst / "metadata.json").write_text(json.dumps(meta, indent=1))
    with pytest.raises(ng.CorruptModelError, match="metadata.json|edited after generation"):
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
    (dst / "metadata.json").write_text("[1, 2]")
    with pytest.raises(ng.CorruptModelError, match="not a JSON object"):
        ng.Model(dst)


@pytest.mark.parametrize("content", [b"garbage", b"", b"\x7fELF" + bytes(200)])
def test_a_garbage_library_is_refused(models, tmp_path, content):
    dst = _copy(models(4), tmp_path)
    lib = dst / "build" / models(4).library.name
    lib.write_bytes(content)
    with pytest.raises(ng.CorruptModelError, match="truncated or replaced"):
        ng.Model(dst)
    # with a record that matches it (as if built so): the loader refuses it, one error, no crash
    from needlegen.store.build import _file_identity

    record = json.loads(lib.with_suffix(".json").read_text())
    lib.with_suffix(".json").write_text(json.dumps({**record, **_file_identity(lib)}))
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
    inside, leave = threading.Event(), threading.Event()
    compiled = st._tick_fn

    def slow_step(*args):  # the compiled step, held open until the main thread has tried its own
        inside.set()
        leave.wait(10)
        return compiled(*args)

    st._tick_fn = slow_step
    first = threading.Thread(target=st.step)
    first.start()
    assert inside.wait(10)
    try:
        with pytest.raises(ng.ConcurrentUseError, match="one Stepper per thread"):
            st.step()  # a second thread while the first is inside step()
    finally:
        leave.set()
        first.join()
    st._tick_fn = compiled
    st.tick(substeps=2)
    assert st.k == 4
