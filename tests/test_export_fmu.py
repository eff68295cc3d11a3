"""`needlegen export fmu`: an FMI 2.0 Co-Simulation FMU, checked by FMPy against the Python runtime.

FMPy's validation finds no problem; `fmpy.simulate_fmu` with the exported case's base
(``case_base``) gives `needlegen simulate` to 1e-9 (2e-9 with beam elements) on both paper cases,
beam and rigid elements (measured: about 1e-15 with the generalised-alpha step, 5e-12 and 6e-10
with the exponential step, whose matrix exponentials differ; tests/test_export_c.py); driven by its
inputs, the FMU holds them over each communication step as FMI 2.0 says, which the Python Stepper's
held tick reproduces to 1e-10;
parameters set as start values act as in Python; a bad value or step is refused with a message.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import main
from needlegen.embed import export_fmu
from needlegen.embed.fmu import BASE_INPUT_NAMES, si_unit

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

RTOL = 1e-9


@pytest.fixture(scope="module")
def moving_fmu(model4, tmp_path_factory):
    return export_fmu(model4, tmp_path_factory.mktemp("fmu") / "ritz-n04.fmu", ng.cases.paper_moving())


def columns(model) -> list[str]:
    return [nm for i, nm in enumerate(model.layout["y"]) if i != 9]


def assert_outputs(r, res, model, rtol=RTOL) -> None:
    ref = {"Fx": res.F[:, 0], "Fy": res.F[:, 1], "Fz": res.F[:, 2], "Mx": res.M[:, 0], "My": res.M[:, 1]}
    ref |= {"Mz": res.M[:, 2], "tip_x": res.tip[:, 0], "tip_y": res.tip[:, 1], "tip_z": res.tip[:, 2], **res.outputs}
    np.testing.assert_allclose(r["time"], res.t, rtol=0, atol=1e-12)
    for name in columns(model):
        scale = max(np.abs(ref[name]).max(), 1e-300)
        err = np.abs(r[name] - ref[name]).max() / scale
        assert err < rtol, (name, err)


def test_fmpy_finds_no_problem(moving_fmu, model4):
    assert validate_fmu(str(moving_fmu)) == []
    with zipfile.ZipFile(moving_fmu) as zf:
        root = ET.fromstring(zf.read("modelDescription.xml"))
        names = set(zf.namelist())
    assert "binaries/linux64/needlegen_ritz_n04.so" in names and "sources/fmu.c" in names
    var = {v.get("name"): v for v in root.iter("ScalarVariable")}
    assert var["E"].get("causality") == "parameter" and var["E"].find("Real").get("unit") == "Pa"
    assert float(var["E"].find("Real").get("start")) == model4.parameters()[model4.params.index["E"]]
    assert [n for n, v in var.items() if v.get("causality") == "output"] == columns(model4)
    inputs = [n for n, v in var.items() if v.get("causality") == "input"]
    assert inputs == [*BASE_INPUT_NAMES, "u_x", "u_y", "u_z"]
    units = {u.get("name"): u.find("BaseUnit").attrib for u in root.iter("Unit")}
    assert units["N"] == {"kg": "1", "m": "1", "s": "-2"} and units["Pa"] == {"kg": "1", "m": "-1", "s": "-2"}


@pytest.mark.parametrize("case", ["paper-fixed", "paper-moving"])
def test_fmu_gives_simulate(model4, case, moving_fmu, tmp_path):
    """With the case's base (case_base), one communication step a millisecond of ten internal steps."""
    c = ng.load_case(case)
    fmu = moving_fmu if case == "paper-moving" else export_fmu(model4, tmp_path / "f.fmu", c)
    r = simulate_fmu(str(fmu), start_values={"case_base": True}, stop_time=c.t_end, output_interval=c.output_dt)
    assert_outputs(r, model4.simulate(c), model4)


@pytest.mark.parametrize("basis", ["fem", "rfe"])
def test_beam_and_rigid_elements_fmu(basis, fem_models, rfe, tmp_path):
    model = fem_models(4) if basis == "fem" else rfe(4)
    c = ng.cases.paper_moving()
    fmu = export_fmu(model, tmp_path / f"{basis}.fmu", c, t_end=1.2)
    assert validate_fmu(str(fmu)) == []
    r = simulate_fmu(str(fmu), start_values={"case_base": True}, stop_time=1.2, output_interval=1e-3)
    assert_outputs(r, model.simulate(c, t_end=1.2), model, RTOL if basis == "rfe" else 2e-9)


def test_fmu_driven_by_its_inputs_holds_them_over_a_step(model4, moving_fmu):
    """FMI 2.0: the inputs set before fmi2DoStep are the values at the communication point, held
    over the step; the Stepper's tick with the inputs held is the same scheme."""
    c = ng.cases.paper_moving()
    ticks = np.arange(1201) * 1e-3
    B = c.trajectory().kinematics(ticks)
    sig = np.zeros(ticks.size, dtype=[("time", float), *((n, float) for n in (*BASE_INPUT_NAMES, "u_x", "u_y", "u_z"))])
    sig["time"] = ticks
    for i, name in enumerate(BASE_INPUT_NAMES):
        sig[name] = B[:, i]
    sig["u_y"] = 0.05 * np.sin(7.0 * ticks)
    r = simulate_fmu(str(moving_fmu), stop_time=1.2, output_interval=1e-3, input=sig)
    st = model4.stepper(model4.parameters(c.params), dt=1e-4, b0=B[0], integrator="auto")
    assert st.integrator == "exponential"  # the FMU's, as simulate's
    U = np.column_stack([0 * ticks, sig["u_y"], 0 * ticks])
    Y = np.array([st.tick(B[k], U[k], substeps=10, interpolate=False).copy() for k in range(ticks.size - 1)])
    for j, name in enumerate(columns(model4)):
        scale = np.abs(Y[:, j]).max()
        assert np.abs(r[name][1:] - Y[:, j]).max() <= 1e-10 * scale, name


def test_start_values_are_the_parameters(model4, moving_fmu):
    values = {"E": 75e9, "F_B": 0.3}
    r = simulate_fmu(str(moving_fmu), start_values={**values, "case_base": True}, stop_time=1.5, output_interval=1e-3)
    res = model4.simulate(ng.cases.paper_moving(), params=values, t_end=1.5)
    assert_outputs(r, res, model4)
    # the default inputs are a base at rest at the origin: the fixed-base case without case_base
    r = simulate_fmu(str(moving_fmu), start_values=values, stop_time=1.5, output_interval=1e-3)
    res = model4.simulate(ng.cases.paper_fixed(), params=values, t_end=1.5)
    assert_outputs(r, res, model4)


def test_bad_values_and_steps_are_refused_with_a_message(moving_fmu):
    messages: list[str] = []

    def logger(env, name, status, category, message):
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    with pytest.raises(FMICallException):
        simulate_fmu(str(moving_fmu), start_values={"E": -1.0}, stop_time=0.01, logger=logger)
    assert any("E = -1" in m and "must lie in" in m for m in messages), messages
    messages.clear()
    with pytest.raises(FMICallException):
        simulate_fmu(str(moving_fmu), stop_time=0.01, output_interval=1.5e-4, logger=logger)
    assert any("not a whole number of internal steps" in m for m in messages), messages
    messages.clear()
    with pytest.raises(FMICallException):
        simulate_fmu(str(moving_fmu), start_values={"Di": 2e-3}, stop_time=0.01, logger=logger)
    assert any("smaller than outer diameter" in m for m in messages), messages


def test_same_model_same_fmu(model4, tmp_path):
    a = export_fmu(model4, tmp_path / "a.fmu")
    b = export_fmu(model4, tmp_path / "b.fmu")
    assert a.read_bytes() == b.read_bytes()


def test_cli_export_fmu_and_its_refusals(tmp_path, capsys):
    out = tmp_path / "n.fmu"
    assert main(["export", "fmu", "--modes", "4", "--out", str(out)]) == 0
    assert "FMI 2.0" in capsys.readouterr().out and zipfile.is_zipfile(out)
    assert main(["export", "fmu", "--modes", "4", "--out", str(out)]) == 2
    assert "exists" in capsys.readouterr().err
    assert main(["export", "fmu", "--modes", "4", "--out", str(tmp_path / "n.zip")]) == 2
    assert ".fmu" in capsys.readouterr().err
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_units_are_read_as_needlegen_writes_them():
    assert si_unit("N s/m^2") == (1, -1, -1, 0)
    assert si_unit("kg m^2") == (1, 2, 0, 0)
    assert si_unit("1/s") == (0, 0, -1, 0)
    assert si_unit("rad/s^2") == (0, 0, -2, 1)
    assert si_unit("-") is None and si_unit("furlong") is None


@pytest.mark.slow
def test_insertion_fmu(tmp_path):
    """A model with tissue loads: its outputs (depth, friction, ...) are FMU outputs and follow simulate."""
    from pathlib import Path

    c = ng.load_case(Path(__file__).resolve().parents[1] / "examples" / "insertion.toml")
    model = ng.load_for_case(c, modes=4)
    fmu = export_fmu(model, tmp_path / "ins.fmu", c, t_end=4.0)
    assert validate_fmu(str(fmu)) == []
    r = simulate_fmu(str(fmu), start_values={"case_base": True}, stop_time=4.0, output_interval=c.output_dt)
    assert "depth" in r.dtype.names and "friction" in r.dtype.names
    assert_outputs(r, model.simulate(c, t_end=4.0), model)


def test_binary_exports_only_the_fmi_functions(moving_fmu, tmp_path):
    """The ng_ interface and the generated functions stay inside the binary (two FMUs of different
    models in one master cannot take each other's symbols)."""
    import shutil
    import subprocess

    if shutil.which("nm") is None:
        pytest.skip("no nm on this machine")
    with zipfile.ZipFile(moving_fmu) as zf:
        zf.extract("binaries/linux64/needlegen_ritz_n04.so", tmp_path)
    lib = tmp_path / "binaries" / "linux64" / "needlegen_ritz_n04.so"
    r = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True, text=True, check=True)
    names = {ln.split()[-1] for ln in r.stdout.splitlines() if ln.strip()}
    assert {"fmi2Instantiate", "fmi2DoStep", "fmi2GetReal"} <= names
    assert all(n.startswith("fmi2") for n in names), sorted(n for n in names if not n.startswith("fmi2"))
