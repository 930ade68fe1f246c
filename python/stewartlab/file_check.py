"""Whether a file is a whole stewartlab results file (format version 2,
docs/reference/results-format.md): `open_file` checks its kind and version, `verify` reads
every dataset and checks every object's attribute checksum.

    python3 -P file_check.py --verify F.h5    exit 0 whole, 2 damaged or not a results file

Damage that HDF5 does not catch can crash the process reading it, so stewartlab.results runs
`verify` in a child process before it reads a file. The child runs this file as a script and
imports only h5py and NumPy: it costs each open a Python start-up, not the package's imports.
"""
import ctypes
import os
import sys
import zlib

import h5py
import numpy as np

FORMAT = "stewartlab-results"
FORMAT_VERSION = 2
# Every object's CRC-32 of its other attributes (see attribute_checksum).
ATTRIBUTE_CHECKSUM = "attributes_crc32"


class InputError(Exception):
    """Not a readable stewartlab results file of this format version, or a bad request."""


class DamagedError(Exception):
    """A results file whose layout is inconsistent (missing groups, rows out of step)."""


def as_text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def _hdf5_library():
    """The HDF5 C library h5py uses (already loaded in this process)."""
    with open("/proc/self/maps") as maps:
        for line in maps:
            path = line.split()[-1]
            name = os.path.basename(path)
            if name.startswith("libhdf5") and "_hl" not in name and ".so" in name:
                return ctypes.CDLL(path)
    return None


def _open_swmr(path):
    """Opens as an SWMR reader with few metadata read attempts: HDF5's default (100, each
    waiting twice as long) never ends on a damaged file."""
    fapl = h5py.h5p.create(h5py.h5p.FILE_ACCESS)
    library = _hdf5_library()
    if library is not None:
        library.H5Pset_metadata_read_attempts(ctypes.c_int64(fapl.id), ctypes.c_uint(24))
    fid = h5py.h5f.open(os.fsencode(path), h5py.h5f.ACC_RDONLY | h5py.h5f.ACC_SWMR_READ, fapl)
    return h5py.File(fid)


def open_file(path):
    """The h5py file of a results file of this format version, checked; InputError otherwise."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    if os.path.isdir(path):
        raise InputError(f"{path}: is a directory, not a results file")
    if not os.path.isfile(path):  # opening a FIFO would wait for a writer forever
        raise InputError(f"{path}: is not a regular file (a FIFO, a device or a socket), not a "
                         f"results file")
    try:
        f = h5py.File(path, "r")
    except OSError as err:
        try:  # a running study's file, or one whose writer was killed
            f = _open_swmr(path)
        except OSError:
            if h5py.is_hdf5(path):  # HDF5's signature: a damaged file, not one of another kind
                raise InputError(f"{path}: a damaged HDF5 file: it cannot be opened "
                                 f"({err})") from err
            raise InputError(f"{path}: not a readable HDF5 file ({err})") from err
    try:
        if "format" not in f.attrs:
            raise InputError(f"{path}: not a stewartlab results file (an HDF5 file with no "
                             f"format attribute '{FORMAT}')")
        if as_text(f.attrs["format"]) != FORMAT:
            raise InputError(f"{path}: its format attribute is '{as_text(f.attrs['format'])}', "
                             f"not '{FORMAT}': another program's HDF5 file, or a stewartlab "
                             f"results file whose root attributes are damaged")
        version = int(f.attrs.get("format_version", 0))
        if version != FORMAT_VERSION:
            # Version 1 had no trial ids, per-column units or model geometry: there is nothing
            # to align its rows by, so it is refused rather than guessed at.
            raise InputError(f"{path}: results format version {version}; this reader reads "
                             f"version {FORMAT_VERSION} (run the study again to write one)")
    except BaseException:
        f.close()
        raise
    return f


def attribute_checksum(obj):
    """The CRC-32 of an object's attributes but ATTRIBUTE_CHECKSUM, in the canonical form of
    docs/reference/results-format.md ("Attribute checksums"; lib/stewartlab/results/attribute_checksum.hpp)."""
    canonical = bytearray()
    names = sorted((n for n in obj.attrs if n != ATTRIBUTE_CHECKSUM), key=str.encode)
    for name in names:
        value = np.asarray(obj.attrs[name])
        items = value.reshape(-1).tolist()
        if value.dtype.kind in "OSU":
            kind, elements = b"s", [as_text(v).encode() for v in items]
        elif value.dtype.kind in "iu" and value.dtype.itemsize == 8:
            kind, elements = value.dtype.kind.encode(), [str(int(v)).encode() for v in items]
        elif value.dtype.kind == "f" and value.dtype.itemsize == 8:
            kind = b"f"
            elements = [f"{v:016x}".encode() for v in value.reshape(-1).view(np.uint64).tolist()]
        else:
            raise DamagedError(f"attribute {name} is of a type not in the format")
        canonical += name.encode() + b"\0" + kind + b"\0" + str(len(elements)).encode() + b"\0"
        for element in elements:
            canonical += element + b"\0"
    return zlib.crc32(bytes(canonical))


def verify(path):
    """Reads every dataset and attribute of the file, verifying the datasets' and the
    attributes' checksums (a file written before attribute checksums has none to verify);
    raises on damage."""
    with open_file(path) as f:
        checksummed = ATTRIBUTE_CHECKSUM in f.attrs

        def read(name, obj):
            for key in obj.attrs:
                obj.attrs[key]
            if isinstance(obj, h5py.Dataset):
                obj[()]
            if checksummed:
                stored = obj.attrs.get(ATTRIBUTE_CHECKSUM)
                if stored is None or int(stored) != attribute_checksum(obj):
                    raise DamagedError(f"{path}: the attributes of /{name} are damaged: they do "
                                       f"not match their checksum ({ATTRIBUTE_CHECKSUM})")
        read("", f)
        f.visititems(read)


def _main(argv):
    if len(argv) != 2 or argv[0] != "--verify":
        print("usage: python3 -P file_check.py --verify F.h5   (reads every dataset; exit "
              "0 whole, 2 damaged or not a results file)", file=sys.stderr)
        return 2
    try:
        verify(argv[1])
    except InputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except Exception as err:  # noqa: BLE001 - whatever h5py raises, the file is damaged
        print(f"error: {argv[1]}: damaged ({err})", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
