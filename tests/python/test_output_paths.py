"""Bad output paths for `study`, `simulate` and the report: each an input error (exit 2) with
the reason, before any file is created; a controller name that cannot name an HDF5 group is
refused before any file exists; the report's own errors end with a message, never a traceback.

The classes of paths no command may write over or block on: device nodes, FIFOs, sockets and
folders (made in a temporary folder: never the real /dev/null), the study's own input files,
and names too long for the writer's files beside them."""
import os
import shutil
import socket
import stat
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


# A command that blocks (opening a FIFO waits for its other end) fails the test instead.
BLOCKED = 20


def make_node(kind, path):
    """A special file of `kind` at `path`; returns what must stay open while it is used."""
    if kind == "character device":  # as /dev/null (1, 3), in the test's own folder
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    elif kind == "FIFO":
        os.mkfifo(path)
    elif kind == "socket":
        sock = socket.socket(socket.AF_UNIX)
        sock.bind(path)
        return sock
    else:
        os.mkdir(path)
    return None


def identity(path):
    info = os.lstat(path)
    return stat.S_IFMT(info.st_mode), info.st_ino, info.st_rdev


def plate_study_copy(folder):
    """The plate study and its model as files of the test's own (they are written over when
    --out is refused too late)."""
    model = os.path.join(folder, "model.toml")
    shutil.copy(os.path.join(SOURCE, "models", "mathworks-stewart.toml"), model)
    study = os.path.join(folder, "study.toml")
    with open(PLATE_STUDY) as source, open(study, "w") as stream:
        stream.write(source.read().replace('"../../models/mathworks-stewart.toml"', f'"{model}"'))
    return study, model


class SpecialFileTest(unittest.TestCase):
    """Every writer (study, --overwrite, --resume, simulate, merge) refuses a device node, a
    FIFO, a socket and a folder as its output, at once (exit 2) and leaving it as it was, with
    nothing made beside it; every reader (info, export) refuses them as input without blocking;
    export refuses them as --csv."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.inputs = os.path.join(cls.tmp.name, "inputs")
        os.mkdir(cls.inputs)
        cls.good = os.path.join(cls.inputs, "good.h5")
        cls.shards = [os.path.join(cls.inputs, f"shard{i}.h5") for i in (1, 2)]
        for out, extra in [(cls.good, []), (cls.shards[0], ["--shard", "1/2"]),
                           (cls.shards[1], ["--shard", "2/2"])]:
            done = run("study", PLATE_STUDY, "--out", out, "--trials", "2", *extra)
            assert done.returncode == 0, done.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def writers(self, out):
        study = ["study", PLATE_STUDY, "--out", out, "--trials", "1"]
        simulate = ["simulate", "--study", PLATE_STUDY, "--controller", "tsmc_prototype",
                    "--duration", "0.05", "--out", out]
        merge = ["merge", out, *self.shards]
        return [study, study + ["--overwrite"], study + ["--resume"], simulate,
                simulate + ["--overwrite"], merge, merge + ["--overwrite"]]

    def check_kind(self, kind):
        def commands(node):
            csv = os.path.join(self.tmp.name, "csv")
            found = self.writers(node) + [["info", node], ["export", node, "--csv", csv]]
            if kind != "directory":  # a folder is what --csv names
                found.append(["export", self.good, "--csv", node])
            return found

        for k in range(len(commands("node.h5"))):
            folder = tempfile.mkdtemp(dir=self.tmp.name)  # a fresh node for each command
            node = os.path.join(folder, "node.h5")
            try:
                keep = make_node(kind, node)
            except PermissionError:
                self.skipTest(f"cannot make a {kind} here")
            args = commands(node)[k]
            try:
                with self.subTest(kind=kind, command=" ".join(args[:1] + args[3:])):
                    before = identity(node)
                    done = run(*args, timeout=BLOCKED)
                    self.assertEqual(done.returncode, 2, done.stderr)
                    self.assertIn(node, done.stderr)
                    self.assertNotIn("pass --overwrite", done.stderr)
                    self.assertEqual(identity(node), before)
                    self.assertEqual(os.listdir(folder), ["node.h5"])
            finally:
                if keep:
                    keep.close()

    def test_character_device(self):
        self.check_kind("character device")

    def test_fifo(self):
        self.check_kind("FIFO")

    def test_socket(self):
        self.check_kind("socket")

    def test_directory(self):
        self.check_kind("directory")

    def test_special_files_among_the_csv_files(self):
        # export writes its CSV files into --csv: one of their names taken by a FIFO (which
        # would block), a link (which would write elsewhere) or a device is refused untouched.
        elsewhere = os.path.join(self.tmp.name, "elsewhere.csv")
        open(elsewhere, "w").close()
        for kind in ("FIFO", "character device", "link"):
            with self.subTest(kind=kind):
                csv = tempfile.mkdtemp(dir=self.tmp.name)
                node = os.path.join(csv, "runs.csv")
                if kind == "link":
                    os.symlink(elsewhere, node)
                else:
                    make_node(kind, node)
                before = identity(node)
                done = run("export", self.good, "--csv", csv, timeout=BLOCKED)
                self.assertEqual(done.returncode, 2, done.stderr)
                self.assertIn(f"{node}: exists and is not a regular file", done.stderr)
                self.assertEqual(identity(node), before)
                self.assertEqual(os.path.getsize(elsewhere), 0)

    def test_the_study_or_model_file_itself(self):
        folder = tempfile.mkdtemp(dir=self.tmp.name)
        study, model = plate_study_copy(folder)
        link = os.path.join(folder, "link.h5")
        os.symlink(study, link)
        texts = {path: open(path).read() for path in (study, model)}
        for out in (study, model, link):
            for args in (["study", study, "--out", out, "--trials", "1", "--overwrite"],
                         ["study", study, "--model", model, "--out", out, "--trials", "1",
                          "--resume"],
                         ["simulate", "--study", study, "--controller", "tsmc_prototype",
                          "--out", out, "--overwrite"]):
                with self.subTest(out=os.path.basename(out), command=args[0]):
                    done = run(*args, timeout=BLOCKED)
                    self.assertEqual(done.returncode, 2, done.stderr)
                    self.assertIn("which this study reads", done.stderr)
                    for path, text in texts.items():
                        self.assertEqual(open(path).read(), text)
        self.assertEqual(sorted(os.listdir(folder)), ["link.h5", "model.toml", "study.toml"])


class OutFileTest(unittest.TestCase):
    """A temporary folder and an output path in it, for each test."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "out.h5")

    def tearDown(self):
        self.tmp.cleanup()

    def refused(self, *args):
        """The stderr of the command `args`, which must end as an input error."""
        done = run(*args)
        self.assertEqual(done.returncode, 2, done.stderr)
        return done.stderr


class NameLengthTest(OutFileTest):
    """The writer makes F.h5.journal.tmp beside F.h5: a name leaving no room for it is refused
    before any file exists; the longest that fits is written."""

    def test_names_up_to_the_limit(self):
        longest = os.pathconf(self.tmp.name, "PC_NAME_MAX") - len(".journal.tmp")
        for length in (longest + 1, longest + 12, 300):
            out = os.path.join(self.tmp.name, "a" * (length - 3) + ".h5")
            for command in ("study", "simulate"):
                done = (run("study", PLATE_STUDY, "--out", out, "--trials", "1")
                        if command == "study" else
                        run("simulate", "--study", PLATE_STUDY, "--controller", "tsmc_prototype",
                            "--duration", "0.05", "--out", out))
                self.assertEqual(done.returncode, 2, done.stderr)
                self.assertIn(f"the file name is {length} bytes long; at most {longest}",
                              done.stderr)
                self.assertEqual(os.listdir(self.tmp.name), [])
        out = os.path.join(self.tmp.name, "a" * (longest - 3) + ".h5")
        done = run("study", PLATE_STUDY, "--out", out, "--trials", "1")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(os.listdir(self.tmp.name), [os.path.basename(out)])


class InputErrorBeforeAnyFileTest(OutFileTest):
    """Input errors that used to surface while the study ran, after its file was made (exit 1):
    each is exit 2 naming the option or key, and no file exists."""

    def assert_refused(self, reason, *extra, study=PLATE_STUDY):
        done = run("study", study, "--out", self.out, "--trials", "2", *extra)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn(reason, done.stderr)
        self.assertEqual([n for n in os.listdir(self.tmp.name) if not n.endswith(".toml")], [])

    def test_a_controller_given_twice(self):
        self.assert_refused("--controllers names 'tsmc_prototype' twice",
                            "--controllers", "tsmc_prototype,tsmc_prototype")

    def test_a_controller_named_like_a_sweep_variant(self):
        study = os.path.join(self.tmp.name, "variant.toml")
        with open(study, "w") as stream:
            stream.write(f'extends = "{PLATE_STUDY}"\n[sweep]\n'
                         f'"controllers.tsmc_prototype.k1" = [1000.0, 2000.0]\n'
                         f'[controllers.tsmc_prototype]\n'
                         f'[controllers."tsmc_prototype[k1=1000]"]\nlaw = "tsmc_prototype"\n')
        self.assert_refused("controller 'tsmc_prototype[k1=1000]' is named twice", study=study)

    def test_a_payload_on_the_plate_plant(self):
        self.assert_refused("key 'plant.payload.mass': the plate plant", "--set",
                            "plant.payload.mass=5")
        self.assert_refused("key 'uncertainty.payload_mass': the plate plant", "--set",
                            "uncertainty.payload_mass=[0, 5]")
        # A Simbody study with a payload, switched to the plate plant.
        self.assert_refused("key 'plant.payload.mass': the plate plant", "--plant", "plate",
                            study=os.path.join(SOURCE, "tests", "data", "short-study.toml"))

    def test_empty_plant_and_model_options(self):
        self.assert_refused("--plant '': expected simbody, task_space or plate", "--plant", "")
        self.assert_refused("--model '': expected a model file", "--model", "")
        self.assertIn("--plant ''", self.refused("simulate", "--study", PLATE_STUDY, "--controller",
                                                 "tsmc_prototype", "--out", self.out, "--plant",
                                                 ""))

    def test_a_shard_with_no_trial(self):
        self.assert_refused("shard 3/3 holds no trial of the study's 2", "--shard", "3/3")
        self.assertIn("shard 20/20 holds no trial of the study's 12",
                      self.refused("study", PLATE_STUDY, "--out", self.out, "--shard", "20/20"))
        self.assertFalse(os.path.exists(self.out))

    def test_a_control_delay_as_long_as_the_run(self):
        # 0.2 s runs at 1 kHz: 200 periods are the whole run; 199 leave it one period.
        self.assert_refused("key 'plant.control_delay': must be shorter than the run",
                            "--set", "plant.control_delay=200")
        done = run("study", PLATE_STUDY, "--out", self.out, "--trials", "1", "--set",
                   "plant.control_delay=199")
        self.assertEqual(done.returncode, 0, done.stderr)

    def test_control_characters_in_the_name(self):
        for name in ("a\\u0000b", "a\\nb", "a\\tb"):
            with self.subTest(name=name):
                self.assert_refused("key 'name': must not hold control characters", "--set",
                                    f'name="{name}"')


class MisleadingMessageTest(OutFileTest):
    """The messages that pointed at the wrong cause or the wrong remedy."""

    def test_a_quoted_dotted_key(self):
        err = self.refused("study", PLATE_STUDY, "--out", self.out, "--set", '"plant.friction"=5')
        self.assertIn("one key named with a dot", err)
        self.assertIn("plant.friction", err)

    def test_an_unquoted_path_value(self):
        err = self.refused("study", PLATE_STUDY, "--out", self.out, "--set", "model=x.toml")
        self.assertIn("the value 'x.toml' is not a TOML value", err)
        self.assertIn("double quotes", err)

    def test_simulate_into_a_folder(self):
        err = self.refused("simulate", "--study", PLATE_STUDY, "--controller", "tsmc_prototype",
                           "--out", self.tmp.name)
        self.assertIn("is a directory", err)
        self.assertNotIn("--overwrite", err)

    def test_damaged_and_foreign_files_are_told_apart(self):
        done = run("study", PLATE_STUDY, "--out", self.out, "--trials", "1")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(self.out, "r+b") as stream:  # the superblock, after HDF5's signature
            stream.seek(12)
            stream.write(b"\xff" * 16)
        self.assertIn("a damaged HDF5 file", self.refused("info", self.out))
        foreign = os.path.join(self.tmp.name, "foreign.h5")
        with h5py.File(foreign, "w") as f:
            f.attrs["format"] = "another-program"
        self.assertIn("its format attribute is 'another-program'", self.refused("info", foreign))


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
