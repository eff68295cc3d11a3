"""The command line, end to end (in-process, through needlegen.cli.main)."""

import json

import numpy as np
import pytest

import needlegen as ng
from needlegen.cli import main
from needlegen.simulation.cases import parse_case


def test_simulate_paper_fixed_writes_csv_and_png(tmp_path, capsys):
    assert main(["simulate", "paper-fixed", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "wrote" in out and "peak |Fz|" in out
    csv = tmp_path / "paper-fixed.csv"
    header = csv.read_text().splitlines()[0]
    assert header.startswith("t,Fx,Fy,Fz,Mx,My,Mz,tip_x,tip_y,tip_z")
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    assert data.shape[0] == 3001 and np.allclose(np.diff(data[:, 0]), 1e-3)
    assert abs(data[-1, 3] + 0.5) < 2e-3  # settles at -F_B
    assert (tmp_path / "paper-fixed.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_simulate_json_set_and_no_plot(tmp_path, capsys):
    args = [
        "simulate",
        "paper-moving",
        "--set",
        "F_B=0.05",
        "--t-end",
        "1.5",
        "--no-plot",
        "--json",
        "--out",
        str(tmp_path),
    ]
    assert main(args) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["case"] == "paper-moving" and data["png"] is None
    assert not (tmp_path / "paper-moving.png").exists()
    assert data["steps"] == 15000


def test_case_show_round_trips_and_a_toml_case_runs(tmp_path, capsys):
    import tomllib

    assert main(["case", "show", "paper-moving"]) == 0
    text = capsys.readouterr().out
    case = parse_case(tomllib.loads(text))
    assert case == ng.cases.paper_moving()
    path = tmp_path / "mine.toml"
    path.write_text(text.replace('name = "paper-moving"', 'name = "mine"').replace("t_end = 3.0", "t_end = 0.5"))
    assert main(["simulate", str(path), "--no-plot", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "mine.csv").exists()


def test_modes_list_equations(capsys):
    assert main(["modes", "--modes", "5", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == 10 and max(abs(r["rel_diff"]) for r in rows[:6]) < 1e-6
    assert main(["list", "--json"]) == 0
    listed = {r["model_id"]: r for r in json.loads(capsys.readouterr().out)}
    assert listed["ritz-n04"]["ok"] and not listed["ritz-n04"]["stale"]
    assert main(["equations", "--modes", "1"]) == 0
    text = capsys.readouterr().out
    assert "M[0,0] = A_s*L*rho + m_h" in text and "lambda_F_z" in text
    assert main(["equations", "--modes", "1", "--latex"]) == 0
    assert "\\rho" in capsys.readouterr().out


def test_generate_reports_stage_timings(tmp_path, capsys):
    assert main(["generate", "--modes", "1", "--out", str(tmp_path), "--no-compile", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows[0]["model_id"] == "ritz-n01" and set(rows[0]["timings_s"]) == {"derivation", "casadi", "c_generation"}
    assert rows[0]["c_bytes"] == sum((tmp_path / "ritz-n01" / f).stat().st_size for f in ("model.c", "model_aux.c"))
    before = (tmp_path / "ritz-n01" / "metadata.json").stat().st_mtime_ns
    assert main(["generate", "--modes", "1", "--out", str(tmp_path), "--no-compile"]) == 0
    assert "up to date: reused; --force regenerates" in capsys.readouterr().out
    assert (tmp_path / "ritz-n01" / "metadata.json").stat().st_mtime_ns == before
    (tmp_path / "ritz-n01" / "model.c").write_text("/* edited */")  # corrupt: replaced only with --force
    assert main(["generate", "--modes", "1", "--out", str(tmp_path), "--no-compile"]) == 2
    assert "corrupt" in capsys.readouterr().err


@pytest.mark.slow
def test_bench_smoke(capsys):
    """The benchmark runs and prints its table (timings are reported, never asserted)."""
    assert main(["bench", "--modes", "1", "--steps", "200", "--no-baseline"]) == 0
    out = capsys.readouterr().out
    assert "needlegen benchmark" in out and out.strip().splitlines()[-1].split()[0] == "1"


@pytest.mark.slow
def test_fem_from_the_command_line(tmp_path, capsys):
    assert main(["modes", "--basis", "fem", "--elements", "16", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    fams = {r["family"] for r in rows}
    assert fams == {"bending-y", "bending-z", "axial", "torsion"} and len(rows) == 96
    first = {r["family"]: r for r in reversed(rows)}  # the lowest of each family
    assert all(abs(r["rel_diff"]) < 1e-3 for r in first.values())
    argv = ["simulate", "paper-moving", "--basis", "fem", "--elements", "16", "--t-end", "1.5"]
    assert main([*argv, "--no-plot", "--out", str(tmp_path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["model"] == "fem-e16" and (tmp_path / "paper-moving.csv").exists()
    assert main(["generate", "--modes", "2", "--elements", "4", "--out", str(tmp_path)]) == 2
    assert "--elements is an option of --basis fem" in capsys.readouterr().err
