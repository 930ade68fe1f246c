"""Damaged results files (random byte flips and truncations, seeded) fed to `info`, `--resume`
and the report: each ends with a message and exit code 1 or 2 (or reads fine when the damage
missed everything that matters), never with a signal or a Python traceback. A flipped byte in a
dataset's data is found by `info`, which names the dataset, and `--resume` refuses the file; so
is a flipped byte in an attribute (its checksum), and `stewartlab.results.open` never crashes."""
import concurrent.futures
import os
import random
import signal
import subprocess
import sys
import tempfile
import traceback
import unittest

import h5py

from results_support import PLATE_STUDY, REPORT, SANITIZED, SOURCE, run

sys.path.insert(0, os.path.join(SOURCE, "python"))
import stewartlab.results as sr  # noqa: E402

MUTATIONS = 24


# The damaged files are checked two at a time: each check is a few processes that mostly wait
# on their start-up.
WORKERS = 2


def in_parallel(check, items):
    """check(item) for every item, WORKERS at a time: the results in the items' order (for the
    test's thread to assert on)."""
    with concurrent.futures.ThreadPoolExecutor(WORKERS) as pool:
        return list(pool.map(check, items))


def report(path, out):
    return subprocess.run([REPORT, path, "--out", out],
                          capture_output=True, text=True, timeout=600)


class GoodFileTest(unittest.TestCase):
    """Tests on damaged copies of one good file (cls.good, its bytes cls.bytes)."""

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


class DamagedFileTest(GoodFileTest):
    def assert_clean_exit(self, done, what):
        self.assertIn(done.returncode, (0, 1, 2), f"{what}: {done.returncode}\n{done.stderr}")
        self.assertNotIn("Traceback", done.stderr, what)
        if done.returncode:
            self.assertTrue(done.stderr.strip(), what)

    def test_random_flips_and_truncations_end_cleanly(self):
        rng = random.Random(7)
        mutations = []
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
            mutations.append((k, self.write(f"damaged{k}.h5", bytes(data)), what))

        def commands(mutation):
            """The mutation's commands, in order (the resume last: it may change the file)."""
            k, path, what = mutation
            done = [(run("info", path), what + " (info)")]
            if k % 2 == 0 and not SANITIZED:  # the slow one (a Python start and Matplotlib)
                done.append((report(path, os.path.join(self.tmp.name, f"report{k}")),
                             what + " (report)"))
            done.append((run("study", PLATE_STUDY, "--out", path, "--trials", "3",
                             "--timeseries", "2", "--resume"), what + " (resume)"))
            return done

        for done in in_parallel(commands, mutations):
            for result, what in done:
                self.assert_clean_exit(result, what)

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


def open_in_python(path):
    """stewartlab.results.open(path) in a child forked from this process, which imported the
    package once (a Python started per file would spend a second importing pandas and h5py):
    its exit (a signal is a crash, and so is an alarm after 120 s) and its stderr."""
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(read_end)
        os.dup2(write_end, 2)
        signal.alarm(120)
        code = 0
        try:
            sr.open(path)
        except sr.InputError as err:
            print(err, file=sys.stderr)
            code = 2
        except BaseException:  # anything else is a crash of the reader
            traceback.print_exc()
            code = 1
        sys.stderr.flush()
        os._exit(code)
    os.close(write_end)
    with os.fdopen(read_end, errors="replace") as stream:
        stderr = stream.read()
    _, status = os.waitpid(pid, 0)
    return subprocess.CompletedProcess(path, os.waitstatus_to_exitcode(status), "", stderr)


def heap_offsets(data):
    """Byte offsets inside HDF5's global heap collections ("GCOL"), where variable-length
    texts (config, units, columns, descriptions) live without a checksum of HDF5's own."""
    offsets, at = [], data.find(b"GCOL")
    while at >= 0:
        size = int.from_bytes(data[at + 8:at + 16], "little")
        offsets.extend(range(at + 16, min(at + size, len(data))))
        at = data.find(b"GCOL", at + 4)
    return offsets


class DamagedAttributeTest(GoodFileTest):
    """A flipped byte in an attribute (its text in the global heap) is damage that every reader
    names: `info` exits 2, `stewartlab.results.open` raises InputError (never a crash), a
    resume without a journal refuses."""

    def damaged(self, name, old, new):
        """The good file with the first occurrence of `old` replaced by `new`."""
        self.assertIn(old, self.bytes)
        return self.write(name, self.bytes.replace(old, new, 1))

    def assert_named_by_every_reader(self, path, damaged_object):
        """`damaged_object`: the end of the damaged object's path."""
        info = run("info", path)
        self.assertEqual(info.returncode, 2, info.stdout + info.stderr)
        self.assertIn(f"{damaged_object} are damaged", info.stderr)
        opened = open_in_python(path)
        self.assertEqual(opened.returncode, 2, opened.stderr)
        self.assertIn(f"{damaged_object} are damaged", opened.stderr)
        resumed = run("study", PLATE_STUDY, "--out", path, "--trials", "3", "--timeseries", "2",
                      "--resume")
        self.assertEqual(resumed.returncode, 2, resumed.stderr)
        self.assertIn("damaged", resumed.stderr)

    def test_a_flipped_digit_of_the_config_is_named(self):
        self.assert_named_by_every_reader(
            self.damaged("config.h5", b"friction = 1000.0", b"friction = 9000.0"),
            "the attributes of /")

    def test_a_flipped_letter_of_a_unit_is_named(self):
        path = self.damaged("unit.h5", b"rad^2 s", b"kad^2 s")
        self.assert_named_by_every_reader(path, "/itse")

    def test_a_byte_flipped_in_a_text_attribute_never_crashes_a_reader(self):
        rng = random.Random(5)
        offsets = heap_offsets(self.bytes)
        self.assertTrue(offsets, "no global heap found")
        flipped = []
        for k in range(4 if SANITIZED else 10):
            data = bytearray(self.bytes)
            at = rng.choice(offsets)
            data[at] ^= 1 << rng.randrange(8)
            flipped.append((self.write(f"heap{k}.h5", bytes(data)), f"heap byte {at} flipped"))
        for (info, opened), (_, what) in zip(
                in_parallel(lambda f: (run("info", f[0]), open_in_python(f[0])), flipped),
                flipped):
            # Free heap space reads fine: exit 0.
            self.assertIn(info.returncode, (0, 2), f"{what}: {info.stdout}{info.stderr}")
            self.assertEqual(opened.returncode, info.returncode, f"{what}: {opened.stderr}")
            self.assertNotIn("Traceback", opened.stderr, what)

    @unittest.skipIf(SANITIZED, "stewartlab.results.open is Python and h5py, which the "
                     "sanitizers do not instrument")
    def test_the_columns_of_a_signal_flipped_in_the_heap_are_refused_by_open(self):
        # The case: a byte of /timeseries/<c>/friction's `columns` ("leg1" ...), which
        # made stewartlab.results.open crash with a segmentation fault.
        with h5py.File(self.good, "r") as f:
            self.assertEqual(list(f["timeseries/tsmc_prototype/friction"].attrs["columns"]),
                             [f"leg{k}" for k in range(1, 7)])
        paths = []
        for k, at in enumerate(o for o in heap_offsets(self.bytes)
                               if self.bytes[o:o + 4] == b"leg1"):
            for delta in (-16, -8, -4):  # the heap object's length and id before its text
                data = bytearray(self.bytes)
                data[at + delta] ^= 0x40
                paths.append(self.write(f"columns{k}{delta}.h5", bytes(data)))
        self.assertTrue(paths, "no column text found")
        for opened in in_parallel(open_in_python, paths):
            self.assertIn(opened.returncode, (0, 2), opened.stderr)
            self.assertNotIn("Traceback", opened.stderr)


if __name__ == "__main__":
    unittest.main()
