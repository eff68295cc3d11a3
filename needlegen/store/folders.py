"""Where generated models live, and what state each is in (present, built, stale).

Search root: $NEEDLEGEN_MODELS if set, else the repository's ``generated/`` folder (an editable
install), else ``~/.cache/needlegen/models``.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

from ..errors import CorruptModelError

__all__ = ["models_root", "ModelStatus", "model_status", "list_models", "read_metadata"]

_REPO_GENERATED = Path(__file__).resolve().parents[2] / "generated"


def models_root() -> Path:
    env = os.environ.get("NEEDLEGEN_MODELS")
    if env:
        return Path(env)
    if _REPO_GENERATED.is_dir() and os.access(_REPO_GENERATED, os.W_OK):
        return _REPO_GENERATED
    return Path.home() / ".cache" / "needlegen" / "models"


#: The keys every model's metadata.json has.
_REQUIRED = ("model_id", "spec", "spec_hash", "generator_hash", "c_sha256", "functions", "parameters", "layout")


def read_metadata(model_dir: Path, verify: bool = True) -> dict:
    """A model folder's metadata, checked: valid JSON with every key, and (``verify``) matching the
    C files, whose digest it records, and whose identity records the digest of the metadata
    (:func:`~needlegen.store.hashing.identity_text`). Raises :class:`CorruptModelError` naming the fix."""
    from .hashing import c_string_literal, identity_text, sources_digest

    model_dir = Path(model_dir)
    path = model_dir / "metadata.json"
    fix = "regenerate the model with `needlegen generate ... --force`"
    try:
        meta = json.loads(path.read_bytes().decode("utf-8"))
    except FileNotFoundError:
        raise CorruptModelError(
            f"{model_dir} has no metadata.json: the folder is incomplete; delete it or regenerate "
            f"with `needlegen generate ... --force`"
        ) from None
    except IsADirectoryError:
        raise CorruptModelError(f"{path} is a folder, not a file; {fix}") from None
    except (ValueError, RecursionError) as exc:  # JSONDecodeError, UnicodeDecodeError
        raise CorruptModelError(f"{path} is not valid JSON ({str(exc)[:200]}); {fix}") from None
    if not isinstance(meta, dict):
        raise CorruptModelError(f"{path} is not a JSON object; {fix}")
    for key in _REQUIRED:
        if key not in meta:
            raise CorruptModelError(f"{path} lacks the key {key!r}; {fix}")
    if not verify:
        return meta
    sha = sources_digest(model_dir)  # raises CorruptModelError naming a missing file
    if sha != meta["c_sha256"]:
        raise CorruptModelError(
            f"the C files in {model_dir} do not match the hash recorded in its metadata (edited or truncated); {fix}"
        )
    try:
        ident = identity_text(str(meta["model_id"]), meta)
    except (TypeError, ValueError) as exc:
        raise CorruptModelError(f"{path} holds values that are not plain JSON ({exc}); {fix}") from None
    literal = f'"{c_string_literal(ident)}"'.encode()
    if literal not in (model_dir / "model.c").read_bytes():
        raise CorruptModelError(
            f"{path} was edited after generation (its content does not match the identity in the model's C "
            f"files); {fix}"
        )
    return meta


@dataclass
class ModelStatus:
    model_id: str
    path: Path
    ok: bool  #: metadata readable and C source matches its hash
    stale: bool  #: made by another generator version
    built: bool  #: compiled library present for this source
    problem: str = ""

    def to_json(self) -> dict:
        return {
            "model_id": self.model_id,
            "path": str(self.path),
            "ok": self.ok,
            "stale": self.stale,
            "built": self.built,
            "problem": self.problem,
        }


def model_status(model_dir: Path) -> ModelStatus:
    from ..errors import SpecError
    from ..spec.model import ModelSpec
    from .build import find_library
    from .hashing import generator_hash

    model_dir = Path(model_dir)
    try:
        meta = read_metadata(model_dir, verify=False)
    except CorruptModelError as exc:
        return ModelStatus(model_dir.name, model_dir, False, False, False, str(exc))
    try:
        read_metadata(model_dir)
    except CorruptModelError as exc:
        return ModelStatus(str(meta["model_id"]), model_dir, False, False, False, str(exc))
    sha = meta["c_sha256"]
    try:
        spec = ModelSpec.from_json(meta["spec"])
    except SpecError as exc:
        return ModelStatus(meta["model_id"], model_dir, False, False, False, str(exc))
    stale = meta["generator_hash"] != generator_hash(spec.plugin_sources())
    built = find_library(model_dir, sha) is not None
    return ModelStatus(meta["model_id"], model_dir, True, stale, built, "stale: generator changed" if stale else "")


def list_models(root: Path | None = None) -> list[ModelStatus]:
    root = Path(root) if root else models_root()
    if not root.is_dir():
        return []
    return [model_status(d) for d in sorted(root.iterdir()) if d.is_dir() and not d.name.startswith(".")]
