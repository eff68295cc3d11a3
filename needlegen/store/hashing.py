"""Hashes that identify what a model was made from: the generator's sources and a model's C files.

The generator hash covers every Python source of the generating stages, found by walking their
packages (:data:`GENERATING_PACKAGES`), not by a hand-kept list, plus the source of any shaft or
load plugin registered from outside needlegen; a model made by other sources is stale. The C
digest covers the model's C files (name and content, in :data:`C_FILES` order).
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable
from pathlib import Path

__all__ = ["C_FILES", "GENERATING_PACKAGES", "generator_files", "generator_hash", "sources_digest", "digest_of_texts"]

_PKG = Path(__file__).resolve().parent.parent
#: Subpackages of needlegen whose sources decide a model folder (every .py file in them): the spec,
#: the plugins, the derivation, the code generation and the folder format with its digests. They
#: import no other part of needlegen (a test checks it), so nothing outside them can change a model.
GENERATING_PACKAGES = ("spec", "shafts", "loads", "symbolic", "codegen", "store")

#: The C files of a model, in hash order, and the optimisation each is compiled with: the functions
#: of the stepping and simulation loops at -O2; the analysis functions (Jacobians, full-system
#: matrices), which are large and called rarely, without optimisation, which compiles them several
#: times faster (gcc's -O2 time grows faster than linearly with the size of a function).
C_FILES: dict[str, tuple[str, ...]] = {"model.c": ("-O2",), "model_aux.c": ("-O0",)}


def generator_files() -> list[Path]:
    """Every source file of the generating stages, sorted by path relative to the package."""
    files = [f for sub in GENERATING_PACKAGES for f in (_PKG / sub).rglob("*.py")]
    return sorted(files, key=lambda f: f.relative_to(_PKG).as_posix())


def generator_hash(extra: Iterable[Path | str] = ()) -> str:
    """sha256 over the generator's own sources (relative name and content) and ``extra`` plugin files."""
    h = hashlib.sha256()
    for f in generator_files():
        h.update(f.relative_to(_PKG).as_posix().encode() + b"\0" + f.read_bytes() + b"\0")
    for f in sorted({Path(p).resolve() for p in extra}):
        h.update(b"plugin:" + f.name.encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


def sources_digest(model_dir: Path) -> str:
    """sha256 over the model's C files; raises :class:`~needlegen.errors.CorruptModelError` naming a missing file."""
    from ..errors import CorruptModelError

    data = {}
    for name in C_FILES:
        f = Path(model_dir) / name
        if not f.exists():
            raise CorruptModelError(f"{f} is missing; regenerate the model with `needlegen generate ... --force`")
        data[name] = f.read_bytes()
    return _digest(data)


def digest_of_texts(texts: dict[str, str]) -> str:
    """The same digest for C texts not yet written (name -> text)."""
    return _digest({name: texts[name].encode() for name in C_FILES})


def _digest(data: dict[str, bytes]) -> str:
    h = hashlib.sha256()
    for name in C_FILES:
        h.update(name.encode() + b"\0" + data[name] + b"\0")
    return h.hexdigest()
