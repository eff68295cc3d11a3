"""Hashes that identify what a model was made from: the generator's sources and a model's C files.

The generator hash covers every Python source of the generating stages, found by walking their
packages (:data:`GENERATING_PACKAGES`), not by a hand-kept list, plus the source of any shaft or
load plugin registered from outside needlegen; a model made by other sources is stale. The C
digest covers the model's C files (name and content, in :data:`C_FILES` order).

The metadata digest covers everything in ``metadata.json`` that the runtime trusts (all of it
but the keys derived from the C text, :data:`C_DERIVED_KEYS`). The C text carries it, with the
digest of the rest of the C text, in the model's identity (:func:`identity_text`), returned by
the compiled function :data:`IDENTITY_SYMBOL`: a library answers which model, which metadata and
which C it was built for, so a library copied over another model's, metadata edited after
generation or C edited with its recorded hash is refused on load.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

__all__ = [
    "C_FILES",
    "C_DERIVED_KEYS",
    "GENERATING_PACKAGES",
    "IDENTITY_SYMBOL",
    "generator_files",
    "generator_hash",
    "sources_digest",
    "digest_of_texts",
    "metadata_digest",
    "identity_text",
    "body_digest",
    "c_string_literal",
    "IDENTITY_MARKER",
]

_PKG = Path(__file__).resolve().parent.parent
#: Subpackages of needlegen whose sources decide a model folder (every .py and .c file in them): the spec,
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
    files = [f for sub in GENERATING_PACKAGES for ext in ("*.py", "*.c") for f in (_PKG / sub).rglob(ext)]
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


#: Keys of metadata.json computed from the C text (so not covered by the digest the C text carries).
C_DERIVED_KEYS = ("c_sha256", "c_files", "c_bytes")
#: The exported C function of every model library that returns its identity (a JSON string).
IDENTITY_SYMBOL = "needlegen_identity"
#: Version of the identity record.
IDENTITY_FORMAT = 1


def metadata_digest(meta: Mapping[str, Any]) -> str:
    """sha256 over the canonical JSON of ``meta`` without :data:`C_DERIVED_KEYS`."""
    trusted = {k: v for k, v in meta.items() if k not in C_DERIVED_KEYS}
    text = json.dumps(trusted, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


#: What precedes the identity function at the end of model.c (the C text before it is the "body").
IDENTITY_MARKER = "\n/* needlegen: which model and metadata this library was built for (checked on load) */\n"


def body_digest(texts: Mapping[str, str]) -> str:
    """The C digest of a model's C texts without the identity function at the end of model.c."""
    main = next(iter(C_FILES))
    return digest_of_texts({**texts, main: texts[main].split(IDENTITY_MARKER, 1)[0]})


def identity_text(model_id: str, meta: Mapping[str, Any], sources_sha256: str) -> str:
    """The identity a model's C text and library carry (JSON): format, model id, the digest of the
    metadata and the digest of the C text around it (:func:`body_digest`), so that neither the
    metadata nor the rest of the C can change without the identity."""
    record = {
        "format": IDENTITY_FORMAT,
        "metadata_sha256": metadata_digest(meta),
        "model_id": model_id,
        "sources_sha256": sources_sha256,
    }
    return json.dumps(record, sort_keys=True, separators=(",", ":"))


def c_string_literal(text: str) -> str:
    """``text`` as the body of a C string literal (the identity is ASCII JSON: quotes and backslashes escaped)."""
    return text.replace("\\", "\\\\").replace('"', '\\"')
