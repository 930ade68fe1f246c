"""C++ law plugins in the stock command (`--plugin LIB.so`, a study's `plugins` key): their laws
run and are listed; the results file records each plugin (path, SHA-256 of its bytes, its laws);
--resume and merge refuse a file whose plugin changed, naming it; the report's replay study
loads the plugin again; every refusal (no such file, not a shared library, no entry point,
another NDEBUG's ABI stamp, a law name already registered) is exit 2 with what and where.
The installed package's route (build against it, MPI, shards) is install.custom_law's.

Run by ctest with STEWARTLAB_CLI, STEWARTLAB_SOURCE_DIR and STEWARTLAB_TEST_PLUGINS (the build's
tests/plugins, where tests/plugins/CMakeLists.txt puts the plugins) set.
"""
import hashlib
import os
import re
import shutil
import subprocess

import h5py

from results_support import CLI, PLATE_STUDY, REPORT, TempDirTest, config_of, differences, run

PLUGINS = os.environ["STEWARTLAB_TEST_PLUGINS"]
PD_GRAVITY = os.path.join(PLUGINS, "libtest_pd_gravity.so")


def study_text(plugins=None):
    """The plate study with the plugin's law beside a built-in one."""
    lines = [f'extends = "{PLATE_STUDY}"', 'name = "plugin"', "trials = 4"]
    if plugins is not None:
        lines.append("plugins = [" + ", ".join(f'"{p}"' for p in plugins) + "]")
    lines += ["[controllers.pd_gravity]", "[controllers.computed_torque]"]
    return "\n".join(lines) + "\n"


class LawPluginTest(TempDirTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.study = cls.write("study.toml", study_text())

    def refused(self, result, *needles):
        self.assertEqual(result.returncode, 2, result.stderr)
        for needle in needles:
            self.assertIn(needle, result.stderr)
        self.assertNotIn("Traceback", result.stderr)

    def test_laws_lists_the_plugins_law_with_its_parameters(self):
        result = run("laws", "pd_gravity", "--plugin", PD_GRAVITY)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("pd_gravity: task-space PD with gravity compensation", result.stdout)
        for key, default in (("kp", "1e+06"), ("kd", "60000"), ("friction_hat", "900")):
            self.assertRegex(result.stdout, rf"\n  {key} +{re.escape(default)} ")
        self.refused(run("laws", "pd_gravity"), 'unknown control law "pd_gravity"')

    def test_the_results_file_records_path_content_hash_and_laws(self):
        out = self.path("recorded.h5")
        result = run("study", self.study, "--plugin", PD_GRAVITY, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        config = config_of(out)
        with open(PD_GRAVITY, "rb") as f:
            sha256 = hashlib.sha256(f.read()).hexdigest()
        self.assertEqual(config["law_libraries"],
                         {PD_GRAVITY: {"kind": "plugin", "sha256": sha256,
                                       "laws": ["pd_gravity"]}})
        self.assertEqual(config["study"]["plugins"], [PD_GRAVITY])
        with h5py.File(out, "r") as f:
            self.assertEqual(f["runs/pd_gravity"].attrs["law"], "pd_gravity")
            self.assertEqual(list(f["runs/pd_gravity/status"][:]), [0] * 4)

    def test_a_study_key_is_relative_to_its_file_and_gives_the_same_file(self):
        os.makedirs(self.path("sub/lib"), exist_ok=True)
        shutil.copy(PD_GRAVITY, self.path("sub/lib/libpd.so"))
        study = os.path.join(self.path("sub"), "keyed.toml")
        with open(study, "w") as f:
            f.write(study_text(["lib/libpd.so"]))
        by_key, by_option = self.path("by_key.h5"), self.path("by_option.h5")
        result = subprocess.run([CLI, "study", study, "--out", by_key], cwd="/",
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        copied = self.path("sub/lib/libpd.so")
        result = run("study", self.study, "--plugin", copied, "--out", by_option)
        self.assertEqual(result.returncode, 0, result.stderr)
        # The same configuration (plugins resolved to the same file), the same numbers.
        self.assertEqual(config_of(by_key)["study"]["plugins"], [copied])
        self.assertEqual(differences(by_key, by_option), [])

    def test_resume_and_merge_refuse_a_changed_plugin_naming_it(self):
        plugin = self.path("changing/libpd.so")
        os.makedirs(os.path.dirname(plugin), exist_ok=True)
        shutil.copy(PD_GRAVITY, plugin)
        whole, half1, half2 = (self.path(n) for n in ("whole.h5", "half1.h5", "half2.h5"))
        for out, extra in ((whole, ["--trials", "2"]), (half1, ["--shard", "1/2"])):
            result = run("study", self.study, "--plugin", plugin, "--out", out, *extra)
            self.assertEqual(result.returncode, 0, result.stderr)
        with open(plugin, "ab") as f:
            f.write(b"\0rebuilt")  # trailing bytes: still loadable, another content hash
        result = run("study", self.study, "--plugin", plugin, "--out", half2, "--shard", "2/2")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.refused(run("study", self.study, "--plugin", plugin, "--out", whole, "--resume"),
                     plugin, "sha256")
        self.refused(run("merge", self.path("merged.h5"), half1, half2), plugin, "sha256")

    def test_the_reports_replay_study_loads_the_plugin(self):
        out = self.path("replayed.h5")
        result = run("study", self.study, "--plugin", PD_GRAVITY, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        report = self.path("report")
        result = subprocess.run([REPORT, out, "--out", report], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        replay = self.path("replay.h5")
        result = run("study", os.path.join(report, "study.toml"), "--out", replay)
        self.assertEqual(result.returncode, 0, result.stderr)
        with h5py.File(out, "r") as a, h5py.File(replay, "r") as b:
            self.assertEqual(a["runs/pd_gravity/itse"][:].tolist(),
                             b["runs/pd_gravity/itse"][:].tolist())

    def test_refusals_are_exit_2_naming_the_file(self):
        missing = self.path("nowhere/libnone.so")
        self.refused(run("laws", "--plugin", missing), missing, "no such file")
        text = self.path("text.so")
        with open(text, "w") as f:
            f.write("not a library\n")
        self.refused(run("laws", "--plugin", text), text, "cannot be loaded")
        other = os.path.join(PLUGINS, "libtest_not_a_plugin.so")
        self.refused(run("laws", "--plugin", other), other, "not a stewartlab law plugin",
                     "stewartlab_law_plugin_v1")
        ndebug = os.path.join(PLUGINS, "libtest_other_ndebug.so")
        self.refused(run("study", self.study, "--plugin", ndebug, "--out", self.path("x.h5")),
                     ndebug, "built for another stewartlab", "NDEBUG")
        clash = os.path.join(PLUGINS, "libtest_clashing_law.so")
        self.refused(run("laws", "--plugin", clash), clash, 'control law "leg_pid" is already')
        # The same law from two files.
        twin = self.path("twin.so")
        shutil.copy(PD_GRAVITY, twin)
        self.refused(run("laws", "--plugin", PD_GRAVITY, "--plugin", twin), twin,
                     'control law "pd_gravity" is already')
        bad = self.path("bad.toml")
        with open(bad, "w") as f:
            f.write(study_text().replace('name = "plugin"', 'name = "plugin"\nplugins = [3]'))
        self.refused(run("study", bad, "--out", self.path("y.h5")), "bad.toml", "'plugins'",
                     "must hold strings only")
        self.assertFalse(os.path.exists(self.path("x.h5")))


if __name__ == "__main__":
    import unittest

    unittest.main()
