#include "stewartlab/results/hdf5_support.hpp"

#include <cstring>
#include <stdexcept>
#include <utility>

namespace stewartlab::hdf5 {

Handle::Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
  if (id < 0) throw std::runtime_error("HDF5: " + what + " failed: " + error_detail());
}
Handle::Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
Handle& Handle::operator=(Handle&& other) noexcept {
  std::swap(id_, other.id_);
  std::swap(close_, other.close_);
  return *this;
}
Handle::~Handle() { close(); }

bool Handle::close() {
  const hid_t id = std::exchange(id_, -1);
  return id < 0 || close_(id) >= 0;
}

namespace {

struct Detail {
  std::string innermost;
  std::string system;  // the errno text of a failed system call
};

herr_t collect(unsigned n, const H5E_error2_t* err, void* data) {
  auto& detail = *static_cast<Detail*>(data);
  const std::string desc = err->desc ? err->desc : "";
  if (n == 0) detail.innermost = desc;
  // The sec2 driver's messages read "... errno = 28, error message = 'No space left on
  // device', ...".
  const std::string marker = "error message = '";
  const auto at = desc.find(marker);
  if (detail.system.empty() && at != std::string::npos) {
    const auto start = at + marker.size();
    detail.system = desc.substr(start, desc.find('\'', start) - start);
  }
  return 0;
}

}  // namespace

std::string error_detail() {
  Detail detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &detail);
  if (!detail.system.empty()) return detail.system;
  return detail.innermost.empty() ? "unknown HDF5 error" : detail.innermost;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed: " + error_detail());
}

Handle open_group(hid_t loc, const std::string& name) {
  return Handle(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name);
}

Handle create_group(hid_t loc, const std::string& name) {
  const Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "group properties");
  // Creation order is kept, so that readers list controllers and datasets as written.
  check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "link creation order");
  return Handle(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose,
                "creating group " + name);
}

Handle open_dataset(hid_t loc, const std::string& name) {
  return Handle(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name);
}

namespace {

Handle variable_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "string size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string charset");
  return type;
}

void write_attribute(hid_t obj, const char* name, hid_t type, hid_t space, const void* data) {
  const Handle attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                    std::string("creating attribute ") + name);
  check(H5Awrite(attr.get(), type, data), std::string("writing attribute ") + name);
}

Handle scalar_space() { return Handle(H5Screate(H5S_SCALAR), H5Sclose, "scalar space"); }

Handle vector_space(std::size_t n) {
  const hsize_t dims[1] = {n};
  return Handle(H5Screate_simple(1, dims, nullptr), H5Sclose, "attribute space");
}

Handle open_attribute(hid_t obj, const char* name) {
  if (!has_attribute(obj, name)) throw std::runtime_error(std::string("no attribute ") + name);
  return Handle(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
}

template <class T>
T read_scalar(hid_t obj, const char* name, hid_t memtype) {
  const Handle attr = open_attribute(obj, name);
  const Handle space(H5Aget_space(attr.get()), H5Sclose, "attribute space");
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw std::runtime_error(std::string("attribute ") + name + " is not a single value");
  }
  T value{};
  check(H5Aread(attr.get(), memtype, &value), std::string("reading attribute ") + name);
  return value;
}

}  // namespace

void set_string(hid_t obj, const char* name, const std::string& value) {
  const Handle type = variable_string_type();
  const char* text = value.c_str();
  write_attribute(obj, name, type.get(), scalar_space().get(), &text);
}

void set_strings(hid_t obj, const char* name, const std::vector<std::string>& values) {
  const Handle type = variable_string_type();
  std::vector<const char*> texts;
  for (const auto& v : values) texts.push_back(v.c_str());
  write_attribute(obj, name, type.get(), vector_space(values.size()).get(), texts.data());
}

void set_int64(hid_t obj, const char* name, std::int64_t value) {
  write_attribute(obj, name, H5T_NATIVE_INT64, scalar_space().get(), &value);
}

void set_uint64(hid_t obj, const char* name, std::uint64_t value) {
  write_attribute(obj, name, H5T_NATIVE_UINT64, scalar_space().get(), &value);
}

void set_double(hid_t obj, const char* name, double value) {
  write_attribute(obj, name, H5T_NATIVE_DOUBLE, scalar_space().get(), &value);
}

void set_doubles(hid_t obj, const char* name, const std::vector<double>& values) {
  write_attribute(obj, name, H5T_NATIVE_DOUBLE, vector_space(values.size()).get(), values.data());
}

bool has_attribute(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

std::vector<std::string> get_strings(hid_t obj, const char* name) {
  const Handle attr = open_attribute(obj, name);
  const Handle file_type(H5Aget_type(attr.get()), H5Tclose, "attribute type");
  if (H5Tget_class(file_type.get()) != H5T_STRING) {
    throw std::runtime_error(std::string("attribute ") + name + " is not text");
  }
  const Handle space(H5Aget_space(attr.get()), H5Sclose, "attribute space");
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw std::runtime_error(std::string("attribute ") + name + ": bad extent");
  std::vector<std::string> values;
  if (H5Tis_variable_str(file_type.get()) > 0) {
    const Handle type = variable_string_type();
    std::vector<char*> texts(static_cast<std::size_t>(n), nullptr);
    check(H5Aread(attr.get(), type.get(), texts.data()), std::string("reading attribute ") + name);
    for (char* text : texts) {
      values.emplace_back(text ? text : "");
      H5free_memory(text);
    }
    return values;
  }
  const std::size_t size = H5Tget_size(file_type.get());
  std::vector<char> buffer(size * static_cast<std::size_t>(n) + 1, '\0');
  check(H5Aread(attr.get(), file_type.get(), buffer.data()),
        std::string("reading attribute ") + name);
  for (hssize_t k = 0; k < n; ++k) {
    const char* start = buffer.data() + k * size;
    values.emplace_back(start, strnlen(start, size));
  }
  return values;
}

std::string get_string(hid_t obj, const char* name) {
  const auto values = get_strings(obj, name);
  if (values.size() != 1) {
    throw std::runtime_error(std::string("attribute ") + name + " is not a single text");
  }
  return values.front();
}

std::int64_t get_int64(hid_t obj, const char* name) {
  return read_scalar<std::int64_t>(obj, name, H5T_NATIVE_INT64);
}

std::uint64_t get_uint64(hid_t obj, const char* name) {
  return read_scalar<std::uint64_t>(obj, name, H5T_NATIVE_UINT64);
}

hsize_t rows(hid_t dataset) {
  const Handle space(H5Dget_space(dataset), H5Sclose, "dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 3) throw std::runtime_error("a dataset of unexpected rank");
  hsize_t dims[3] = {0, 0, 0};
  check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), "dataset extent");
  return dims[0];
}

namespace {

herr_t append_dataset_path(hid_t, const char* name, const H5O_info_t* info, void* paths) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(paths)->push_back(name);
  return 0;
}

}  // namespace

herr_t collect_dataset_paths(hid_t loc, std::vector<std::string>& paths) {
  return H5Ovisit(loc, H5_INDEX_NAME, H5_ITER_INC, append_dataset_path, &paths);
}

}  // namespace stewartlab::hdf5
