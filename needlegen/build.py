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

#: The C files of a model, in hash order, and the optimisation each is compiled with: the functions
#: of the stepping and simulation loops at -O2; the analysis functions (Jacobians, full-system
#: matrices), which are large and called rarely, without optimisation, which compiles them several
#: times faster (gcc's -O2 time grows faster than linearly with the size of a function).
C_FILES: dict[str, tuple[str, ...]] = {"model.c": ("-O2",), "model_aux.c": ("-O0",)}
DEFAULT_FLAGS = ("-fPIC",)


def sources_digest(model_dir: Path) -> str:
    """sha256 over the model's C files (name and content, in :data:`C_FILES` order).

    Raises :class:`~needlegen.errors.CorruptModelError` naming a missing file.
    """
    from .errors import CorruptModelError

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
    """Compile the model's C files (in parallel) and link them; return the library path.

    Raises :class:`CompilerError` with the compiler's message; nothing is left in build/ on failure.
    """
    model_dir = Path(model_dir)
    sha = sources_digest(model_dir)
    if c_sha256 is not None and sha != c_sha256:
        from .errors import CorruptModelError

        raise CorruptModelError(
            f"the C files in {model_dir} do not match the hash in its metadata; "
            "regenerate the model with `needlegen generate ... --force`"
        )
    cc = find_compiler()
    out = library_path(model_dir, sha)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmpdir = Path(tempfile.mkdtemp(prefix=".tmp-build-", dir=out.parent))
    try:
        procs = []
        objs = []
        for name, opt in C_FILES.items():
            obj = tmpdir / (Path(name).stem + ".o")
            cmd = [*cc, *opt, *flags, "-c", str(model_dir / name), "-o", str(obj)]
            try:
                procs.append((cmd, subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)))
            except OSError as exc:
                raise CompilerError(f"could not run the C compiler {cc[0]}: {exc}") from exc
            objs.append(str(obj))
        failed = []
        for cmd, proc in procs:
            _, err = proc.communicate()
            if proc.returncode != 0:
                failed.append(f"compiling failed ({shlex.join(cmd)}):\n{err[-4000:]}")
        if failed:
            raise CompilerError("\n".join(failed))
        tmp = tmpdir / "lib.so"
        cmd = [*cc, "-shared", *flags, *objs, "-o", str(tmp), "-lm"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise CompilerError(f"linking failed ({shlex.join(cmd)}):\n{proc.stderr[-4000:]}")
        os.replace(tmp, out)
    finally:
        shutil.rmtree(tmpdir, ignore_errors=True)
    return out
