"""The MathWorks demo's PID per leg (lib/stewartlab/control/leg_pid.cpp) written in Python, as a
stewartlab law: the bindings' tests compare it with the C++ law, bench/python_law_overhead.py
times it against it, and run_study.py runs it in a study.

    F_i = Kp e_i + Ki int(e_i) + Kd (l_dot_ref,i - l_dot_i),   e_i = l_ref,i - l_i
"""
import numpy as np

import stewartlab as sl


def demo_preload(model):
    """The demo's integrator preload per leg (N): (m_upper + m_lower + 1.3 m_plate / 6) g."""
    return ((model.upper_leg.mass + model.lower_leg.mass + 1.3 * model.plate.mass / 6.0)
            * np.linalg.norm(model.gravity))


class LegPid:
    """One run's controller: made by the registry for each run as LegPid(model, params)."""

    def __init__(self, model, params):
        self.model = model
        self.kp, self.ki, self.kd = params["kp"], params["ki"], params["kd"]
        self.preload = params["preload"]
        self.integral = None

    def reset(self, t0):
        self.integral = np.full(6, self.preload / self.ki)  # m s: Ki int(e) starts at preload

    def compute(self, measurement, reference, dt):
        measured = sl.leg_kinematics(self.model, measurement.q)
        desired = sl.leg_kinematics(self.model, reference.q)
        e = desired.length - measured.length
        e_dot = desired.J @ reference.q_dot - measured.J @ measurement.q_dot
        self.integral += e * dt
        return self.kp * e + self.ki * self.integral + self.kd * e_dot  # N per leg, no s


def register(name="py_leg_pid"):
    """Registers the law under `name` with leg_pid's parameters and defaults."""
    sl.register_law(name, LegPid, summary="leg_pid written in Python (examples/python_law)",
                    params={"kp": (4e6, "N/m", "proportional gain"),
                            "ki": (1e6, "N/(m s)", "integral gain"),
                            "kd": (1e4, "N s/m", "derivative gain"),
                            "preload": (demo_preload, "N", "initial integral force per leg")})
