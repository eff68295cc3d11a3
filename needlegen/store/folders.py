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


def read_metadata(model_dir: Path) -> dict:
    path = Path(model_dir) / "metadata.json"
    try:
        meta = json.loads(path.read_text())
    except FileNotFoundError:
        raise CorruptModelError(
            f"{model_dir} has no metadata.json: the folder is incomplete; delete it or regenerate "
            f"with `needlegen generate ... --force`"
        ) from None
    except json.JSONDecodeError as exc:
        raise CorruptModelError(
            f"{path} is not valid JSON ({exc}); regenerate the model with `needlegen generate ... --force`"
        ) from None
    for key in ("model_id", "spec", "spec_hash", "generator_hash", "c_sha256", "functions", "parameters"):
        if key not in meta:
            raise CorruptModelError(f"{path} lacks the key {key!r}; regenerate the model with --force")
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
    from .hashing import generator_hash, sources_digest

    model_dir = Path(model_dir)
    try:
        meta = read_metadata(model_dir)
    except CorruptModelError as exc:
        return ModelStatus(model_dir.name, model_dir, False, False, False, str(exc))
    try:
        sha = sources_digest(model_dir)
    except CorruptModelError as exc:
        return ModelStatus(meta["model_id"], model_dir, False, False, False, str(exc))
    if sha != meta["c_sha256"]:
        return ModelStatus(
            meta["model_id"], model_dir, False, False, False, "the C files do not match their recorded hash"
        )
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
