"""A 1 kHz haptic loop: base pose from a (simulated) device, reaction force back to the hand.

    python examples/haptic_loop.py

The device here is a stand-in: a hand moving the handle sideways with a 5 mm, 1 Hz sinusoid and a
slow yaw. A real loop would read the pose from the device driver, difference it for velocities
and accelerations (or take them from the driver), and send -F to the motors.
"""

import time

import numpy as np

import needlegen as ng


def device_base_kinematics(t: float) -> np.ndarray:
    """b (24,) = [R, A (row-major), Rd, omega (body), Rdd, alpha (body)] of the handle at time t."""
    w = 2 * np.pi * 1.0
    R = [0.0, 0.005 * np.sin(w * t), 0.0]
    Rd = [0.0, 0.005 * w * np.cos(w * t), 0.0]
    Rdd = [0.0, -0.005 * w**2 * np.sin(w * t), 0.0]
    psi, psid = 0.1 * t, 0.1  # yaw about z, constant rate
    A = np.array([[np.cos(psi), -np.sin(psi), 0], [np.sin(psi), np.cos(psi), 0], [0, 0, 1]])
    return np.concatenate([R, A.ravel(), Rd, [0, 0, psid], Rdd, [0, 0, 0]])


def main(duration: float = 2.0, dt: float = 1e-3) -> np.ndarray:
    model = ng.load(modes=4)
    p = model.parameters(F_B=0.0)
    st = model.stepper(p, dt=dt, b0=device_base_kinematics(0.0))
    n = int(round(duration / dt))
    felt = np.empty((n, 3))
    t0 = time.perf_counter()
    for k in range(n):
        st.b[:] = device_base_kinematics((k + 1) * dt)
        y = st.step()
        felt[k] = -y[:3]  # the force the shaft exerts on the hand, in F
    wall = time.perf_counter() - t0
    per_step = wall / n * 1e6
    print(f"{n} steps of {dt * 1e3:g} ms in {wall * 1e3:.1f} ms ({per_step:.1f} us per step incl. the device stub)")
    print(f"peak felt force |F| = {np.abs(felt).max():.3e} N")
    return felt


if __name__ == "__main__":
    main()
