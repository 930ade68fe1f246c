"""Damaged results files (random byte flips and truncations, seeded) fed to `info`, `--resume`
and the report: each ends with a message and exit code 1 or 2 (or reads fine when the damage
missed everything that matters), never with a signal or a Python traceback. A flipped byte in a
dataset's data is found by `info`, which names the dataset, and `--resume` refuses the file."""
import os
import random
import subprocess
import tempfile
import unittest

import h5py

from results_support import PLATE_STUDY, REPORT, SANITIZED, run

MUTATIONS = 24


def report(path, out):
    return subprocess.run([REPORT, path, "--out", out], capture_output=True, text=True,
                          timeout=600)


class DamagedFileTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.good = os.path.join(cls.tmp.name, "good.h5")
        done = run("study", PLATE_STUDY, "--out", cls.good, "--trials", "3", "--timeseries", "2")
        assert done.returncode == 0, done.stderr
        with open(cls.good, "rb") as stream:
            cls.bytes = stream.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def write(self, name, data):
        path = os.path.join(self.tmp.name, name)
        with open(path, "wb") as stream:
            stream.write(data)
        return path

    def assert_clean_exit(self, done, what):
        self.assertIn(done.returncode, (0, 1, 2), f"{what}: {done.returncode}\n{done.stderr}")
        self.assertNotIn("Traceback", done.stderr, what)
        if done.returncode:
            self.assertTrue(done.stderr.strip(), what)

    def test_random_flips_and_truncations_end_cleanly(self):
        rng = random.Random(7)
        for k in range(MUTATIONS):
            data = bytearray(self.bytes)
            if k % 3 == 2:
                data = data[:rng.randrange(len(data))]
                what = f"mutation {k}: truncated to {len(data)} bytes"
            else:
                offsets = [rng.randrange(len(data)) for _ in range(rng.randint(1, 8))]
                for at in offsets:
                    data[at] ^= 1 << rng.randrange(8)
                what = f"mutation {k}: bits flipped at {offsets}"
            path = self.write(f"damaged{k}.h5", bytes(data))
            self.assert_clean_exit(run("info", path), what + " (info)")
            if k % 2 == 0 and not SANITIZED:  # the slow one (a Python start and Matplotlib)
                self.assert_clean_exit(report(path, os.path.join(self.tmp.name, f"report{k}")),
                                       what + " (report)")
            self.assert_clean_exit(run("study", PLATE_STUDY, "--out", path, "--trials", "3",
                                       "--timeseries", "2", "--resume"), what + " (resume)")

    def test_flipped_data_byte_is_named_and_not_resumed(self):
        with h5py.File(self.good, "r") as f:
            chunk = f["runs/tsmc_prototype/rms_force"].id.get_chunk_info(0)
        data = bytearray(self.bytes)
        data[chunk.byte_offset + chunk.size // 2] ^= 0x10
        path = self.write("rms_force.h5", bytes(data))
        info = run("info", path)
        self.assertEqual(info.returncode, 2, info.stderr)
        self.assertIn("/runs/tsmc_prototype/rms_force is damaged", info.stderr)
        resumed = run("study", PLATE_STUDY, "--out", path, "--trials", "3", "--timeseries", "2",
                      "--resume")
        self.assertEqual(resumed.returncode, 2, resumed.stderr)
        self.assertIn("damaged", resumed.stderr)
        with open(path, "rb") as stream:
            self.assertEqual(stream.read(), bytes(data), "a refused resume leaves the file")
        if not SANITIZED:
            rep = report(path, os.path.join(self.tmp.name, "rms_force_report"))
            self.assert_clean_exit(rep, "report of a damaged rms_force")


if __name__ == "__main__":
    unittest.main()
