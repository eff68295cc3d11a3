"""Generated models: determinism, the committed models, staleness, corruption, atomic writes, compiler errors."""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import needlegen as ng
from needlegen.codegen.pipeline import casadi_stage, derive_stage, render_stage
from needlegen.store.build import compile_model, find_compiler
from needlegen.store.files import write_model

from .model_files import restamp

REPO = Path(__file__).resolve().parents[1]
# the committed models: the ones .gitignore lets through (every other model, larger element counts,
# custom loads, sensitivity companions, is generated into generated/ on first use and not committed)
COMMITTED = sorted(
    re.fullmatch(r"!/generated/([^/]+)/", line).group(1)
    for line in (REPO / ".gitignore").read_text().splitlines()
    if re.fullmatch(r"!/generated/([^/]+)/", line)
)


FILES = ("model.c", "model_aux.c", "casadi.json", "metadata.json")


def _generate_in_subprocess(root: Path, spec: str, seed: str) -> None:
    code = f"import needlegen as ng, sys; ng.generate(ng.ModelSpec({spec}), root=sys.argv[1], compile=False)"
    env = {**os.environ, "PYTHONHASHSEED": seed}
    subprocess.run([sys.executable, "-c", code, str(root)], check=True, env=env)


@pytest.mark.slow
@pytest.mark.parametrize(
    "spec, name",
    [("modes=2", "ritz-n02"), ("basis='fem', elements=2, segments=(1, 1)", None)],
)
def test_same_spec_gives_the_same_bytes(tmp_path, spec, name):
    _generate_in_subprocess(tmp_path / "a", spec, "1")
    _generate_in_subprocess(tmp_path / "b", spec, "12345")
    name = name or next(p for p in (tmp_path / "a").iterdir() if not p.name.startswith(".")).name
    for f in FILES:
        assert (tmp_path / "a" / name / f).read_bytes() == (tmp_path / "b" / name / f).read_bytes()


@pytest.mark.slow
def test_committed_models_are_what_the_generator_makes_now(tmp_path):
    assert {"ritz-n04", "fem-e04", "fem-e08"} <= set(COMMITTED)
    assert all((REPO / "generated" / name).is_dir() for name in COMMITTED)
    for name in COMMITTED:
        meta = json.loads((REPO / "generated" / name / "metadata.json").read_text())
        spec = ng.ModelSpec.from_json(meta["spec"])
        assert spec.model_id == name
        ng.generate(spec, root=tmp_path, compile=False)
        for f in FILES:
            assert (tmp_path / name / f).read_bytes() == (REPO / "generated" / name / f).read_bytes(), (
                f"generated/{name}/{f} is out of date: run `needlegen generate {spec.cli_args} --force`"
            )


def test_stages_run_separately_and_text_comes_before_side_effects(tmp_path):
    spec = ng.ModelSpec(modes=1)
    rendered = render_stage(spec, casadi_stage(derive_stage(spec)))
    assert "int step(" in rendered.c_source and rendered.metadata["model_id"] == "ritz-n01"
    assert not any(tmp_path.iterdir())
    path = write_model(rendered, tmp_path)
    assert sorted(p.name for p in path.iterdir()) == [
        ".gitignore",
        "casadi.json",
        "metadata.json",
        "model.c",
        "model_aux.c",
    ]
    with pytest.raises(FileExistsError):
        write_model(rendered, tmp_path)


@pytest.fixture(params=["ritz-n01", "fem-e04"])
def model_copy(tmp_path, request):
    dst = tmp_path / request.param
    shutil.copytree(REPO / "generated" / request.param, dst, ignore=shutil.ignore_patterns("build"))
    return dst


def _spec(model_dir: Path) -> ng.ModelSpec:
    return ng.ModelSpec.from_json(json.loads((model_dir / "metadata.json").read_text())["spec"])


@pytest.mark.slow
def test_stale_model_is_detected_and_regenerated_on_request(model_copy):
    spec = _spec(model_copy)
    restamp(model_copy, lambda meta: meta.update(generator_hash="0" * 64))  # made by another generator
    with pytest.raises(ng.StaleModelError, match="--force"):
        ng.Model(model_copy)
    st = ng.list_models(model_copy.parent)
    assert [s.stale for s in st] == [True]
    with pytest.raises(ng.StaleModelError, match=spec.cli_args):
        ng.load_spec(spec, root=model_copy.parent)
    m = ng.load_spec(spec, root=model_copy.parent, rebuild=True)
    assert not ng.list_models(model_copy.parent)[0].stale
    assert m.natural_frequencies()[0] > 0


@pytest.mark.parametrize("name", ["model.c", "model_aux.c"])
def test_corrupt_model_is_refused(model_copy, name):
    src = model_copy / name
    text = src.read_text()
    src.write_text(text + "\n/* edited */\n")
    with pytest.raises(ng.CorruptModelError, match="do not match"):
        ng.Model(model_copy)
    assert not ng.list_models(model_copy.parent)[0].ok
    src.unlink()
    with pytest.raises(ng.CorruptModelError, match=f"{name} is missing"):
        ng.Model(model_copy)
    src.write_text(text)
    (model_copy / "metadata.json").write_text("{ not json")
    with pytest.raises(ng.CorruptModelError, match="not valid JSON"):
        ng.Model(model_copy)
    (model_copy / "metadata.json").unlink()
    with pytest.raises(ng.CorruptModelError, match="no metadata.json"):
        ng.Model(model_copy)


def test_interrupted_write_leaves_nothing_behind(tmp_path, monkeypatch):
    spec = ng.ModelSpec(modes=1)
    rendered = render_stage(spec, casadi_stage(derive_stage(spec)))
    real = Path.write_text

    def failing(self, data, *a, **k):
        if self.name == "metadata.json":
            raise OSError("disk full (simulated)")
        return real(self, data, *a, **k)

    monkeypatch.setattr(Path, "write_text", failing)
    with pytest.raises(OSError, match="simulated"):
        write_model(rendered, tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_missing_compiler_gives_a_clear_error_and_no_library(model_copy, monkeypatch):
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(model_copy))  # a folder with no compiler in it
    with pytest.raises(ng.CompilerError, match="no C compiler found on PATH"):
        find_compiler()
    with pytest.raises(ng.CompilerError, match="apt-get install gcc"):
        ng.Model(model_copy)
    assert not (model_copy / "build").exists() or not any((model_copy / "build").iterdir())


@pytest.mark.parametrize("model_copy", ["ritz-n01"], indirect=True)
def test_a_built_library_loads_on_a_machine_without_a_compiler(model_copy, monkeypatch):
    """A deployed model: built where a compiler is, loaded where none is (the library's record says
    which C sources, flags and CasADi version it was built from)."""
    built = ng.Model(model_copy).library
    assert json.loads(built.with_suffix(".json").read_text())["c_sha256"] == _meta(model_copy)["c_sha256"]
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(model_copy))  # no compiler here
    m = ng.Model(model_copy)
    assert m.library == built and m.natural_frequencies()[0] > 0


@pytest.mark.parametrize("model_copy", ["ritz-n01"], indirect=True)
def test_a_library_for_another_instruction_set_is_not_loaded_without_a_compiler(model_copy, monkeypatch):
    """Built for x86-64-v3 where the CPU has it, the library is not handed to a machine without a compiler
    whose CPU lacks it: none is found (the model says so), rather than one that would crash."""
    from needlegen.store import build

    built = ng.Model(model_copy).library
    flags = json.loads(built.with_suffix(".json").read_text())["flags"]
    assert flags == list(build.host_flags())
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(model_copy))  # no compiler here
    sha = _meta(model_copy)["c_sha256"]
    assert build.find_library(model_copy, sha) == built
    monkeypatch.setattr(build, "_cpu_has_v3", lambda: False)
    expected = built if build.V3_FLAG not in flags else None
    assert build.find_library(model_copy, sha) == expected


def test_portable_builds_are_a_separate_library(monkeypatch):
    """NEEDLEGEN_PORTABLE=1 builds for the baseline instruction set (on x86-64 named explicitly,
    whatever the compiler's default), under its own key."""
    import platform

    from needlegen.store import build

    monkeypatch.setenv("NEEDLEGEN_PORTABLE", "1")
    portable_flags = build.host_flags()
    assert build.V3_FLAG not in portable_flags
    if platform.machine().lower() in ("x86_64", "amd64"):
        assert portable_flags == (*build.BASE_FLAGS, *build.X86_64_FLAGS)
    portable = build.library_key("a" * 64)
    monkeypatch.delenv("NEEDLEGEN_PORTABLE")
    assert (build.library_key("a" * 64) == portable) == (build.host_flags() == portable_flags)


def _meta(model_dir: Path) -> dict:
    return json.loads((model_dir / "metadata.json").read_text())


@pytest.mark.slow
def test_failing_compiler_carries_its_message(model_copy, monkeypatch):
    (model_copy / "model.c").write_text("this is not C;\n")
    monkeypatch.setenv("CC", shutil.which("cc") or shutil.which("gcc"))
    with pytest.raises(ng.CompilerError, match="error"):
        compile_model(model_copy)
    assert [p for p in (model_copy / "build").iterdir()] == []


def test_library_is_named_by_source_compiler_flags_and_casadi(models):
    from needlegen.store.build import library_key

    m = models(1)
    meta = json.loads((m.path / "metadata.json").read_text())
    key = library_key(meta["c_sha256"])
    assert m.library.name == f"libmodel-{key[:16]}.so"
    assert library_key(meta["c_sha256"], ("-fPIC", "-ffast-math")) != key  # other flags, another library
    assert library_key("0" * 64) != key


def test_library_key_changes_with_the_compiler(monkeypatch, tmp_path):
    from needlegen.store import build

    key = build.library_key("a" * 64)
    fake = tmp_path / "mycc"
    fake.write_text("#!/bin/sh\necho 'mycc 9.9'\n")
    fake.chmod(0o755)
    monkeypatch.setenv("CC", str(fake))
    assert build.library_key("a" * 64) != key


def test_generator_hash_covers_every_file_of_the_generating_packages(tmp_path):
    from needlegen.store.hashing import GENERATING_PACKAGES, generator_files, generator_hash

    pkg = REPO / "needlegen"
    walked = {f for sub in GENERATING_PACKAGES for ext in ("*.py", "*.c") for f in (pkg / sub).rglob(ext)}
    assert set(generator_files()) == walked
    assert {"codegen/pipeline.py", "symbolic/fem.py", "shafts/ritz.py", "loads/standard.py", "codegen/c/drivers.c"} <= {
        f.relative_to(pkg).as_posix() for f in walked
    }
    # a plugin from outside the package enters the hash through its source
    plugin = tmp_path / "plugin.py"
    plugin.write_text("x = 1\n")
    assert generator_hash([plugin]) != generator_hash()
