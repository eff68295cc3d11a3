"""The files of a model folder and their atomic write.

``generated/<model-id>/`` holds the C files (:data:`needlegen.store.hashing.C_FILES`),
:data:`CASADI_FILE` (serialised CasADi functions) and :data:`METADATA_FILE`; the compiled library
goes to its ``build/`` subfolder. A folder is written into a temporary folder beside it and
renamed into place, so an interrupted or concurrent generation never leaves half a model (and
:mod:`needlegen.store.locks` removes what a killed one left).
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import ModelExistsError
from .locks import TMP_SEPARATOR, check_writable

if TYPE_CHECKING:
    from ..codegen.render import RenderedModel

__all__ = ["CASADI_FILE", "METADATA_FILE", "write_model"]

CASADI_FILE = "casadi.json"
METADATA_FILE = "metadata.json"


def write_model(rendered: RenderedModel, root: Path, force: bool = False) -> Path:
    """Write ``rendered`` to ``root/<model-id>/`` atomically; return the folder.

    An existing folder is replaced only with ``force``; otherwise :class:`ModelExistsError`.
    """
    root = Path(root)
    check_writable(root)
    final = root / rendered.model_id
    if final.exists() and not force:
        raise ModelExistsError(f"{final} exists; pass force=True (CLI: --force) to regenerate it")
    tmp = Path(tempfile.mkdtemp(prefix=f".tmp-{rendered.model_id}{TMP_SEPARATOR}", dir=root))
    try:
        for nm, text in rendered.c_sources.items():
            (tmp / nm).write_text(text)
        (tmp / CASADI_FILE).write_text(rendered.casadi_text)
        (tmp / METADATA_FILE).write_text(rendered.metadata_text)
        (tmp / ".gitignore").write_text("build/\n")
        os.chmod(tmp, 0o755)
        if final.exists():
            trash = Path(tempfile.mkdtemp(prefix=f".old-{rendered.model_id}{TMP_SEPARATOR}", dir=root))
            os.replace(final, trash / "old")
            os.replace(tmp, final)
            shutil.rmtree(trash, ignore_errors=True)
        else:
            os.replace(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final
