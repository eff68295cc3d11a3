"""Atomic writes of result files: a temporary file beside the target, renamed into place.

The file gets the permissions an ordinary ``open`` would give it (0666 less the umask), not the
0600 of a temporary file; an interrupted write leaves nothing behind. A temporary is named
``.tmp-<target>.<pid>-<random>``: one left by a process that was killed (SIGKILL leaves no chance
to clean up) is removed by the next write of the same target, once its process is gone.
:func:`written_together` defers the renames of several files (a run's CSV and plot) to the end,
so that an interruption leaves the old set or the new one, never a mix.
"""

from __future__ import annotations

import contextlib
import glob
import os
import tempfile
from collections.abc import Callable, Iterator
from contextvars import ContextVar
from pathlib import Path

__all__ = ["atomic_write", "current_umask", "written_together"]

#: (temporary, final) pairs whose renames wait for the end of :func:`written_together`
_STAGED: ContextVar[list[tuple[str, Path]] | None] = ContextVar("needlegen_staged_writes", default=None)


def current_umask() -> int:
    """The process's umask (read by setting it and putting it back)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # EPERM: another user's live process
        return True
    return True


def _remove_dead_temporaries(path: Path) -> None:
    """Remove temporaries of ``path`` whose writing process no longer exists."""
    prefix = f".tmp-{path.name}."
    for old in path.parent.glob(glob.escape(prefix) + "*"):
        pid = old.name[len(prefix) :].split("-", 1)[0]
        if pid.isdigit() and int(pid) != os.getpid() and not _alive(int(pid)):
            old.unlink(missing_ok=True)


def atomic_write(path: Path, write: Callable[[str], None]) -> Path:
    """Create ``path`` by ``write(tmp_name)`` into a temporary file in the same folder, then rename it
    (at the end of an enclosing :func:`written_together`, if any)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    _remove_dead_temporaries(path)
    fd, tmp = tempfile.mkstemp(prefix=f".tmp-{path.name}.{os.getpid()}-", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~current_umask())
        staged = _STAGED.get()
        if staged is None:
            os.replace(tmp, path)
        else:
            staged.append((tmp, path))
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


@contextlib.contextmanager
def written_together() -> Iterator[None]:
    """Files written by :func:`atomic_write` inside appear together when the block ends, or none does."""
    staged: list[tuple[str, Path]] = []
    token = _STAGED.set(staged)
    try:
        yield
    except BaseException:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)
        raise
    finally:
        _STAGED.reset(token)
    for tmp, final in staged:
        os.replace(tmp, final)
