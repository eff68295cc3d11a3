"""Compile a model's C source into a shared library with the system C compiler.

The library is named after the sha256 of the C source (``build/libmodel-<hash16>.so``), so a
library is only ever loaded for the exact source it was built from. Compilation writes to a
temporary file that is renamed into place.
"""

from __future__ import annotations

import hashlib
import os
import shlex
import shutil
import subprocess
import tempfile
from pathlib import Path

from .errors import CompilerError

__all__ = ["find_compiler", "library_path", "compile_model"]

DEFAULT_FLAGS = ("-O2", "-fPIC", "-shared")


def find_compiler() -> list[str]:
    """The compiler command: $CC if set, else the first of cc, gcc, clang on PATH."""
    cc = os.environ.get("CC")
    if cc:
        parts = shlex.split(cc)
        if shutil.which(parts[0]) is None:
            raise CompilerError(f"the C compiler CC={cc!r} is not on PATH; install it or unset CC")
        return parts
    for name in ("cc", "gcc", "clang"):
        path = shutil.which(name)
        if path:
            return [path]
    raise CompilerError(
        "no C compiler found on PATH (looked for $CC, cc, gcc, clang); install one "
        "(Debian/Ubuntu: apt-get install gcc) or set CC to its path"
    )


def library_path(model_dir: Path, c_sha256: str) -> Path:
    return Path(model_dir) / "build" / f"libmodel-{c_sha256[:16]}.so"


def compile_model(model_dir: Path, c_sha256: str | None = None, flags: tuple[str, ...] = DEFAULT_FLAGS) -> Path:
    """Compile ``model_dir/model.c``; return the library path. Raises :class:`CompilerError`."""
    model_dir = Path(model_dir)
    src = model_dir / "model.c"
    data = src.read_bytes()
    sha = hashlib.sha256(data).hexdigest()
    if c_sha256 is not None and sha != c_sha256:
        from .errors import CorruptModelError

        raise CorruptModelError(
            f"{src} does not match the hash in its metadata; regenerate it with `needlegen generate --modes N --force`"
        )
    cc = find_compiler()
    out = library_path(model_dir, sha)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".so", dir=out.parent)
    os.close(fd)
    cmd = [*cc, *flags, str(src), "-o", tmp, "-lm"]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as exc:
        os.unlink(tmp)
        raise CompilerError(f"could not run the C compiler {cc[0]}: {exc}") from exc
    if proc.returncode != 0:
        os.unlink(tmp)
        raise CompilerError(f"compiling {src} failed ({shlex.join(cmd)}):\n{proc.stderr[-4000:]}")
    os.replace(tmp, out)
    return out
