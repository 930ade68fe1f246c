#include "stewartlab/results/attribute_checksum.hpp"

#include <zlib.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "stewartlab/results/hdf5_support.hpp"

namespace stewartlab {
namespace {

using hdf5::check;
using hdf5::Handle;

herr_t collect_attribute_name(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

std::vector<std::string> attribute_names(hid_t obj) {
  std::vector<std::string> names;
  hsize_t at = 0;
  check(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &at, collect_attribute_name, &names),
        "listing attributes");
  names.erase(std::remove(names.begin(), names.end(), kAttributeChecksumName), names.end());
  std::sort(names.begin(), names.end());  // bytewise, whatever order HDF5's index keeps
  return names;
}

template <class T>
std::vector<T> read_numbers(hid_t attr, hid_t memtype, hssize_t n) {
  std::vector<T> values(static_cast<std::size_t>(n));
  if (n > 0) check(H5Aread(attr, memtype, values.data()), "reading an attribute");
  return values;
}

// One attribute in the canonical form (see the header).
void append_canonical(hid_t obj, const std::string& name, std::string& out) {
  const Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
  const Handle type(H5Aget_type(attr.get()), H5Tclose, "type of attribute " + name);
  const Handle space(H5Aget_space(attr.get()), H5Sclose, "space of attribute " + name);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw std::runtime_error("attribute " + name + ": bad extent");
  std::vector<std::string> elements;
  char kind = 0;
  switch (H5Tget_class(type.get())) {
    case H5T_STRING:
      kind = 's';
      elements = hdf5::get_strings(obj, name.c_str());
      break;
    case H5T_INTEGER:
      if (H5Tget_size(type.get()) != 8) throw std::runtime_error("attribute " + name + ": size");
      if (H5Tget_sign(type.get()) == H5T_SGN_NONE) {
        kind = 'u';
        for (auto v : read_numbers<std::uint64_t>(attr.get(), H5T_NATIVE_UINT64, n))
          elements.push_back(std::to_string(v));
      } else {
        kind = 'i';
        for (auto v : read_numbers<std::int64_t>(attr.get(), H5T_NATIVE_INT64, n))
          elements.push_back(std::to_string(v));
      }
      break;
    case H5T_FLOAT:
      kind = 'f';
      for (double v : read_numbers<double>(attr.get(), H5T_NATIVE_DOUBLE, n)) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016" PRIx64, bits);
        elements.push_back(hex);
      }
      break;
    default:
      throw std::runtime_error("attribute " + name + " is of a type not in the format");
  }
  out += name;
  out += '\0';
  out += kind;
  out += '\0';
  out += std::to_string(elements.size());
  out += '\0';
  for (const auto& e : elements) {
    out += e;
    out += '\0';
  }
}

herr_t collect_object(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_GROUP || info->type == H5O_TYPE_DATASET) {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
  }
  return 0;
}

// The root (".") and every group and dataset below it.
std::vector<std::string> object_paths(hid_t file) {
  std::vector<std::string> paths;
  check(H5Ovisit(file, H5_INDEX_NAME, H5_ITER_INC, collect_object, &paths), "listing objects");
  return paths;
}

Handle open_object(hid_t file, const std::string& path) {
  return Handle(H5Oopen(file, path.c_str(), H5P_DEFAULT), H5Oclose, "opening " + path);
}

std::string shown(const std::string& path) { return path == "." ? "/" : "/" + path; }

}  // namespace

std::uint32_t attribute_checksum(hid_t obj) {
  std::string canonical;
  for (const std::string& name : attribute_names(obj)) append_canonical(obj, name, canonical);
  return static_cast<std::uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(canonical.data()),
            static_cast<uInt>(canonical.size())));
}

void write_attribute_checksums(hid_t file) {
  for (const std::string& path : object_paths(file)) {
    const Handle obj = open_object(file, path);
    hdf5::set_uint64(obj.get(), kAttributeChecksumName, attribute_checksum(obj.get()));
  }
}

bool verify_attribute_checksums(hid_t file) {
  if (!hdf5::has_attribute(file, kAttributeChecksumName)) return false;
  for (const std::string& path : object_paths(file)) {
    try {
      const Handle obj = open_object(file, path);
      if (!hdf5::has_attribute(obj.get(), kAttributeChecksumName)) {
        throw std::runtime_error("no attribute checksum (" + std::string(kAttributeChecksumName) +
                                 ")");
      }
      if (hdf5::get_uint64(obj.get(), kAttributeChecksumName) != attribute_checksum(obj.get())) {
        throw std::runtime_error("they do not match their checksum (" +
                                 std::string(kAttributeChecksumName) + ")");
      }
    } catch (const std::exception& err) {
      throw std::runtime_error("the attributes of " + shown(path) + " are damaged: " + err.what());
    }
  }
  return true;
}

}  // namespace stewartlab
