"""Bad input: each gets a clear error naming the problem, and nothing is written."""

import re

import pytest

import needlegen as ng
from needlegen.cli import main

REPO_GENERATED = __import__("pathlib").Path(__file__).resolve().parents[1] / "generated"


@pytest.mark.parametrize(
    "values, match",
    [
        ({"L": 0.0}, "length L must be > 0"),
        ({"L": -0.2}, "length L must be > 0"),
        ({"E": 0.0}, "Young's modulus E must be > 0"),
        ({"rho": -1.0}, "density rho must be > 0"),
        ({"Di": 1.3e-3}, "must be smaller than outer diameter"),
        ({"Di": 1.27e-3}, "must be smaller than outer diameter"),
        ({"Do": 0.0}, "outer diameter Do must be > 0"),
        ({"nu": 0.7}, "Poisson's ratio"),
        ({"mu": -1.0}, "mu must be >= 0"),
        ({"L": float("nan")}, "not finite"),
        ({"EE": 1.0}, "unknown parameter 'EE'"),
    ],
)
def test_non_physical_parameters(basis_model, values, match):
    with pytest.raises(ng.ParameterError, match=match):
        basis_model.parameters(values)


@pytest.mark.parametrize(
    "modes, match", [(0, "out of range"), (-3, "out of range"), (1000, "out of range"), (2.5, "whole number")]
)
def test_impossible_mode_counts(modes, match):
    with pytest.raises(ng.SpecError, match=match):
        ng.ModelSpec(modes=modes)


def test_unknown_basis():
    with pytest.raises(ng.SpecError, match="unknown basis 'splines'"):
        ng.ModelSpec(basis="splines", modes=4)


def test_cli_reports_bad_input_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["simulate", "paper-fixed", "--set", "L=-1", "--out", str(out)]) == 2
    assert "length L must be > 0" in capsys.readouterr().err
    assert not out.exists()
    assert main(["generate", "--modes", "0", "--out", str(out)]) == 2
    assert "out of range" in capsys.readouterr().err
    assert not out.exists()
    assert main(["simulate", "paper-fixed", "--set", "F_B", "--out", str(out)]) == 2
    assert "NAME=VALUE" in capsys.readouterr().err


def _write(tmp_path, text):
    p = tmp_path / "case.toml"
    p.write_text(text)
    return p


@pytest.mark.parametrize(
    "text, match",
    [
        ('name = "x"\ncolour = "red"\n', "unknown key.*colour"),
        ('name = "x"\n[time]\nt_stop = 3.0\n', r"\[time\]: unknown key.*t_stop"),
        ('name = "x"\n[params]\nYoung = 1.0\n', r"\[params\]: unknown key.*Young"),
        ('description = "no name"\n', "missing value: 'name'"),
        ('name = "x"\n[[loads.tip]]\nframe = "f"\n', "missing value: 'force'"),
        ('name = "x"\n[loads.params.k]\nunit = "N/m"\n', "missing value: 'value'"),
        ('name = "x"\n[params]\nE = "stiff"\n', "must be a number"),
        ('name = "x"\n[base]\nposition = ["0", "0"]\n', "three formulas"),
        ('name = "x"\n[time]\ndt = 3e-4\n', "whole multiple"),
        ('name = "x"\n[[loads.tip]]\nframe = "G"\nforce = ["0", "0", "1"]\n', "frame must be"),
        ('name = "x"\n[[loads.tip]]\nforce = ["0", "0", "k*uz"]\n', "unknown name 'k'"),
        ("name = \n", "not valid TOML"),
    ],
)
def test_bad_case_files(tmp_path, text, match):
    with pytest.raises(ng.CaseError, match=match):
        ng.load_case(_write(tmp_path, text))


@pytest.mark.parametrize(
    "formula",
    [
        "__import__('os').system('touch PWNED')",
        "t.__class__.__bases__",
        "(lambda: 1)()",
        "open('PWNED', 'w')",
        "[x for x in ()]",
        "t if t else 1",
        "exec('1')",
        "sin(t, 2)",
        "'text'",
    ],
)
def test_case_file_cannot_run_code(tmp_path, monkeypatch, formula):
    import tomli_w

    monkeypatch.chdir(tmp_path)
    for doc in (
        {"name": "evil", "base": {"position": ["0", "0", formula]}},
        {"name": "evil", "loads": {"tip": [{"frame": "f", "force": ["0", "0", formula]}]}},
    ):
        path = tmp_path / "evil.toml"
        path.write_text(tomli_w.dumps(doc))
        with pytest.raises(ng.CaseError, match="not allowed|unknown name|cannot parse|only numbers|takes 1"):
            ng.load_case(path)
    assert not (tmp_path / "PWNED").exists()


def test_unknown_case_name():
    with pytest.raises(ng.CaseError, match="neither a built-in case"):
        ng.load_case("paper-sideways")


@pytest.mark.parametrize("name", ["w0", "q3", "A01", "t", "psi2", "E", "uz", "sin"])
def test_load_parameter_names_may_not_shadow_needlegen_symbols(tmp_path, name):
    text = f'name = "x"\n[[loads.tip]]\nforce = ["0", "0", "{name}"]\n[loads.params.{name}]\nvalue = 1.0\n'
    with pytest.raises(ng.CaseError, match="already taken"):
        ng.load_case(_write(tmp_path, text))


def test_unknown_linear_solver():
    with pytest.raises(ng.SpecError, match="linear_solver"):
        ng.ModelSpec(modes=4, linear_solver="cholesky")


@pytest.mark.parametrize("name", ["/tmp/evil", "../../escape", "a/b", ".hidden", "", "x" * 200])
def test_a_case_name_cannot_place_files_outside_the_output_folder(tmp_path, capsys, name):
    case = tmp_path / "c.toml"
    case.write_text(f'name = "{name}"\n')
    out = tmp_path / "out"
    assert main(["simulate", str(case), "--modes", "1", "--out", str(out), "--no-plot"]) == 2
    err = capsys.readouterr().err
    assert ("not a plain file name" in err or "missing value: 'name'" in err) and "Traceback" not in err
    assert not out.exists()
    with pytest.raises(ng.CaseError, match="plain file name"):
        ng.Case(name=name)


def test_result_files_get_ordinary_permissions(tmp_path, capsys):
    import os
    import stat

    mask = os.umask(0o022)
    try:
        assert main(["simulate", "paper-fixed", "--modes", "1", "--t-end", "1.1", "--out", str(tmp_path)]) == 0
    finally:
        os.umask(mask)
    for f in ("paper-fixed.csv", "paper-fixed.png"):
        assert stat.S_IMODE((tmp_path / f).stat().st_mode) == 0o644, f
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".tmp-")]


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0 and capsys.readouterr().out.strip() == f"needlegen {ng.__version__}"


@pytest.mark.parametrize(
    "formula, match",
    [
        ("10**10**10", "overflows"),
        ("9**9**9*t", "overflows"),
        ("1/0", "division by zero"),
        ("1e999", "not finite"),
        ("log(0)*t", "outside the domain of log"),
        ("sqrt(-1)", "outside the domain of sqrt"),
        ("1/(t - t)", "infinite or undefined"),
        ("9" * 400, "too large|not finite"),
    ],
)
def test_formula_constants_are_bounded_and_name_the_formula(tmp_path, formula, match):
    import time

    text = f'name = "x"\n[[loads.tip]]\nforce = ["0", "0", "{formula}"]\n'
    t0 = time.process_time()
    with pytest.raises(ng.CaseError, match=rf"tip load component z: '.*': .*({match})"):
        ng.load_case(_write(tmp_path, text))
    assert time.process_time() - t0 < 5.0  # refused, not computed
    base = f'name = "x"\n[base]\nposition = ["0", "{formula}", "0"]\n'
    with pytest.raises(ng.CaseError, match=rf"base position y: '.*': .*({match})"):
        ng.load_case(_write(tmp_path, base))


def test_base_motion_that_is_not_finite_at_some_time_is_refused_naming_it(model4, tmp_path):
    case = ng.load_case(
        _write(tmp_path, 'name = "x"\n[time]\nt_end = 2.0\n[base]\nposition = ["0", "0", "1e-3*log(t-1)"]\n')
    )
    with pytest.raises(ng.CaseError, match=r"not finite at t = 0 s \(its position R is nan\).*log\(t-1\)"):
        model4.simulate(case)


@pytest.mark.parametrize(
    "content, match",
    [
        (b'name = "x"\ndescription = "caf\xe9"\n', "not UTF-8"),
        (b"a = " + b"[" * 5000 + b"]" * 5000 + b"\n", "not valid TOML|nested"),
        (b"x = 1\n" * 200_000, "at most"),
    ],
)
def test_unreadable_case_files_give_one_line(tmp_path, capsys, content, match):
    path = tmp_path / "case.toml"
    path.write_bytes(content)
    assert main(["simulate", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and re.search(match, err[0]), err
    assert not (tmp_path / "out").exists()


def test_a_folder_given_as_the_case_is_refused(tmp_path, capsys):
    assert main(["simulate", str(tmp_path), "--out", str(tmp_path / "out")]) == 2
    assert "is a folder, not a case file" in capsys.readouterr().err


def test_a_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "case.toml"
    path.write_bytes(b"\xef\xbb\xbf" + b'name = "bom"\n[time]\nt_end = 0.5\n')
    assert ng.load_case(path).name == "bom"


def test_a_run_that_cannot_fit_in_memory_is_refused_before_it_starts(model4, capsys, tmp_path):
    with pytest.raises(ng.CaseError, match=r"need about .* GiB of memory, and .* GiB are available"):
        model4.simulate(ng.cases.paper_fixed(), t_end=1e9)
    assert main(["simulate", "paper-fixed", "--t-end", "1e9", "--out", str(tmp_path)]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert not any(tmp_path.iterdir())


def test_an_unwritable_models_root_is_refused_before_any_derivation(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    t0 = __import__("time").perf_counter()
    assert main(["generate", "--modes", "3", "--out", str(blocker / "models")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "a part of its path is a file" in err[0] and "set NEEDLEGEN_MODELS" in err[0]
    assert __import__("time").perf_counter() - t0 < 5.0  # checked first, not after the derivation


def test_writability_is_checked_with_the_permissions(tmp_path, monkeypatch, capsys):
    import os

    import needlegen.store.locks as locks

    real = os.access
    root = tmp_path / "ro"
    root.mkdir()
    # as for a user without write permission on this folder only (tests may run as root)
    monkeypatch.setattr(locks.os, "access", lambda p, mode: False if os.fspath(p) == str(root) else real(p, mode))
    with pytest.raises(ng.StoreError, match="is not writable; make it writable, or set NEEDLEGEN_MODELS"):
        locks.check_writable(root)
    locks.check_writable(tmp_path)  # the other folders are fine
    assert main(["generate", "--modes", "3", "--out", str(root)]) == 2
    assert "is not writable" in capsys.readouterr().err
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(ng.StoreError, match="is a file, not a folder; remove it or set NEEDLEGEN_MODELS"):
        locks.check_writable(blocker)


def test_usage_errors_divergence_and_compiler_output_are_one_line(tmp_path, capsys, monkeypatch):
    with pytest.raises(SystemExit) as stop:
        main(["simulate", "paper-fixed", "--no-such-flag"])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unrecognized arguments" in err[0] and "--help" in err[0]
    case = _write(tmp_path, 'name = "x"\n[time]\nt_end = 0.5\n[[loads.tip]]\nforce = ["0", "0", "exp(1000*t)"]\n')
    assert main(["simulate", str(case), "--no-plot", "--out", str(tmp_path / "out")]) == 2
    err = [ln for ln in capsys.readouterr().err.strip().splitlines() if not ln.startswith("needlegen: ritz")]
    errors = [ln for ln in err if ln.startswith("needlegen: error")]  # (the rest: generation progress)
    assert len(errors) == 1 and err[-1] == errors[0] and "diverged at t =" in errors[0] and "reduce dt" in errors[0]


def test_a_compiler_failure_is_one_line_and_complete_with_verbose(tmp_path, capsys, monkeypatch):
    import shutil

    shutil.copytree(REPO_GENERATED / "ritz-n01", tmp_path / "ritz-n01", ignore=shutil.ignore_patterns("build"))
    fake = tmp_path / "cc"
    fake.write_text("#!/bin/sh\necho 'model.c:1: error: this compiler always fails' >&2\necho detail >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("CC", str(fake))
    monkeypatch.setenv("NEEDLEGEN_MODELS", str(tmp_path))
    assert main(["simulate", "paper-fixed", "--modes", "1", "--no-plot", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err[-1:]) == 1 and "this compiler always fails" in err[-1] and "more lines with -v" in err[-1]


def test_case_values_beyond_the_numbers_are_refused(tmp_path, capsys):
    big = _write(tmp_path, 'name = "x"\n[params]\nE = ' + "9" * 5000 + "\n")
    assert main(["simulate", str(big), "--out", str(tmp_path / "o")]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert main(["simulate", "paper-fixed", "--t-end", "1e300", "--dt", "1e-300", "--output-dt", "1e-300"]) == 2
    err = capsys.readouterr().err
    assert "at most 1e+15" in err or "at most 1e15" in err
    with pytest.raises(ng.CaseError, match="take a larger dt"):
        ng.cases.paper_fixed().with_time(t_end=1e300, dt=1e-300, output_dt=1e-300)


def test_a_device_is_not_taken_for_a_folder(capsys):
    assert main(["simulate", "/dev/null"]) == 2
    assert "not a regular file" in capsys.readouterr().err


def test_result_files_appear_together_and_dead_writers_temporaries_are_removed(tmp_path):
    import subprocess
    import sys

    from needlegen.results.files import atomic_write, written_together

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    stale = tmp_path / f".tmp-x.csv.{int(dead.stdout)}-abc.csv"  # left by a killed process
    stale.write_text("half")
    mine = tmp_path / ".tmp-x.csv.1-abc.csv"  # pid 1 is alive: not touched
    mine.write_text("other")
    atomic_write(tmp_path / "x.csv", lambda p: open(p, "w").write("new"))
    assert not stale.exists() and mine.exists() and (tmp_path / "x.csv").read_text() == "new"
    with pytest.raises(KeyboardInterrupt):
        with written_together():
            atomic_write(tmp_path / "x.csv", lambda p: open(p, "w").write("newer"))
            raise KeyboardInterrupt  # as if Ctrl-C came while the plot was drawn
    assert (tmp_path / "x.csv").read_text() == "new"  # the old set stays whole
    assert sorted(p.name for p in tmp_path.iterdir()) == [".tmp-x.csv.1-abc.csv", "x.csv"]


def test_an_internal_error_is_one_line_and_the_traceback_needs_verbose(monkeypatch, capsys):
    import needlegen.cli as cli

    def boom(args):
        raise KeyError("surprise")

    monkeypatch.setattr(cli, "cmd_list", boom)
    assert main(["list"]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "internal error (KeyError" in err[0] and "-v" in err[0]
    with pytest.raises(KeyError):
        main(["-v", "list"])
