"""``needlegen export fmu``: a model as an FMI 2.0 Co-Simulation unit, built from the C folder of :mod:`.c_library`.

The FMU holds ``modelDescription.xml``, the binary for this platform
(``binaries/<platform>/<modelIdentifier>.so``, built here with the system compiler for the
baseline instruction set, so that it runs on any machine of the platform) and its sources
(``sources/``: the C folder's files, ``fmu.c``, ``fmi2.h``, ``fmu_info.h``). The variables,
their value references and the stepping are described in ``needlegen/embed/c/fmu.c``: the
model's parameters are fixed FMI parameters with their units and needlegen's names, ``dt`` and
``rho_inf`` the internal step and the spectral radius, the base kinematics and the tip force the
inputs, the step's outputs (named as the CSV columns) the outputs, and ``case_base`` chooses the
exported case's base motion instead of the inputs.

The same model and case give the same bytes (the archive's entries sorted, with fixed times).
"""

from __future__ import annotations

import hashlib
import platform
import re
import subprocess
import tempfile
import uuid
import zipfile
from pathlib import Path
from typing import TYPE_CHECKING
from xml.sax.saxutils import quoteattr

from ..errors import CompilerError, ParameterError, StoreError
from .c_library import _OUTPUT_UNITS, _version, folder_files, runtime_file

if TYPE_CHECKING:
    from ..runtime.model import Model
    from ..simulation.cases import Case

__all__ = ["export_fmu", "BASE_INPUT_NAMES", "si_unit"]

#: the FMU's names of the 24 base kinematics (README, "Frames and signs") and the tip force
BASE_INPUT_NAMES = (
    *(f"R_{c}" for c in "xyz"),
    *(f"A_{r}{c}" for r in "123" for c in "123"),
    *(f"Rd_{c}" for c in "xyz"),
    *(f"omega_{c}" for c in "xyz"),
    *(f"Rdd_{c}" for c in "xyz"),
    *(f"alpha_{c}" for c in "xyz"),
)
_BASE_DOCS: tuple[str, ...] = ("position of the clamp A in F",) * 3 + ("rotation f -> F, row-major",) * 9
_BASE_DOCS += ("velocity of A in F",) * 3 + ("angular velocity of f, components in f",) * 3
_BASE_DOCS += ("acceleration of A in F",) * 3 + ("angular acceleration of f, components in f",) * 3
_BASE_UNITS: tuple[str, ...] = (
    ("m",) * 3 + ("",) * 9 + ("m/s",) * 3 + ("rad/s",) * 3 + ("m/s^2",) * 3 + ("rad/s^2",) * 3
)
_TIP_INPUT_NAMES = ("u_x", "u_y", "u_z")
#: SI base units of the unit symbols needlegen's parameters and outputs use (exponents of kg, m, s, rad)
_SYMBOLS = {"kg": (1, 0, 0, 0), "m": (0, 1, 0, 0), "s": (0, 0, 1, 0), "rad": (0, 0, 0, 1)}
_SYMBOLS |= {"N": (1, 1, -2, 0), "Pa": (1, -1, -2, 0), "1": (0, 0, 0, 0)}
#: the binary's folder and file suffix of the FMI 2.0 standard for this platform (the standard names
#: no folder for 64-bit ARM Linux)
_PLATFORMS = {("Linux", "x86_64"): ("linux64", ".so"), ("Darwin", "x86_64"): ("darwin64", ".dylib")}
_PLATFORMS[("Darwin", "arm64")] = ("darwin64", ".dylib")
_FIXED_TIME = (1980, 1, 1, 0, 0, 0)
#: files of the C folder that the FMU's binary is not built from
_NOT_SOURCES = ("Makefile", "CMakeLists.txt", "example.c", "export.json")
#: the C files the binary is built from (modelDescription.xml's SourceFiles; model_aux.c is built at -O0)
_BUILT = ("model.c", "model_aux.c", "needlegen_model.c", "needlegen_linalg.c", "case.c", "fmu.c")


def si_unit(unit: str) -> tuple[int, int, int, int] | None:
    """The exponents of (kg, m, s, rad) of a unit as needlegen writes them ("N s/m^2", "kg m^2",
    "1/s"); None for a dimensionless "-" or "", or a unit it cannot read."""
    text = unit.strip()
    if text in ("", "-"):
        return None
    num, _, den = text.partition("/")
    total = [0, 0, 0, 0]
    for part, sign in ((num, 1), (den, -1)):
        for token in part.split():
            m = re.fullmatch(r"([A-Za-z1]+)(?:\^(-?\d+))?", token)
            if m is None or m.group(1) not in _SYMBOLS:
                return None
            power = int(m.group(2) or 1) * sign
            for i, e in enumerate(_SYMBOLS[m.group(1)]):
                total[i] += e * power
    return (total[0], total[1], total[2], total[3])


def export_fmu(
    model: Model,
    out: Path | str,
    case: Case | None = None,
    *,
    params: dict[str, float] | None = None,
    dt: float | None = None,
    output_dt: float | None = None,
    t_end: float | None = None,
    rho_inf: float | None = None,
    integrator: str | None = None,
    force: bool = False,
) -> Path:
    """Write ``model`` as an FMI 2.0 Co-Simulation FMU at ``out`` (a ``.fmu`` file; README, "FMU").

    ``case`` (default paper-fixed) gives the parameters' start values, ``dt``, ``rho_inf``, the
    default experiment (its end time and output interval as the communication step) and the base
    motion that ``case_base = true`` follows. An existing file is replaced only with ``force``; the
    FMU appears whole or not at all. Needs a C compiler. Returns ``out``.
    """
    from ..results.files import atomic_write
    from ..store.build import find_compiler

    out = Path(out)
    if out.suffix != ".fmu":
        raise StoreError(f"an FMU's file name ends in .fmu, got {out.name!r}: give --out NAME.fmu")
    if out.exists() and (not force or not out.is_file()):
        raise StoreError(f"{out} exists; give another file, or --force (force=True) to replace it")
    where = _PLATFORMS.get((platform.system(), platform.machine()))
    if where is None:
        raise CompilerError(
            f"FMI 2.0 names no binary folder for {platform.system()} {platform.machine()}: export the FMU on x86-64 "
            "Linux or macOS, or use `needlegen export c` and build it there"
        )
    plat, suffix = where
    files, record = folder_files(
        model, case, params=params, dt=dt, output_dt=output_dt, t_end=t_end, rho_inf=rho_inf, integrator=integrator
    )
    identifier = "needlegen_" + re.sub(r"\W", "_", model.model_id)
    for name in ("fmu.c", "fmi2.h"):
        files[name] = runtime_file(name)
    # the GUID: a digest of the description (its own GUID left out) and every source of the binary
    digest = hashlib.sha256(_model_description(model, record, identifier, "{}").encode())
    for name in sorted(files):
        digest.update(name.encode() + b"\0" + files[name] + b"\0")
    guid = "{" + str(uuid.UUID(digest.hexdigest()[:32])) + "}"
    files["fmu_info.h"] = _fmu_info(model.model_id, guid, record["rho_inf"]).encode()
    xml = _model_description(model, record, identifier, guid).encode()
    cc = find_compiler()
    with tempfile.TemporaryDirectory(prefix="needlegen-fmu-") as tmp:
        for name, data in files.items():
            (Path(tmp) / name).write_bytes(data)
        binary = _compile(cc, Path(tmp), identifier)
        entries = {"modelDescription.xml": xml, f"binaries/{plat}/{identifier}{suffix}": binary}
        # the sources of the binary (not the C folder's example and build files), with their digests
        sources = {name: data for name, data in files.items() if name not in _NOT_SOURCES}
        sources["SHA256SUMS"] = "".join(
            f"{hashlib.sha256(sources[k]).hexdigest()}  {k}\n" for k in sorted(sources)
        ).encode()
        entries |= {f"sources/{name}": data for name, data in sources.items()}
        entries["documentation/export.json"] = files["export.json"]

    def write(tmp_name: str) -> None:
        with zipfile.ZipFile(tmp_name, "w", zipfile.ZIP_DEFLATED) as zf:
            for name in sorted(entries):
                info = zipfile.ZipInfo(name, date_time=_FIXED_TIME)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = (0o755 if name.startswith("binaries/") else 0o644) << 16
                zf.writestr(info, entries[name])

    atomic_write(out, write)
    return out


def _compile(cc: list[str], folder: Path, identifier: str) -> bytes:
    """The FMU's shared library, for the platform's baseline instruction set (it must run on any
    machine of the platform), only the fmi2 functions exported."""
    from ..store.build import BASE_FLAGS, X86_64_FLAGS

    # only the fmi2 functions leave the binary: the ng_ interface too is hidden (NG_API empty)
    flags = [*BASE_FLAGS, *(X86_64_FLAGS if platform.machine() == "x86_64" else ()), "-fvisibility=hidden", "-DNG_API="]
    objs = []
    for name in _BUILT:
        objs.append(name[:-2] + ".o")
        _run([*cc, "-O0" if name == "model_aux.c" else "-O2", *flags, "-c", name, "-o", objs[-1]], folder)
    lib = f"{identifier}.so"
    _run([*cc, "-shared", *flags, *objs, "-o", lib, "-lm"], folder)
    return (folder / lib).read_bytes()


def _run(cmd: list[str], cwd: Path) -> None:
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    except OSError as exc:
        raise CompilerError(f"could not run the C compiler {cmd[0]}: {exc}") from None
    if r.returncode != 0:
        raise CompilerError(f"building the FMU failed ({' '.join(cmd)}):\n{r.stderr[-4000:]}")


def _fmu_info(model_id: str, guid: str, rho: float) -> str:
    return (
        f"/* fmu_info.h: written by `needlegen export fmu` for model {model_id}. */\n"
        f'#define NG_FMU_MODEL_NAME "{model_id}"\n'
        f'#define NG_FMU_GUID "{guid}"\n'
        f"#define NG_FMU_RHO_INF {rho!r}\n"
    )


def _model_description(model: Model, record: dict, identifier: str, guid: str) -> str:
    """modelDescription.xml (FMI 2.0): the variables in fmu.c's value-reference order."""
    names = list(model.param_names)
    clash = {"dt", "rho_inf", "case_base", *BASE_INPUT_NAMES, *_TIP_INPUT_NAMES} & set(names)
    if clash:
        raise ParameterError(f"the model's parameters {sorted(clash)} have the names of the FMU's own variables")
    outputs = [nm for i, nm in enumerate(model.layout["y"]) if i != 9]  # without res, the step's health

    rows: list[tuple[str, str, str, str]] = []  # (name, attributes, element, description)
    units: set[str] = set()

    def real(name: str, vr: int, causality: str, variability: str, doc: str, unit: str, start: float | None) -> None:
        attrs = f'valueReference="{vr}" causality="{causality}" variability="{variability}"'
        if causality == "output":
            attrs += ' initial="calculated"'
        inner = "" if start is None else f' start="{start!r}"'
        if si_unit(unit) is not None:
            inner += f" unit={quoteattr(unit)}"
            units.add(unit)
        rows.append((name, attrs, f"<Real{inner}/>", doc))

    real("dt", 0, "parameter", "fixed", "internal time step", "s", float(record["dt"]))
    real("rho_inf", 1, "parameter", "fixed", "generalised-alpha spectral radius", "", float(record["rho_inf"]))
    for i, prm in enumerate(model.params.params):
        real(prm.name, 2 + i, "parameter", "fixed", prm.doc, prm.unit, float(record["parameters"][prm.name]))
    vr = 2 + len(names)
    identity_b = [1.0 if k in (3, 7, 11) else 0.0 for k in range(24)]
    for name, doc, unit, start in zip(BASE_INPUT_NAMES, _BASE_DOCS, _BASE_UNITS, identity_b):
        real(name, vr, "input", "continuous", doc, unit, start)
        vr += 1
    for name in _TIP_INPUT_NAMES:
        real(name, vr, "input", "continuous", "tip force input in F", "N", 0.0)
        vr += 1
    first_output = len(rows) + 1  # 1-based index in ModelVariables
    for name in outputs:
        real(name, vr, "output", "continuous", f"step output {name}", _OUTPUT_UNITS.get(name, ""), None)
        vr += 1
    rows.append(
        (
            "case_base",
            'valueReference="0" causality="parameter" variability="fixed"',
            '<Boolean start="false"/>',
            f"true: the base follows the exported case ({record['case']['name']}) at every internal step; "
            "false: the inputs",
        )
    )
    unit_xml = []
    for unit in sorted(units):
        e = si_unit(unit)
        assert e is not None
        base = " ".join(f'{k}="{v}"' for k, v in zip(("kg", "m", "s", "rad"), e) if v)
        unit_xml.append(
            f"    <Unit name={quoteattr(unit)}><BaseUnit {base}/></Unit>"
            if base
            else f"    <Unit name={quoteattr(unit)}/>"
        )
    variables = [
        f"    <ScalarVariable name={quoteattr(n)} {a} description={quoteattr(d)}>{el}</ScalarVariable>"
        for n, a, el, d in rows
    ]
    unknowns = "".join(f'\n      <Unknown index="{first_output + k}"/>' for k in range(len(outputs)))
    c = record["case"]
    sources = "\n".join(f'      <File name="{name}"/>' for name in _BUILT)
    about = f"needlegen model {model.model_id} (case {c['name']}): the reaction at the handle of a flexible needle"
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName={quoteattr(model.model_id)} guid="{guid}"
  description={quoteattr(about)}
  generationTool={quoteattr(f"needlegen {_version()}")} variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="{identifier}" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="false"
    canSerializeFMUstate="false" providesDirectionalDerivative="false">
    <SourceFiles>
{sources}
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
{chr(10).join(unit_xml)}
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="{float(c["t_end"])!r}" stepSize="{float(c["output_dt"])!r}"/>
  <ModelVariables>
{chr(10).join(variables)}
  </ModelVariables>
  <ModelStructure>
    <Outputs>{unknowns}
    </Outputs>
    <InitialUnknowns>{unknowns}
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""
