"""Test helper: rewrite a model folder consistently, as another generator would have made it."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from pathlib import Path

from needlegen.codegen.render import identity_function
from needlegen.store.hashing import IDENTITY_MARKER, digest_of_texts, identity_text


def restamp(model_dir: Path, edit: Callable[[dict], None]) -> None:
    """Apply ``edit`` to the metadata, then rewrite the identity in model.c and the C digests to
    match: a self-consistent model folder (unlike a hand edit, which loading must refuse)."""
    model_dir = Path(model_dir)
    meta = json.loads((model_dir / "metadata.json").read_text())
    edit(meta)
    texts = {nm: (model_dir / nm).read_text() for nm in ("model.c", "model_aux.c")}
    head = texts["model.c"].split(IDENTITY_MARKER)[0]
    texts["model.c"] = head + identity_function(
        identity_text(meta["model_id"], meta, digest_of_texts({**texts, "model.c": head}))
    )
    meta["c_sha256"] = digest_of_texts(texts)
    meta["c_files"] = {nm: hashlib.sha256(t.encode()).hexdigest() for nm, t in texts.items()}
    meta["c_bytes"] = sum(len(t.encode()) for t in texts.values())
    for nm, t in texts.items():
        (model_dir / nm).write_text(t)
    (model_dir / "metadata.json").write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n")
