"""Base trajectories: exact derivatives, Euler angles, SymPy and text inputs; the runtime imports no SymPy."""

import subprocess
import sys

import casadi as ca
import numpy as np
import sympy as sp

import needlegen as ng


def test_sinusoid_derivatives_are_exact():
    tr = ng.Trajectory.sinusoid((0.0, 0.0, 0.2), 2.0)
    t = np.linspace(0, 1, 7)
    b = tr.kinematics(t)
    w = 2 * np.pi * 2.0
    np.testing.assert_allclose(b[:, 2], 0.2 * np.sin(w * t), atol=1e-15)
    np.testing.assert_allclose(b[:, 14], 0.2 * w * np.cos(w * t), atol=1e-13)
    np.testing.assert_allclose(b[:, 20], -0.2 * w**2 * np.sin(w * t), atol=1e-12)
    np.testing.assert_allclose(b[:, 3:12], np.tile(np.eye(3).ravel(), (7, 1)), atol=0)


def test_body_angular_velocity_and_acceleration_from_euler_angles():
    """A = Rz(psi) Ry(theta): omega_f = Ry^T [0, 0, psi'] + [0, theta', 0]."""
    tr = ng.Trajectory.from_text(euler_zyx=("0.7*t**2", "0.3*sin(2*t)", "0"))
    for t in (0.2, 0.9):
        b = tr.at(t)
        psid, th, thd = 1.4 * t, 0.3 * np.sin(2 * t), 0.6 * np.cos(2 * t)
        Ry = np.array([[np.cos(th), 0, np.sin(th)], [0, 1, 0], [-np.sin(th), 0, np.cos(th)]])
        w = Ry.T @ [0, 0, psid] + [0, thd, 0]
        np.testing.assert_allclose(b[15:18], w, atol=1e-13)
        A = b[3:12].reshape(3, 3)
        np.testing.assert_allclose(A.T @ A, np.eye(3), atol=1e-14)
        h = 1e-5
        np.testing.assert_allclose(b[21:24], (tr.at(t + h)[15:18] - tr.at(t - h)[15:18]) / (2 * h), atol=1e-7)


def test_sympy_callable_and_text_trajectories_agree():
    t = sp.Symbol("t")
    a = ng.Trajectory.from_sympy(t, position=[0, sp.sin(t), t**2], euler_zyx=[0.2 * t, 0, sp.cos(t)])
    b = ng.Trajectory.from_callables(
        position=lambda s: [0 * s, ca.sin(s), s**2], euler_zyx=lambda s: [0.2 * s, 0 * s, ca.cos(s)]
    )
    c = ng.Trajectory.from_text(position=("0", "sin(t)", "t**2"), euler_zyx=("0.2*t", "0", "cos(t)"))
    ts = np.linspace(0, 2, 5)
    np.testing.assert_allclose(a.kinematics(ts), b.kinematics(ts), atol=1e-14)
    np.testing.assert_allclose(a.kinematics(ts), c.kinematics(ts), atol=1e-14)


def test_runtime_path_never_imports_sympy():
    code = (
        "import sys, needlegen as ng\n"
        "m = ng.load(modes=4)\n"
        "r = m.simulate(ng.cases.paper_moving(), t_end=0.2)\n"
        "st = m.stepper(); st.step()\n"
        "m.mass_matrix([0, 0, 0, 1, 0, 0, 0] + [0.0] * m.nf)\n"
        "m.simulate_reference(ng.cases.paper_fixed(), t_end=0.1)\n"
        "assert 'sympy' not in sys.modules, 'sympy was imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_rotation_matrix_inputs_equal_euler_angles():
    t = sp.Symbol("t")
    c, s = sp.cos(0.5 * t), sp.sin(0.5 * t)
    a = ng.Trajectory.from_sympy(t, rotation=sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]]))

    def rz(x):
        return ca.vertcat(
            ca.horzcat(ca.cos(0.5 * x), -ca.sin(0.5 * x), 0),
            ca.horzcat(ca.sin(0.5 * x), ca.cos(0.5 * x), 0),
            ca.horzcat(0, 0, 1),
        )

    b = ng.Trajectory.from_callables(rotation=rz)
    e = ng.Trajectory.from_text(euler_zyx=("0.5*t", "0", "0"))
    ts = np.linspace(0, 3, 4)
    np.testing.assert_allclose(a.kinematics(ts), e.kinematics(ts), atol=1e-14)
    np.testing.assert_allclose(b.kinematics(ts), e.kinematics(ts), atol=1e-14)
    np.testing.assert_allclose(e.kinematics(ts)[:, 17], 0.5, atol=1e-15)
