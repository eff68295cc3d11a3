"""One writer per model at a time: a file lock per model id under the models root, and the
clean-up of what a killed writer left behind.

Generation and compilation of a model take ``<root>/.locks/<model-id>.lock`` (the ``filelock``
package: an OS lock, released by the kernel when its process dies). A second process that needs
the same model waits for the first and then reuses its result instead of deriving it again.
Holding the lock also proves that no live process is writing that model, so the temporaries of
a writer that was killed (``.tmp-<id>~*``, ``.old-<id>~*``, ``build/.tmp-build-*``) are removed
when the lock is taken.
"""

from __future__ import annotations

import logging
import os
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from filelock import FileLock, Timeout

from ..errors import StoreError

__all__ = ["LOCK_DIR", "TMP_SEPARATOR", "model_lock", "check_writable", "clean_stale"]

log = logging.getLogger("needlegen")

LOCK_DIR = ".locks"
#: separates a model id from the random part of its temporaries (not a character of model ids)
TMP_SEPARATOR = "~"


def check_writable(root: Path) -> None:
    """Create ``root`` if needed; raise :class:`StoreError` naming the fix if it cannot be written."""
    root = Path(root)
    fix = "make it writable, or set NEEDLEGEN_MODELS to a folder you can write"
    if root.exists() and not root.is_dir():
        raise StoreError(f"the models root {root} is a file, not a folder; remove it or set NEEDLEGEN_MODELS")
    try:
        root.mkdir(parents=True, exist_ok=True)
    except NotADirectoryError:
        raise StoreError(
            f"cannot create the models root {root}: a part of its path is a file; set NEEDLEGEN_MODELS to a folder"
        ) from None
    except OSError as exc:
        raise StoreError(f"cannot create the models root {root} ({exc.strerror or exc}); {fix}") from None
    if not root.is_dir():
        raise StoreError(f"the models root {root} is not a folder; {fix}")
    if not os.access(root, os.W_OK | os.X_OK):
        raise StoreError(f"the models root {root} is not writable; {fix}")


def clean_stale(root: Path, model_id: str) -> list[Path]:
    """Remove the temporaries of ``model_id`` that a killed writer left (call with its lock held)."""
    root = Path(root)
    found = [*root.glob(f".tmp-{model_id}{TMP_SEPARATOR}*"), *root.glob(f".old-{model_id}{TMP_SEPARATOR}*")]
    found += (root / model_id / "build").glob(".tmp-build-*")
    for p in found:
        log.info("removing %s (left by an interrupted generation or compilation)", p)
        shutil.rmtree(p, ignore_errors=True)
    return found


@contextmanager
def model_lock(root: Path, model_id: str) -> Iterator[None]:
    """Hold the lock of ``model_id`` under ``root`` (waiting for another process that holds it),
    with the stale temporaries of that model cleaned. Re-entrant within a thread."""
    root = Path(root)
    check_writable(root)
    locks = root / LOCK_DIR
    try:
        locks.mkdir(exist_ok=True)
    except OSError as exc:
        raise StoreError(f"cannot create {locks} ({exc.strerror or exc}); make {root} writable") from None
    lock = FileLock(locks / f"{model_id}.lock", is_singleton=True)
    try:
        lock.acquire(timeout=0.2)
    except Timeout:
        log.info("waiting for another process that is generating or compiling %s (%s)", model_id, lock.lock_file)
        lock.acquire()
    try:
        if lock.lock_counter == 1:
            clean_stale(root, model_id)
        yield
    finally:
        lock.release()
