"""A model-based law's `model = "full"`: knowing the legs, computed torque tracks the exact
task-space plant (which has them) far better than with the plate model. With no friction, pulse,
payload or noise, the only model error left to the plate law is the twelve leg bodies (about a
fifth of the task inertia), and to the full law only the 1 ms zero-order hold.

Run by ctest with STEWARTLAB_CLI (the stewartlab executable) and STEWARTLAB_SOURCE_DIR set.
"""
import os
import tempfile
import unittest

import numpy as np

from results_support import SOURCE, open_results, run

STUDY = os.path.join(SOURCE, "studies", "full-model.toml")
# Everything the computed-torque law does not know, off: what remains is the model's legs.
EXACT = ("--nominal", "--set", "plant.friction=0", "--set", "plant.disturbance.magnitude=0",
         "--set", "sensor.velocity_noise_power=0", "--set", "plant.payload.mass=0")


class ControlModelTest(unittest.TestCase):
    def final_error(self, controller):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, f"{controller}.h5")
            done = run("simulate", "--study", STUDY, "--controller", controller, *EXACT,
                       "--set", f"controllers.{controller}.friction_hat=0", "--out", out)
            self.assertEqual(done.returncode, 0, done.stderr)
            with open_results(out) as f:
                self.assertEqual(f[f"runs/{controller}/status"][0], 0)
                return np.asarray(f[f"runs/{controller}/max_abs_error_final"][0])

    def test_the_full_model_removes_the_legs_model_error(self):
        plate = self.final_error("ct_plate")
        full = self.final_error("ct_full")
        # Plate: millimetres (0.5 to 3.4 mm, mrad); full: micrometres (2 to 23 um, urad).
        self.assertTrue(np.all(plate > 3e-4), plate)
        self.assertTrue(np.all(full < 1e-4), full)
        self.assertTrue(np.all(full < plate / 20), (plate, full))


if __name__ == "__main__":
    unittest.main()
