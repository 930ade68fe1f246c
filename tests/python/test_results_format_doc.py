"""docs/reference/results-format.md against what the writer creates: every dataset it lists exists
with that shape, type and units, every dataset the writer creates is listed, and so are the root
attributes, and the attribute checksums the doc defines."""
import os
import re
import struct
import tempfile
import unittest
import zlib

import h5py
import numpy as np

from results_support import PLATE_STUDY, SOURCE, config_of, run

DOC = os.path.join(SOURCE, "docs", "reference", "results-format.md")


def table_rows(text):
    """Rows of the markdown tables whose first cell is a `code` name: the cells, split on
    unescaped '|'."""
    rows = []
    for line in text.splitlines():
        if line.startswith("| `"):
            cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]
            rows.append([cells[0].strip("`")] + cells[1:])
    return rows


def shape_of(ds, name):
    dims = []
    for k, d in enumerate(ds.shape):
        if k == 0 and ds.maxshape[0] is None:
            dims.append("kept" if name.startswith("/timeseries") else "trials")
        elif k == 1 and name.startswith("/timeseries") and len(ds.shape) > 1:
            dims.append("samples")
        elif k == 1 and "/requirement_" in name:
            dims.append("requirements")
        else:
            dims.append(str(d))
    return "(" + ", ".join(dims) + ")"


def type_of(ds):
    if h5py.check_enum_dtype(ds.dtype):
        return "enum int8"
    if ds.dtype.kind == "S":
        return f"string[{ds.dtype.itemsize}]"
    return str(ds.dtype)


def units_of(ds):
    units = ds.attrs["units"]
    if isinstance(units, str):
        return units
    units = list(dict.fromkeys(units))
    return ", ".join(units)


def canonical_crc32(obj):
    """The CRC-32 of an object's attributes as the doc's "Attribute checksums" defines it,
    written here from the doc alone."""
    out = b""
    for name in sorted((n for n in obj.attrs if n != "attributes_crc32"), key=str.encode):
        values = np.atleast_1d(np.asarray(obj.attrs[name]))
        if values.dtype.kind in "OU":
            kind, items = "s", [v.encode() if isinstance(v, str) else bytes(v) for v in values]
        elif values.dtype == np.float64:
            kind, items = "f", [struct.pack(">d", v).hex().encode() for v in values]
        else:
            kind, items = values.dtype.kind, [str(v).encode() for v in values.tolist()]
        out += b"\0".join([name.encode(), kind.encode(), str(len(items)).encode()]) + b"\0"
        out += b"".join(item + b"\0" for item in items)
    return zlib.crc32(out)


class FormatDocTest(unittest.TestCase):
    def test_doc_lists_what_the_writer_creates(self):
        with open(DOC, encoding="utf-8") as stream:
            rows = table_rows(stream.read())
        datasets = {r[0]: r[1:] for r in rows if r[0].startswith("/")}
        attributes = {r[0] for r in rows if not r[0].startswith("/")}
        with tempfile.TemporaryDirectory() as tmp:
            # With a requirement, whose datasets only such a study writes.
            study = os.path.join(tmp, "doc.toml")
            with open(study, "w") as stream:
                stream.write(f'extends = "{PLATE_STUDY}"\nname = "doc"\n'
                             '[requirements.tracking]\nsignal = "e"\nbelow = 1e-3\n')
            out = os.path.join(tmp, "doc.h5")
            done = run("study", study, "--out", out, "--trials", "2")
            self.assertEqual(done.returncode, 0, done.stderr)
            with h5py.File(out, "r") as f:
                controllers = list(f.attrs["controllers"])
                written = {}

                def visit(name, obj):
                    if isinstance(obj, h5py.Dataset):
                        written["/" + name] = obj
                f.visititems(visit)
                documented = set()
                for path in datasets:
                    if "<c>" in path:
                        documented |= {path.replace("<c>", c) for c in controllers}
                    else:
                        documented.add(path)
                self.assertEqual(sorted(documented - set(written)), [], "documented, not written")
                self.assertEqual(sorted(set(written) - documented), [], "written, not documented")
                for path, (shape, dtype, units, meaning) in datasets.items():
                    ds = written[path.replace("<c>", controllers[0])]
                    self.assertEqual(shape_of(ds, path), shape, path)
                    self.assertEqual(type_of(ds), dtype, path)
                    if "/requirement_" in path:  # a column's units are its requirement's
                        self.assertLessEqual(set(units_of(ds).split(", ")),
                                             set(units.split(", ")), path)
                    else:
                        self.assertEqual(units_of(ds), units, path)
                    self.assertTrue(meaning, path)
                for name in written.values():
                    self.assertTrue(name.fletcher32, name.name)
                objects = [f]
                f.visititems(lambda name, obj: objects.append(obj))
                for obj in objects:
                    self.assertEqual(int(obj.attrs["attributes_crc32"]), canonical_crc32(obj),
                                     obj.name)
                written_attributes = set(f.attrs)
            # A shard's file (study --shard I/N) adds the attributes that say which shard.
            shard = os.path.join(tmp, "shard.h5")
            done = run("study", PLATE_STUDY, "--out", shard, "--trials", "2", "--shard", "2/2")
            self.assertEqual(done.returncode, 0, done.stderr)
            with h5py.File(shard, "r") as f:
                shard_attributes = set(f.attrs) - written_attributes
                self.assertEqual(shard_attributes, {"shard_index", "shard_count"})
                written_attributes |= shard_attributes
            self.assertEqual(written_attributes - attributes, set(), "root attributes not documented")
            self.assertEqual(attributes - written_attributes, set(), "documented, not written")

    def test_doc_lists_the_search_table(self):
        with open(DOC, encoding="utf-8") as stream:
            text = stream.read()
        sentence = text[text.index("a table `[search]`:"):text.index("so that `study --resume`")]
        documented = set(re.findall(r"`([a-z_]+)`", sentence))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "search.h5")
            done = run("search", os.path.join(SOURCE, "studies", "robustness.toml"), "--law",
                       "tsmc_prototype", "--objective", "itse", "--budget", "3", "--plant",
                       "task_space", "--set", "run.duration=0.05", "--noise-seeds", "0",
                       "--verify", "task_space", "--out", out, "--quiet")
            self.assertEqual(done.returncode, 0, done.stderr)
            record = config_of(out)["search"]
            with h5py.File(out, "r") as f:
                trials = f["trials/id"].shape[0]
        self.assertEqual(set(record), documented)
        self.assertEqual(record["objective_kind"], "metric")
        self.assertEqual(sum(record["batches"]), trials)


if __name__ == "__main__":
    unittest.main()
