#!/usr/bin/python3
"""compare-results.py A.h5 B.h5: whether two results files hold the same numbers.

Every group, dataset and attribute of the two files must match exactly (NaN equal to NaN),
except what differs between any two runs: the root attribute created_utc, the attribute
checksums attributes_crc32 (the root's covers created_utc; files from before them have none)
and datasets named wall_time. For checking that a change to the code left a study's results alone. Prints each
difference; exit 0 if there is none, 1 otherwise, 2 on bad arguments.
"""
import sys

import h5py
import numpy as np

IGNORED_ATTRIBUTES = {"created_utc", "attributes_crc32"}


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    return np.array_equal(a, b, equal_nan=a.dtype.kind in "fc")


def objects(f):
    found = {"/": f}

    def add(name, obj):
        found[name] = obj  # returns None: visititems stops at the first other value

    f.visititems(add)
    return found


def differences(path_a, path_b, counted):
    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        a, b = objects(fa), objects(fb)
        counted.append(len(set(a) & set(b)))
        for name in sorted(set(a) ^ set(b)):
            yield f"{name}: only in {path_a if name in a else path_b}"
        for name in sorted(set(a) & set(b)):
            x, y = a[name], b[name]
            for key in sorted(set(x.attrs) | set(y.attrs)):
                if key in IGNORED_ATTRIBUTES:
                    continue
                if key not in x.attrs or key not in y.attrs:
                    yield f"{name}: attribute {key} in one file only"
                elif not same(x.attrs[key], y.attrs[key]):
                    yield f"{name}: attribute {key} differs"
            if isinstance(x, h5py.Dataset) and name.rsplit("/", 1)[-1] != "wall_time":
                if not isinstance(y, h5py.Dataset) or not same(x[()], y[()]):
                    yield f"{name}: values differ"


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    counted = []
    found = list(differences(argv[1], argv[2], counted))
    for line in found:
        print(line)
    print(f"{counted[0]} groups and datasets compared, {len(found)} differences "
          "(created_utc, attributes_crc32 and wall_time ignored)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
