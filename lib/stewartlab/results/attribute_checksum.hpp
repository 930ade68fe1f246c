#pragma once
// CRC-32 checksums of a results file's attributes (docs/reference/results-format.md, "Attribute
// checksums"). HDF5 checksums datasets (Fletcher-32) and object headers, but not the heaps that
// hold variable-length texts and a group's many attributes: a flipped bit there changes a
// recorded value (plant.friction 1000 into 9000, a unit, a seed) silently. Every object of a
// file (the root, its groups and datasets) carries `attributes_crc32`, the CRC-32 of its other
// attributes in a canonical text form that the Python reader computes the same way.
#include <hdf5.h>

#include <cstdint>
#include <string>

namespace stewartlab {

constexpr const char* kAttributeChecksumName = "attributes_crc32";

// The CRC-32 of every attribute of `obj` but `attributes_crc32`, by name (bytewise order):
// each as name NUL kind NUL count NUL then its elements, each followed by NUL (kind "s": UTF-8
// text; "i", "u": signed, unsigned 64-bit decimal; "f": the 16 lower-case hex digits of the
// IEEE double's bits). Throws std::runtime_error on an attribute of another type.
std::uint32_t attribute_checksum(hid_t obj);

// Writes `attributes_crc32` on the root and on every group and dataset below it (the layout's
// attributes are all written).
void write_attribute_checksums(hid_t file);

// Throws std::runtime_error naming the first object whose attributes do not match their
// checksum (or that lacks one). A file whose root has no checksum was written before they
// existed: returns false without checking (true: checked).
bool verify_attribute_checksums(hid_t file);

}  // namespace stewartlab
