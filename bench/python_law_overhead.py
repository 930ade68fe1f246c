#!/usr/bin/env python3
"""The cost of a control law written in Python: the same run (leg_pid on the task-space plant,
the model's home pose held) with the C++ law and with examples/python_law/leg_pid.py, the
difference per control step being what the Python law adds per call (crossing into Python, its
NumPy work, the GIL). Run by hand, with the build's module on the path:

    PYTHONPATH=python:build/python /usr/bin/python3 bench/python_law_overhead.py [--repeat N]
"""
import argparse
import os
import sys
import time

import numpy as np

import stewartlab as sl

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(SOURCE, "examples", "python_law"))
import leg_pid  # noqa: E402


def best_time(model, make_controller, spec, repeat):
    """The fastest of `repeat` runs (s): the least disturbed by the machine's other work."""
    trajectory = sl.SinusoidTrajectory()
    trajectory.offset = model.home_pose
    times = []
    for _ in range(repeat):
        plant, sensor = sl.TaskSpacePlant(model), sl.Sensor(sl.VelocityNoiseSpec(), 1)
        controller = make_controller()
        start = time.perf_counter()
        result = sl.run_closed_loop(model, plant, sensor, controller, trajectory, spec)
        times.append(time.perf_counter() - start)
        assert result.status == sl.RunStatus.ok, result.message
    return min(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per law (default 5)")
    parser.add_argument("--duration", type=float, default=1.0, help="simulated s (default 1)")
    args = parser.parse_args()
    model = sl.load_model(os.path.join(SOURCE, "models", "mathworks-stewart.toml"))
    spec = sl.RunSpec()
    spec.duration = args.duration
    spec.log_every = 0
    spec.start_pose = model.home_pose
    steps = round(spec.duration * spec.control_rate) + 1
    law = sl.make_law("leg_pid", model)
    params = {"kp": 4e6, "ki": 1e6, "kd": 1e4, "preload": leg_pid.demo_preload(model)}
    cpp = best_time(model, lambda: law.make(model), spec, args.repeat)
    python = best_time(model, lambda: leg_pid.LegPid(model, params), spec, args.repeat)
    print(f"{steps} control steps, best of {args.repeat} runs")
    print(f"C++ leg_pid:    {cpp:.3f} s, {1e6 * cpp / steps:.1f} us per step")
    print(f"Python leg_pid: {python:.3f} s, {1e6 * python / steps:.1f} us per step")
    print(f"Python law's overhead: {1e6 * (python - cpp) / steps:.1f} us per call")


if __name__ == "__main__":
    main()
