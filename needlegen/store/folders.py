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

__all__ = ["models_root", "ModelStatus", "model_status", "list_models", "read_metadata", "read_verified"]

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
    C files (:func:`read_verified`). Raises :class:`CorruptModelError` naming the fix."""
    return read_verified(model_dir)[0] if verify else _read_json(Path(model_dir))


def _read_json(model_dir: Path) -> dict:
    """metadata.json as a dict with every required key (not yet checked against the C files)."""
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
    fix = f"regenerate the model with `needlegen generate {_cli_args(meta)} --force`"
    for key in _REQUIRED:
        if key not in meta:
            raise CorruptModelError(f"{path} lacks the key {key!r}; {fix}")
    return meta


def read_verified(model_dir: Path) -> tuple[dict, str]:
    """(metadata, identity) of a model folder whose metadata and C files match each other: its
    ``model_id`` is the folder's name, the C files have the digest it records, and model.c carries
    the identity (:func:`~needlegen.store.hashing.identity_text`) that the metadata and the rest of
    the C make, which the library must return too. The C files are read once."""
    from .hashing import C_FILES, body_digest, c_string_literal, digest_of_texts, identity_text

    model_dir = Path(model_dir)
    meta = _read_json(model_dir)
    fix = f"regenerate the model with `needlegen generate {_cli_args(meta)} --force`"
    if meta["model_id"] != model_dir.name:
        raise CorruptModelError(
            f"{model_dir} holds model {meta['model_id']!r}, not {model_dir.name!r} (a folder copied or renamed); "
            f"delete it and {fix.replace('regenerate', 'generate')}"
        )
    texts = {}
    for name in C_FILES:
        f = model_dir / name
        if not f.exists():
            raise CorruptModelError(f"{f} is missing; regenerate the model with `needlegen generate ... --force`")
        try:
            texts[name] = f.read_bytes().decode("utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise CorruptModelError(f"{f} cannot be read ({exc}); {fix}") from None
    if digest_of_texts(texts) != meta["c_sha256"]:
        raise CorruptModelError(
            f"the C files in {model_dir} do not match the hash recorded in its metadata (edited or truncated); {fix}"
        )
    try:
        identity = identity_text(str(meta["model_id"]), meta, body_digest(texts))
    except (TypeError, ValueError) as exc:
        raise CorruptModelError(f"{model_dir}/metadata.json holds values that are not plain JSON ({exc})") from None
    if f'"{c_string_literal(identity)}"' not in texts[next(iter(C_FILES))]:
        raise CorruptModelError(
            f"{model_dir}: metadata.json or the C files were edited after generation (they do not match the "
            f"identity in model.c); {fix}"
        )
    return meta, identity


def _cli_args(meta: dict) -> str:
    """The ``needlegen generate`` options of the model a metadata names ('...' if they cannot be read)."""
    from ..spec.model import ModelSpec

    try:
        return ModelSpec.from_json(meta["spec"]).cli_args
    except Exception:  # noqa: BLE001 - any damage: the message falls back to a placeholder
        return "..."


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
    from .build import find_library, verify_library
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
    lib = find_library(model_dir, sha)
    bad = verify_library(lib, sha) if lib is not None else ""
    problem = "; ".join(x for x in ("stale: generator changed" if stale else "", bad) if x)
    return ModelStatus(meta["model_id"], model_dir, True, stale, lib is not None and not bad, problem)


def list_models(root: Path | None = None) -> list[ModelStatus]:
    root = Path(root) if root else models_root()
    if not root.is_dir():
        return []
    return [model_status(d) for d in sorted(root.iterdir()) if d.is_dir() and not d.name.startswith(".")]
