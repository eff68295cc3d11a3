"""Compile a model's C files into a shared library with the system C compiler.

The library's name carries a key over everything that decides its bytes: the digest of the C
sources, the compiler (its path and ``--version`` line), the flags and the CasADi version
(``build/libmodel-<key16>.so``), so a library is only ever loaded for the exact source,
compiler and flags it was built with. Compilation writes to a temporary folder; the library is
renamed into place.

Flags: ``-fPIC`` and, on an x86-64 CPU that has the x86-64-v3 instruction set (AVX2, FMA, BMI1/2,
F16C, LZCNT, MOVBE: Intel Haswell and AMD Excavator on) with a compiler that knows the level
(gcc >= 11, clang >= 12), ``-march=x86-64-v3``, else ``-march=x86-64 -mtune=generic`` (the
baseline, whatever the compiler's default): the straight-line step code runs about 30 %
faster with three-operand AVX instructions and fused multiply-adds (benchmarks/README.md). The
level is part of the library's key, so a models root shared by machines of different CPUs holds
one library per level and none is loaded where its instructions are missing. ``NEEDLEGEN_PORTABLE=1``
builds for the baseline x86-64 instead (a library to copy to unknown machines; ISA options put
into ``CC`` itself are the user's). The build record names the machine type, and a machine
without a compiler loads only a library of its own type and of a level its CPU runs.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import platform
import shlex
import shutil
import subprocess
import tempfile
from pathlib import Path

from ..errors import CompilerError, CorruptModelError
from .hashing import C_FILES, sources_digest

__all__ = [
    "BASE_FLAGS",
    "host_flags",
    "find_compiler",
    "compiler_identity",
    "library_key",
    "library_path",
    "find_library",
    "compile_model",
    "verify_library",
]

#: the flags of every build; :func:`host_flags` adds the instruction-set level on x86-64
BASE_FLAGS = ("-fPIC",)
#: the instruction-set flag of the x86-64-v3 build
V3_FLAG = "-march=x86-64-v3"
#: the baseline x86-64 build, whatever the compiler's own default (some distributions default to v2)
X86_64_FLAGS = ("-march=x86-64", "-mtune=generic")
#: what the x86-64-v3 level needs of the CPU, with the v2 level below it (Linux /proc/cpuinfo names;
#: LZCNT is "abm")
X86_64_V3 = frozenset(
    {"avx", "avx2", "bmi1", "bmi2", "f16c", "fma", "abm", "movbe", "xsave"}
    | {"cx16", "lahf_lm", "popcnt", "sse4_1", "sse4_2", "ssse3"}
)


def _portable() -> bool:
    return os.environ.get("NEEDLEGEN_PORTABLE", "").strip() not in ("", "0")


def host_flags() -> tuple[str, ...]:
    """The flags libraries are built with on this machine: :data:`BASE_FLAGS`, and on x86-64
    ``-march=x86-64-v3`` where the CPU and the compiler have it and ``NEEDLEGEN_PORTABLE`` is not
    set, else the baseline :data:`X86_64_FLAGS` (module docstring)."""
    if not _is_x86_64():
        return BASE_FLAGS
    cc = tuple(_compiler_or_none())
    if not _portable() and _cpu_has_v3() and _accepts(cc, (V3_FLAG,)):
        return (*BASE_FLAGS, V3_FLAG)
    return BASE_FLAGS + (X86_64_FLAGS if _accepts(cc, X86_64_FLAGS) else ())


def _runnable_flags() -> list[list[str]]:
    """The flags of the libraries this machine can run, preferred first (for a machine without a compiler)."""
    if not _is_x86_64():
        return [list(BASE_FLAGS)]
    out = [[*BASE_FLAGS, *X86_64_FLAGS]]
    if _cpu_has_v3() and not _portable():
        out.insert(0, [*BASE_FLAGS, V3_FLAG])
    return out


def _is_x86_64() -> bool:
    return platform.machine().lower() in ("x86_64", "amd64")


def _compiler_or_none() -> list[str]:
    try:
        return find_compiler()
    except CompilerError:
        return []


def _cpu_flags() -> frozenset[str]:
    """The CPU's feature flags (Linux); empty where /proc/cpuinfo is not there."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    for line in text.splitlines():
        if line.startswith("flags"):
            return frozenset(line.split(":", 1)[1].split())
    return frozenset()


@functools.cache
def _cpu_has_v3() -> bool:
    """Whether this CPU runs x86-64-v3 code (an x86-64 machine with the flags of :data:`X86_64_V3`)."""
    return _is_x86_64() and X86_64_V3 <= _cpu_flags()


@functools.cache
def _accepts(cc: tuple[str, ...], flags: tuple[str, ...]) -> bool:
    """Whether the compiler ``cc`` compiles with ``flags``."""
    if not cc:
        return False
    cmd = [*cc, *flags, "-x", "c", "-c", "-", "-o", os.devnull]
    try:
        ok = subprocess.run(cmd, input="int f(void) { return 0; }\n", capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return False
    return ok.returncode == 0


def find_compiler() -> list[str]:
    """The compiler command: $CC if set, else the first of cc, gcc, clang on PATH."""
    cc = os.environ.get("CC")
    if cc:
        parts = shlex.split(cc)
        if not parts or shutil.which(parts[0]) is None:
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


@functools.cache
def _identity(cmd: tuple[str, ...]) -> str:
    try:
        out = subprocess.run([*cmd, "--version"], capture_output=True, text=True, timeout=30)
        first = (out.stdout or out.stderr).strip().splitlines()
        version = first[0] if first else ""
    except (OSError, subprocess.SubprocessError):
        version = ""
    return f"{shlex.join(cmd)} | {version}"


def compiler_identity() -> str:
    """The compiler command and its ``--version`` line ('' when no compiler is found)."""
    try:
        return _identity(tuple(find_compiler()))
    except CompilerError:
        return ""


def library_key(c_sha256: str, flags: tuple[str, ...] | None = None) -> str:
    """sha256 over the C digest, the compiler, the flags (per file and common; default
    :func:`host_flags`) and the CasADi version."""
    import casadi as ca

    flags = host_flags() if flags is None else flags

    h = hashlib.sha256()
    parts = [c_sha256, compiler_identity(), shlex.join(flags), repr(sorted(C_FILES.items())), ca.__version__]
    for part in parts:
        h.update(part.encode() + b"\0")
    return h.hexdigest()


def library_path(model_dir: Path, c_sha256: str, flags: tuple[str, ...] | None = None) -> Path:
    """Where the library of these sources, this compiler and these flags lives."""
    return Path(model_dir) / "build" / f"libmodel-{library_key(c_sha256, flags)[:16]}.so"


def find_library(model_dir: Path, c_sha256: str, flags: tuple[str, ...] | None = None) -> Path | None:
    """The library to load for these sources: the one of this compiler and flags (default
    :func:`host_flags`); on a machine without a compiler (a deployed model), one built elsewhere
    from the same C sources and CasADi version with those flags or, by default, with flags this
    CPU can run (its record, ``libmodel-<key>.json``, says so; the x86-64-v3 build first); else None."""
    import casadi as ca

    exact = library_path(model_dir, c_sha256, flags)
    if exact.exists() or compiler_identity():
        return exact if exact.exists() else None
    runnable = [list(flags)] if flags is not None else _runnable_flags()
    found: dict[int, Path] = {}
    for rec in sorted((Path(model_dir) / "build").glob("libmodel-*.json")):
        try:
            info = json.loads(rec.read_text())
        except (OSError, ValueError):
            continue
        lib = rec.with_suffix(".so")
        same = (info.get("c_sha256"), info.get("casadi"), info.get("machine")) == (
            c_sha256,
            ca.__version__,
            platform.machine(),
        )
        if same and info.get("flags") in runnable and lib.exists():
            found.setdefault(runnable.index(info["flags"]), lib)
    return found[min(found)] if found else None


def compile_model(model_dir: Path, c_sha256: str | None = None, flags: tuple[str, ...] | None = None) -> Path:
    """Compile the model's C files (in parallel) and link them; return the library path.

    Raises :class:`CompilerError` with the compiler's message; nothing is left in build/ on failure.
    """
    model_dir = Path(model_dir)
    sha = sources_digest(model_dir)
    if c_sha256 is not None and sha != c_sha256:
        raise CorruptModelError(
            f"the C files in {model_dir} do not match the hash in its metadata; "
            "regenerate the model with `needlegen generate ... --force`"
        )
    cc = find_compiler()
    flags = host_flags() if flags is None else flags
    out = library_path(model_dir, sha, flags)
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
        link = subprocess.run(cmd, capture_output=True, text=True)
        if link.returncode != 0:
            raise CompilerError(f"linking failed ({shlex.join(cmd)}):\n{link.stderr[-4000:]}")
        import casadi as ca

        record = {"c_sha256": sha, "compiler": compiler_identity(), "flags": list(flags), "casadi": ca.__version__}
        record["machine"] = platform.machine()
        record.update(_file_identity(tmp))
        (tmpdir / "lib.json").write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
        os.replace(tmpdir / "lib.json", out.with_suffix(".json"))
        os.replace(tmp, out)
    finally:
        shutil.rmtree(tmpdir, ignore_errors=True)
    return out


def _file_identity(path: Path) -> dict:
    data = Path(path).read_bytes()
    return {"library_sha256": hashlib.sha256(data).hexdigest(), "bytes": len(data)}


def verify_library(lib: Path, c_sha256: str) -> str:
    """'' if ``lib`` is the file its build record (``libmodel-<key>.json``) describes, built from
    the C files of digest ``c_sha256``, else the problem: a truncated, replaced or unrecorded
    library is never handed to the dynamic loader (loading a truncated ELF file can crash the
    process)."""
    lib = Path(lib)
    rec = lib.with_suffix(".json")
    try:
        info = json.loads(rec.read_text())
        want = {"library_sha256": info["library_sha256"], "bytes": info["bytes"]}
        built_from = info["c_sha256"]
    except (OSError, ValueError, KeyError, TypeError):
        return f"{lib} has no readable build record ({rec.name})"
    if built_from != c_sha256:
        return f"{lib} was built from other C files than this model's (its build record says so: swapped)"
    try:
        got = _file_identity(lib)
    except OSError as exc:
        return f"{lib} cannot be read ({exc.strerror or exc})"
    if got != want:
        return (
            f"{lib} is not the library its build record describes ({got['bytes']} bytes, recorded "
            f"{want['bytes']}: truncated or replaced)"
        )
    return ""
