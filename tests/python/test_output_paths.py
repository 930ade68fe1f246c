"""Bad output paths for `study`, `simulate` and the report: each an input error (exit 2) with
the reason, before any file is created; a controller name that cannot name an HDF5 group is
refused before any file exists; the report's own errors end with a message, never a traceback."""
import os
import shutil
import subprocess
import tempfile
import unittest

import h5py

from results_support import PLATE_STUDY, REPORT, SANITIZED, SOURCE, run


class ReadOnlyDir:
    """A folder this process cannot write in: a read-only tmpfs as root (root ignores
    permissions), a mode-555 folder otherwise."""

    def __init__(self, parent):
        self.path = os.path.join(parent, "read-only")
        os.mkdir(self.path)
        self.mounted = False
        if os.geteuid() == 0:
            done = subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs",
                                   self.path], capture_output=True)
            self.mounted = done.returncode == 0
        else:
            os.chmod(self.path, 0o555)
        self.usable = self.mounted or os.geteuid() != 0

    def cleanup(self):
        if self.mounted:
            subprocess.run(["umount", self.path], capture_output=True)
        else:
            os.chmod(self.path, 0o755)


class OutputPathTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def assert_refused(self, out, reason, command="study"):
        args = (["study", PLATE_STUDY, "--out", out, "--trials", "1"] if command == "study" else
                ["simulate", "--study", PLATE_STUDY, "--controller", "tsmc_prototype", "--out",
                 out])
        done = run(*args)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn(reason, done.stderr)
        return done

    def test_bad_paths_are_input_errors_with_the_reason(self):
        self.assert_refused("", "the output path is empty")
        self.assert_refused(self.tmp.name, "is a directory")
        missing = os.path.join(self.tmp.name, "no-such-dir", "x.h5")
        self.assert_refused(missing, "does not exist")
        self.assert_refused(missing, "does not exist", command="simulate")
        text = os.path.join(self.tmp.name, "file.txt")
        open(text, "w").close()
        self.assert_refused(os.path.join(text, "x.h5"), "is not a directory")
        self.assertEqual(sorted(os.listdir(self.tmp.name)), ["file.txt"])

    def test_read_only_directory(self):
        ro = ReadOnlyDir(self.tmp.name)
        try:
            if not ro.usable:
                self.skipTest("cannot make a read-only folder here (root without mount)")
            self.assert_refused(os.path.join(ro.path, "x.h5"), "cannot write in directory")
        finally:
            ro.cleanup()

    def test_controller_names_that_cannot_name_a_group(self):
        model = os.path.join(SOURCE, "models", "mathworks-stewart.toml")
        for name in ("a/b", ".", ".hidden"):
            study = os.path.join(self.tmp.name, "bad.toml")
            with open(study, "w") as stream:
                stream.write(f'name = "bad"\nmodel = "{model}"\n[run]\nduration = 0.05\n'
                             f'[plant]\ntype = "plate"\n'
                             f'[controllers."{name}"]\nlaw = "tsmc_prototype"\n')
            out = os.path.join(self.tmp.name, "bad.h5")
            done = run("study", study, "--out", out)
            self.assertEqual(done.returncode, 2, f"{name}: {done.stderr}")
            self.assertIn("cannot name a results group", done.stderr, name)
            self.assertEqual(sorted(os.listdir(self.tmp.name)), ["bad.toml"], name)


@unittest.skipIf(SANITIZED, "the report is Python, which the sanitizers do not instrument")
class ReportErrorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.good = os.path.join(cls.tmp.name, "good.h5")
        done = run("study", PLATE_STUDY, "--out", cls.good, "--trials", "2", "--timeseries", "1")
        assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def report(self, path, out):
        return subprocess.run([REPORT, path, "--out", out], capture_output=True, text=True,
                              timeout=600)

    def assert_error(self, done, code, text):
        self.assertEqual(done.returncode, code, done.stderr)
        self.assertIn(text, done.stderr)
        self.assertNotIn("Traceback", done.stderr)

    def copy(self, name):
        path = os.path.join(self.tmp.name, name)
        shutil.copy(self.good, path)
        return path

    def test_out_naming_a_file(self):
        text = os.path.join(self.tmp.name, "a-file")
        open(text, "w").close()
        self.assert_error(self.report(self.good, text), 2, "is a file, not a folder")
        self.assert_error(self.report(self.good, os.path.join(text, "sub")), 2,
                          "cannot create the folder")

    def test_read_only_out(self):
        ro = ReadOnlyDir(self.tmp.name)
        try:
            if not ro.usable:
                self.skipTest("cannot make a read-only folder here (root without mount)")
            self.assert_error(self.report(self.good, ro.path), 2, "read-only")
            self.assert_error(self.report(self.good, os.path.join(ro.path, "new")), 2,
                              "cannot create the folder")
        finally:
            ro.cleanup()

    def test_missing_group(self):
        path = self.copy("no-runs.h5")
        with h5py.File(path, "r+") as f:
            del f["runs"]
        self.assert_error(self.report(path, os.path.join(self.tmp.name, "r1")), 2,
                          "damaged or incomplete results file")

    def test_trial_cut_short(self):
        # Rows of a trial whose /trials/id row never came: not counted, no IndexError.
        path = self.copy("cut.h5")
        with h5py.File(path, "r+") as f:
            f["trials/id"].resize(1, axis=0)
        done = self.report(path, os.path.join(self.tmp.name, "r2"))
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.tmp.name, "r2", "index.html"), encoding="utf-8") as stream:
            self.assertIn("Incomplete: 1 of 2", stream.read())

    def test_damaged_data(self):
        path = self.copy("flipped.h5")
        with h5py.File(self.good, "r") as f:
            chunk = f["runs/tsmc_prototype/itse"].id.get_chunk_info(0)
        with open(path, "r+b") as stream:
            stream.seek(chunk.byte_offset + chunk.size // 2)
            byte = stream.read(1)
            stream.seek(-1, 1)
            stream.write(bytes([byte[0] ^ 0x20]))
        self.assert_error(self.report(path, os.path.join(self.tmp.name, "r3")), 2, "damaged")

    def test_version_1_file_is_refused_clearly(self):
        path = os.path.join(self.tmp.name, "v1.h5")
        with h5py.File(path, "w") as f:
            f.attrs["format"] = "stewartlab-results"
            f.attrs["format_version"] = 1
        self.assert_error(self.report(path, os.path.join(self.tmp.name, "r4")), 2,
                          "format version 1")
        info = run("info", path)
        self.assertEqual(info.returncode, 2)
        self.assertIn("format version 1", info.stderr)


if __name__ == "__main__":
    unittest.main()
