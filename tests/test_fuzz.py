"""Fuzz tests of the two parsers that read user text: formulas and case files (hypothesis, with a
fixed seed and a bounded budget). Whatever the input: a result or one needlegen error, never
another exception, never a hang, never code run, never a file written."""

from __future__ import annotations

import contextlib
import os
import sys
import time

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import needlegen as ng  # noqa: E402
from needlegen.simulation.cases import parse_case, parse_case_text  # noqa: E402
from needlegen.spec.expressions import FUNCTIONS, build_casadi, parse  # noqa: E402

BUDGET = settings(
    derandomize=True,  # a fixed seed: CI runs the same examples every time
    max_examples=300,
    deadline=2000,  # ms per example: a hang fails
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    database=None,
)

#: what parsing must never do: run a program, execute code, open a file for writing
_FORBIDDEN = ("os.system", "subprocess.Popen", "os.exec", "os.spawn", "os.posix_spawn", "exec", "os.remove")
_EVENTS: list[str] = []
_WATCH = [False]


def _audit(event: str, args: tuple) -> None:
    if not _WATCH[0]:
        return
    if event.startswith(_FORBIDDEN) or (
        event == "open" and len(args) > 1 and isinstance(args[1], str) and set(args[1]) & set("wax+")
    ):
        _EVENTS.append(event)


sys.addaudithook(_audit)


@contextlib.contextmanager
def _watched():
    """Record forbidden events while the parser runs (not hypothesis' own machinery)."""
    _EVENTS.clear()
    _WATCH[0] = True
    try:
        yield
    finally:
        _WATCH[0] = False
    assert _EVENTS == [], f"the parser did something it must not: {_EVENTS}"


# warm up once, so that the lazy imports of the parsers (which execute module code) are done
parse_case_text('name = "warm"\n[[loads.tip]]\nforce = ["0", "0", "sin(t)"]\n[base]\nposition = ["0", "0", "t"]\n')


SYMBOLS = {"t", "uz", "duz", "L", "k_t", "x"}
ATOMS = ["t", "uz", "x", "L", "pi", "k_t", "0", "1", "2.5", "1e308", "1e-308", "10", "9", "__import__", "os", "'a'"]
ATOMS += ["1e999", "0x1F", "1_000", "True", "None", "...", "t.real", "[1]", "{}", "lambda: 0", "9" * 400, "1" * 2100]


def _formulas() -> st.SearchStrategy[str]:
    leaf = st.sampled_from(ATOMS)

    def grow(inner):
        binop = st.tuples(inner, st.sampled_from(["+", "-", "*", "/", "**", "//", "%", "@", "<", "and", "|"]), inner)
        call = st.tuples(st.sampled_from([*FUNCTIONS, "eval", "open", "getattr"]), st.lists(inner, max_size=3))
        return st.one_of(
            binop.map(lambda b: f"({b[0]} {b[1]} {b[2]})"),
            call.map(lambda c: f"{c[0]}({', '.join(c[1])})"),
            inner.map(lambda a: f"-{a}"),
        )

    return st.one_of(st.recursive(leaf, grow, max_leaves=25), st.text(max_size=80))


@BUDGET
@given(_formulas())
def test_formulas_parse_or_raise_one_error(tmp_path_factory, text):
    cwd = os.getcwd()
    before = set(os.listdir(cwd))
    t0 = time.process_time()
    import casadi as ca

    env = {name: ca.SX.sym(name) for name in SYMBOLS}
    with _watched():
        try:
            build_casadi(parse(text, SYMBOLS, "fuzz"), env, "fuzz")
        except ng.ExpressionError:
            pass
    assert time.process_time() - t0 < 2.0
    assert set(os.listdir(cwd)) == before


KEYS = ["name", "description", "time", "params", "base", "loads", "t_end", "dt", "output_dt", "rho_inf"]
KEYS += ["breakpoints", "position", "euler_zyx", "tip", "distributed", "frame", "force", "value", "unit", "doc"]
KEYS += ["E", "L", "F_B", "k_t", "maxwell_tip", "../x", "", "params.k"]


def _values() -> st.SearchStrategy:
    scalars = st.one_of(
        st.text(max_size=20),
        st.sampled_from(["x", "paper", "../../etc/x", "/abs", "f", "F", "0", "t", "sin(t)", "10**10**10", "1/0"]),
        st.integers(-(10**30), 10**30),
        st.sampled_from([10**400, -(10**4000), 2**1023, 1e308, 5e-324]),
        st.floats(allow_nan=True, allow_infinity=True),
        st.booleans(),
    )
    return st.recursive(
        scalars,
        lambda inner: st.one_of(
            st.lists(inner, max_size=4),
            st.dictionaries(st.sampled_from(KEYS), inner, max_size=5),
        ),
        max_leaves=30,
    )


def _case_tables() -> st.SearchStrategy[dict]:
    """Tables shaped like case files (a valid name, the known sections), with any values inside,
    so that the parser is exercised past its first check."""
    v = _values()
    formulas = st.one_of(st.lists(st.one_of(st.sampled_from(ATOMS), v), min_size=3, max_size=3), v)
    load = st.one_of(
        st.fixed_dictionaries({}, optional={"frame": st.one_of(st.sampled_from(["f", "F"]), v), "force": formulas}), v
    )
    param = st.one_of(st.fixed_dictionaries({}, optional={"value": v, "unit": v, "doc": v}), v)
    loads = st.one_of(
        st.fixed_dictionaries(
            {},
            optional={
                "tip": st.one_of(st.lists(load, max_size=2), v),
                "distributed": st.one_of(st.lists(load, max_size=2), v),
                "params": st.one_of(
                    st.dictionaries(st.sampled_from(["k_t", "c", "E", "1x", "t"]), param, max_size=3), v
                ),
                "maxwell_tip": v,
            },
        ),
        v,
    )
    time_ = st.one_of(st.dictionaries(st.sampled_from(["t_end", "dt", "output_dt", "rho_inf", "breakpoints"]), v), v)
    base = st.one_of(st.fixed_dictionaries({}, optional={"position": formulas, "euler_zyx": formulas}), v)
    params = st.one_of(st.dictionaries(st.sampled_from(["E", "L", "F_B", "k_t", "nu", "zz"]), v, max_size=3), v)
    return st.fixed_dictionaries(
        {"name": st.one_of(st.just("fz"), v)},
        optional={"description": v, "time": time_, "loads": loads, "base": base, "params": params, "extra": v},
    )


@BUDGET
@given(st.one_of(_case_tables(), st.dictionaries(st.sampled_from(KEYS), _values(), max_size=8)))
def test_case_tables_give_a_case_or_one_case_error(table):
    try:
        with _watched():
            case = parse_case(table, "fuzz")
    except ng.CaseError:
        return
    assert "/" not in case.name and ".." not in case.name


@BUDGET
@given(
    st.one_of(
        st.text(max_size=300),
        st.binary(max_size=300).map(lambda b: b.decode("latin-1")),
        st.sampled_from(['name = "x"\n[params]\nE = ' + "9" * 5000, 'name = "x"\n[time]\nt_end = 1e300\ndt = 1e-300']),
    )
)
def test_case_text_gives_a_case_or_one_case_error(text):
    try:
        with _watched():
            case = parse_case_text(text, "fuzz")
    except ng.CaseError:
        return
    assert "/" not in case.name and ".." not in case.name and case.dt > 0 and case.t_end > 0
