#pragma once
// Small RAII and attribute helpers over HDF5's C API, shared by the results writer and reader.
// Every failure is an exception whose message carries HDF5's innermost reason (for a failed
// write, the operating system's errno text, e.g. "No space left on device").
#include <hdf5.h>

#include <string>
#include <vector>

namespace stewartlab::hdf5 {

// An HDF5 identifier closed when it goes out of scope.
class Handle {
 public:
  Handle() = default;
  // Throws (naming `what`) when `id` is negative.
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what);
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t get() const { return id_; }
  // Closes now; returns false (and keeps quiet) when HDF5 reports a failure.
  bool close();
  // Forgets the identifier without closing it (HDF5 keeps it open).
  void abandon() { id_ = -1; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Why the last HDF5 call failed: the innermost message of its error stack, with the system's
// errno text when the failure came from the operating system.
std::string error_detail();

// Throws std::runtime_error("HDF5: <what> failed: <detail>") when status < 0.
void check(herr_t status, const std::string& what);

Handle open_group(hid_t loc, const std::string& name);
Handle create_group(hid_t loc, const std::string& name);
Handle open_dataset(hid_t loc, const std::string& name);

// Attributes, written before the file turns single-writer/multiple-reader (SWMR).
void set_string(hid_t obj, const char* name, const std::string& value);
void set_strings(hid_t obj, const char* name, const std::vector<std::string>& values);
void set_int64(hid_t obj, const char* name, std::int64_t value);
void set_uint64(hid_t obj, const char* name, std::uint64_t value);
void set_double(hid_t obj, const char* name, double value);  // a scalar
// A 1-D array, also of one value: a list in the configuration stays a list.
void set_doubles(hid_t obj, const char* name, const std::vector<double>& values);

bool has_attribute(hid_t obj, const char* name);
// Throw when the attribute is missing or of another kind.
std::string get_string(hid_t obj, const char* name);
std::vector<std::string> get_strings(hid_t obj, const char* name);
std::int64_t get_int64(hid_t obj, const char* name);
std::uint64_t get_uint64(hid_t obj, const char* name);

// The first dimension of a dataset (its rows).
hsize_t rows(hid_t dataset);

// Appends the path of every dataset under `loc` (name order, relative to `loc`) to `paths`;
// returns H5Ovisit's status, negative when the walk failed (error_detail() says why).
herr_t collect_dataset_paths(hid_t loc, std::vector<std::string>& paths);

}  // namespace stewartlab::hdf5
