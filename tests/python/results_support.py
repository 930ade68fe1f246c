"""Shared pieces of the results-file tests: running the stewartlab command and comparing two
results files dataset for dataset."""
import os
import subprocess
import tempfile
import tomllib
import unittest

import h5py
import numpy as np

CLI = os.environ["STEWARTLAB_CLI"]
SOURCE = os.environ["STEWARTLAB_SOURCE_DIR"]
REPORT = os.path.join(SOURCE, "apps", "report", "stewartlab-report")
PLATE_STUDY = os.path.join(SOURCE, "tests", "data", "plate-study.toml")
# Set by the sanitizer build (tests/CMakeLists.txt). That pass looks for memory errors in the
# C++ paths, which a few repetitions of a randomised loop reach as well as many, and the
# sanitizers do not instrument the Python report: the loops are shorter there and the report is
# not rerun.
SANITIZED = os.environ.get("STEWARTLAB_SANITIZED") == "1"
# Values that differ between two runs of the same study: when and how fast it ran (and the
# attribute checksums, the root's of which covers created_utc).
VOLATILE_DATASETS = ("wall_time",)
VOLATILE_ATTRIBUTES = ("created_utc", "attributes_crc32")


class TempDirTest(unittest.TestCase):
    """A test class with a temporary folder of its own (cls.tmp), removed after its tests;
    subclasses that extend setUpClass call super().setUpClass() first."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @classmethod
    def path(cls, name):
        return os.path.join(cls.tmp.name, name)

    @classmethod
    def write(cls, name, text):
        """Writes `text` into the file `name` of the folder; returns its path."""
        with open(cls.path(name), "w") as f:
            f.write(text)
        return cls.path(name)


def run(*args, timeout=600):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout)


def open_results(path):
    """As every reader of a running or killed study opens it."""
    return h5py.File(path, "r", swmr=True)


def trials_in(path):
    """Whole trials in a results file that may be growing (0 before it exists or while it is
    being created)."""
    try:
        with open_results(path) as f:
            return f["trials/id"].shape[0]
    except (OSError, KeyError):
        return 0


def config_of(path):
    """The resolved configuration a results file keeps (its root attribute config), parsed."""
    with h5py.File(path, "r") as f:
        return tomllib.loads(f.attrs["config"])


def differences(path_a, path_b):
    """Every dataset and attribute that differs between two results files (wall times and the
    creation time aside), as a list of names; [] when they are equal."""
    found = []
    with open_results(path_a) as a, open_results(path_b) as b:
        names_a, names_b = [], []
        a.visit(names_a.append)
        b.visit(names_b.append)
        if names_a != names_b:
            return [f"objects: {sorted(set(names_a) ^ set(names_b))}"]
        for name in [""] + names_a:
            oa, ob = (a[name], b[name]) if name else (a, b)
            keys = sorted(set(oa.attrs) | set(ob.attrs))
            for key in keys:
                if key in VOLATILE_ATTRIBUTES:
                    continue
                va, vb = oa.attrs.get(key), ob.attrs.get(key)
                if not np.array_equal(np.asarray(va), np.asarray(vb)):
                    found.append(f"{name or '/'} attribute {key}")
            if isinstance(oa, h5py.Dataset):
                if name.split("/")[-1] in VOLATILE_DATASETS:
                    if oa.shape != ob.shape:
                        found.append(f"{name} shape")
                    continue
                da, db = oa[()], ob[()]
                same = (da.shape == db.shape and
                        (np.array_equal(da, db, equal_nan=True) if da.dtype.kind == "f"
                         else np.array_equal(da, db)))
                if not same:
                    found.append(name)
    return found


def reseal(obj):
    """After a test's deliberate edit of `obj`'s attributes (an h5py group, dataset or file
    opened r+), their checksum is recomputed as the writer's (attributes_crc32,
    docs/reference/results-format.md); a file from before checksums is left without one."""
    import sys
    sys.path.insert(0, os.path.join(SOURCE, "python"))
    import stewartlab.results as sr
    if sr.ATTRIBUTE_CHECKSUM in obj.attrs:
        obj.attrs[sr.ATTRIBUTE_CHECKSUM] = np.uint64(sr.attribute_checksum(obj))
