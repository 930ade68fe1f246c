"""Every `#include "stewartlab/..."` of lib/ against the layer table of docs/architecture.md.

The table is the one place the allowed includes are written: its rows are the layers, lowest
first, and each row's "May include" cell names the folders that layer's files may include
(besides its own). The test fails on an include the table does not allow, on a folder of lib/
the table lacks, and on a table that lets a layer include one listed after it (which would
allow a cycle). Run: python3 -m unittest tests/python/test_layering.py (STEWARTLAB_SOURCE_DIR
names the checkout; by default the one this file is in).
"""
import os
import pathlib
import re
import unittest

SOURCE = pathlib.Path(os.environ.get("STEWARTLAB_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
LIB = SOURCE / "lib" / "stewartlab"
BASE = "base"  # the files directly in lib/stewartlab/ (types.hpp, error.hpp)
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]stewartlab/([^">]+)[">]', re.MULTILINE)


def layer_table(text):
    """[(layer, {allowed layers})] in the table's order, from the table whose header has the
    columns "Layer" and "May include"."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        cells = [c.strip().lower() for c in line.strip().strip("|").split("|")]
        if line.lstrip().startswith("|") and "layer" in cells and "may include" in cells:
            layer_col, allowed_col = cells.index("layer"), cells.index("may include")
            rows = []
            for row in lines[i + 2:]:
                if not row.lstrip().startswith("|"):
                    break
                cells = [c.strip() for c in row.strip().strip("|").split("|")]
                names = re.findall(r"`([a-z_]+)/?`", cells[layer_col])
                allowed = set(re.findall(r"`([a-z_]+)/?`", cells[allowed_col]))
                rows.append((names[0], allowed))
            return rows
    raise AssertionError("docs/architecture.md has no table with the columns Layer and May include")


def layer_of(relative):
    """The layer of a path relative to lib/stewartlab (or to the stewartlab/ of an include)."""
    parts = pathlib.PurePosixPath(relative).parts
    return parts[0] if len(parts) > 1 else BASE


def includes(path):
    return INCLUDE.findall(path.read_text(encoding="utf-8"))


def forbidden_includes(table):
    """(file, included header) for every include of lib/ that the table does not allow."""
    allowed = dict(table)
    found = []
    for path in sorted(LIB.rglob("*")):
        if path.suffix not in (".hpp", ".cpp", ".h"):
            continue
        here = layer_of(path.relative_to(LIB))
        for header in includes(path):
            there = layer_of(header)
            if there != here and there not in allowed.get(here, set()):
                found.append((str(path.relative_to(SOURCE)), "stewartlab/" + header))
    return found


class LayerTable(unittest.TestCase):
    def setUp(self):
        self.table = layer_table((SOURCE / "docs" / "architecture.md").read_text(encoding="utf-8"))

    def test_every_folder_of_lib_is_a_layer(self):
        folders = {p.name for p in LIB.iterdir() if p.is_dir()} | {BASE}
        self.assertEqual(folders, {layer for layer, _ in self.table})

    def test_a_layer_includes_only_layers_before_it(self):
        seen = set()
        for layer, allowed in self.table:
            self.assertLessEqual(allowed, seen, f"{layer} may include a layer not before it")
            seen.add(layer)

    def test_every_include_of_lib_is_allowed(self):
        found = forbidden_includes(self.table)
        self.assertEqual(found, [], "includes against docs/architecture.md's layer table:\n" +
                         "\n".join(f"  {f}: {h}" for f, h in found))

    def test_a_forbidden_include_is_caught(self):
        # The checker itself: a table that forbids what lib/ does include reports it.
        narrowed = [(layer, set()) for layer, _ in self.table]
        self.assertTrue(forbidden_includes(narrowed))


if __name__ == "__main__":
    unittest.main()
