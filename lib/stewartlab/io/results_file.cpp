#include "stewartlab/io/results_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "stewartlab/error.hpp"
#include "stewartlab/io/config_diff.hpp"

namespace stewartlab {
namespace {

// An HDF5 identifier closed when it goes out of scope.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
  }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(close_, other.close_);
    return *this;
  }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

Handle open_group(hid_t loc, const std::string& name) {
  return Handle(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name);
}

Handle create_group(hid_t loc, const std::string& name) {
  return Handle(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                "creating group " + name);
}

bool exists(hid_t loc, const std::string& name) {
  return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

Handle utf8_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "string size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string charset");
  return type;
}

void set_attribute(hid_t obj, const char* name, hid_t type, hid_t space, const void* data) {
  if (H5Aexists(obj, name) > 0) check(H5Adelete(obj, name), std::string("replacing ") + name);
  Handle attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("attribute ") + name);
  check(H5Awrite(attr.get(), type, data), std::string("writing attribute ") + name);
}

void set_string(hid_t obj, const char* name, const std::string& value) {
  const Handle type = utf8_string_type();
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  const char* text = value.c_str();
  set_attribute(obj, name, type.get(), space.get(), &text);
}

template <class T>
void set_scalar(hid_t obj, const char* name, hid_t type, T value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  set_attribute(obj, name, type, space.get(), &value);
}

std::string get_string(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return "";
  const Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
  const Handle type = utf8_string_type();
  char* text = nullptr;
  check(H5Aread(attr.get(), type.get(), &text), std::string("reading attribute ") + name);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

constexpr const char* kTaskColumns = "X,Y,Z,alpha,beta,gamma";
constexpr const char* kLegColumns = "leg1,leg2,leg3,leg4,leg5,leg6";
constexpr const char* kTaskUnits = "m (X,Y,Z), rad (alpha,beta,gamma)";

void describe(hid_t obj, const char* units, const char* description, const char* columns) {
  set_string(obj, "units", units);
  set_string(obj, "description", description);
  if (columns) set_string(obj, "columns", columns);
}

// An extendible, chunked, compressed dataset of rows (cols == 0: a 1-D dataset).
void create_rows(hid_t group, const char* name, hid_t type, int cols, const char* units,
                 const char* description, const char* columns = nullptr) {
  const int rank = cols > 0 ? 2 : 1;
  const hsize_t dims[2] = {0, static_cast<hsize_t>(cols)};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(cols)};
  const hsize_t chunk[2] = {256, static_cast<hsize_t>(std::max(cols, 1))};
  const Handle space(H5Screate_simple(rank, dims, maxdims), H5Sclose, "row space");
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset properties");
  check(H5Pset_chunk(dcpl.get(), rank, chunk), "chunking");
  if (!H5Tis_variable_str(type)) check(H5Pset_deflate(dcpl.get(), 4), "compression");
  const Handle ds(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                  H5Dclose, std::string("creating dataset ") + name);
  describe(ds.get(), units, description, columns);
}

hsize_t row_count(hid_t group, const char* name) {
  const Handle ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("dataset ") + name);
  const Handle space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return dims[0];
}

void set_row_count(hid_t group, const char* name, hsize_t rows) {
  const Handle ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("dataset ") + name);
  const Handle space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  dims[0] = rows;
  check(H5Dset_extent(ds.get(), dims), std::string("resizing ") + name);
}

// Appends one row (cols values, or one value when cols == 0).
void append_row(hid_t group, const char* name, hid_t memtype, const void* data, int cols) {
  const Handle ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("dataset ") + name);
  hsize_t dims[2] = {0, static_cast<hsize_t>(cols)};
  {
    const Handle space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  }
  const int rank = cols > 0 ? 2 : 1;
  const hsize_t row = dims[0];
  dims[0] = row + 1;
  check(H5Dset_extent(ds.get(), dims), std::string("extending ") + name);
  const Handle file_space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
  const hsize_t start[2] = {row, 0};
  const hsize_t count[2] = {1, static_cast<hsize_t>(cols)};
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
        "row selection");
  const Handle mem_space(H5Screate_simple(rank, count, nullptr), H5Sclose, "row space");
  check(H5Dwrite(ds.get(), memtype, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
        std::string("writing ") + name);
}

// A whole n x cols matrix (cols == 0: a vector of n), chunked, compressed and extendible.
void write_matrix(hid_t group, const char* name, const double* data, hsize_t n, int cols,
                  const char* units, const char* description, const char* columns) {
  const int rank = cols > 0 ? 2 : 1;
  const hsize_t dims[2] = {n, static_cast<hsize_t>(cols)};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(cols)};
  const hsize_t chunk[2] = {std::max<hsize_t>(1, std::min<hsize_t>(n, 1024)),
                            static_cast<hsize_t>(std::max(cols, 1))};
  const Handle space(H5Screate_simple(rank, dims, maxdims), H5Sclose, "matrix space");
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset properties");
  check(H5Pset_chunk(dcpl.get(), rank, chunk), "chunking");
  check(H5Pset_deflate(dcpl.get(), 4), "compression");
  const Handle ds(
      H5Dcreate2(group, name, H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
      H5Dclose, std::string("creating dataset ") + name);
  if (n > 0) {
    check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          std::string("writing ") + name);
  }
  describe(ds.get(), units, description, columns);
}

const double* flat(const std::vector<Vec6>& rows) {
  return rows.empty() ? nullptr : rows.front().data();
}

// The numeric per-run datasets of /runs/<controller>/: one row per trial, cols values (0: one),
// and where each row's values come from.
struct RunDataset {
  const char* name;
  int cols;
  const char* units;
  const char* description;
  const char* columns;
  const double* (*value)(const TrialResult&, const TheoryBounds&);
};

#define METRIC(field) [](const TrialResult& r, const TheoryBounds&) { return &r.metrics.field[0]; }
#define METRIC_SCALAR(field) \
  [](const TrialResult& r, const TheoryBounds&) { return &r.metrics.field; }
#define BOUND(field) [](const TrialResult&, const TheoryBounds& b) { return &b.field[0]; }
#define BOUND_SCALAR(field) [](const TrialResult&, const TheoryBounds& b) { return &b.field; }

const RunDataset kRunDatasets[] = {
    {"itse", 6, "m^2 s (X,Y,Z), rad^2 s (alpha,beta,gamma)",
     "integral of t e(t)^2 over the run, true error, trapezoid on the control grid", kTaskColumns,
     METRIC(itse)},
    {"iae", 6, "m s (X,Y,Z), rad s (alpha,beta,gamma)", "integral of |e(t)|", kTaskColumns,
     METRIC(iae)},
    {"rms_error", 6, kTaskUnits, "root mean square of e(t)", kTaskColumns, METRIC(rms_error)},
    {"max_abs_error_final", 6, kTaskUnits, "max |e| over the final window (the last second)",
     kTaskColumns, METRIC(max_abs_error_final)},
    {"settling_time", 6, "s", "from then on |e_i| stays within the settling band (NaN: never)",
     kTaskColumns, METRIC(settling_time)},
    {"recovery_time", 6, "s",
     "after the disturbance starts, until |e_i| is back in the settling band for good (NaN: "
     "never, or no disturbance)",
     kTaskColumns, METRIC(recovery_time)},
    {"rms_force", 6, "N", "root mean square actuator force", kLegColumns, METRIC(rms_force)},
    {"peak_force", 6, "N", "max |actuator force|", kLegColumns, METRIC(peak_force)},
    {"chattering", 6, "N", "total variation of the actuator force, sum |f_k - f_k-1|", kLegColumns,
     METRIC(chattering)},
    {"e_bound_final", 6, kTaskUnits, "measured max |e'_i| over the final window (Theorem 1)",
     kTaskColumns, METRIC(e_bound_final)},
    {"e_dot_bound_final", 6, "m/s (X,Y,Z), rad/s (alpha,beta,gamma)",
     "measured max |e_dot'_i| over the final window (Theorem 1)", kTaskColumns,
     METRIC(e_dot_bound_final)},
    {"theory_e_bound", 6, kTaskUnits, "paper's bound on |e_i|: eq. (30), or (34) for [10]",
     kTaskColumns, BOUND(e_bound)},
    {"wall_time", 0, "s", "wall-clock time of the run", nullptr,
     [](const TrialResult& r, const TheoryBounds&) { return &r.wall_time; }},
    {"duration", 0, "s", "simulated time reached (less than planned if the run ended early)",
     nullptr, METRIC_SCALAR(duration)},
    {"s_initial", 0, "m/s, rad/s", "||s(0)||", nullptr, METRIC_SCALAR(s_initial)},
    {"s_bound_final", 0, "m/s, rad/s", "measured max ||s|| over the final window", nullptr,
     METRIC_SCALAR(s_bound_final)},
    {"theory_delta", 0, "m/s, rad/s", "paper's bound Delta on ||s||: eq. (27), or (33) for [10]",
     nullptr, BOUND_SCALAR(delta)},
    {"theory_e_dot_bound", 0, "m/s, rad/s", "paper's bound 2 Delta on |e_dot_i|: eq. (31)", nullptr,
     BOUND_SCALAR(e_dot_bound)},
    {"theory_t1", 0, "s", "paper's settling-time estimate t1: eq. (26), or (32) for [10]", nullptr,
     BOUND_SCALAR(t1)},
};

#undef METRIC
#undef METRIC_SCALAR
#undef BOUND
#undef BOUND_SCALAR

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

constexpr const char* kParamNames[] = {"friction_coeff", "payload_mass", "noise_std_scale",
                                       "leg_mass_scale"};
constexpr const char* kParamUnits[] = {"N", "kg", "1", "1"};
constexpr const char* kParamDescriptions[] = {
    "Coulomb friction a_f of every actuator", "payload mass fixed to the plate",
    "multiplier of the velocity noise's standard deviation",
    "multiplier of every leg part's mass and inertia"};

double param_value(const TrialParams& p, int k) {
  switch (k) {
    case 0:
      return p.friction_coeff;
    case 1:
      return p.payload_mass;
    case 2:
      return p.noise_std_scale;
    default:
      return p.leg_mass_scale;
  }
}

}  // namespace

namespace {

// The names of the links in a group, in HDF5's name order.
std::vector<std::string> link_names(hid_t group) {
  H5G_info_t info;
  check(H5Gget_info(group, &info), "listing a group");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(size), '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1,
                       H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

template <class T>
std::vector<T> read_all(hid_t group, const char* name, hid_t memtype, std::size_t per_row) {
  const Handle ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, std::string("dataset ") + name);
  std::vector<T> values(row_count(group, name) * per_row);
  if (!values.empty()) {
    check(H5Dread(ds.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          std::string("reading ") + name);
  }
  return values;
}

template <class T>
T get_scalar(hid_t obj, const char* name, hid_t memtype) {
  T value{};
  if (H5Aexists(obj, name) <= 0) return value;
  const Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
  check(H5Aread(attr.get(), memtype, &value), std::string("reading attribute ") + name);
  return value;
}

}  // namespace

ResultsSummary read_results_summary(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such file");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path + ": not a readable HDF5 file");
  const Handle file(id, H5Fclose, "opening " + path);
  if (get_string(id, "format") != "stewartlab-results") {
    throw InputError(path +
                     ": not a stewartlab results file (no format attribute "
                     "'stewartlab-results')");
  }
  ResultsSummary s;
  s.study = get_string(id, "study");
  s.stewartlab_version = get_string(id, "stewartlab_version");
  s.git_revision = get_string(id, "git_revision");
  s.created_utc = get_string(id, "created_utc");
  s.format_version = get_scalar<int>(id, "format_version", H5T_NATIVE_INT);
  s.seed = get_scalar<std::uint64_t>(id, "seed", H5T_NATIVE_UINT64);
  s.trials_planned = get_scalar<std::int64_t>(id, "trials_planned", H5T_NATIVE_INT64);
  s.complete = get_scalar<int>(id, "complete", H5T_NATIVE_INT) == 1;
  const Handle trials = open_group(id, "trials");
  s.trial_ids = read_all<std::int64_t>(trials.get(), "id", H5T_NATIVE_INT64, 1);
  const Handle timeseries = open_group(id, "timeseries");
  for (const std::string& name : link_names(timeseries.get())) {
    s.timeseries_trials.push_back(std::stoll(name.substr(name.find('_') + 1)));
  }
  std::sort(s.timeseries_trials.begin(), s.timeseries_trials.end());
  const Handle runs = open_group(id, "runs");
  for (const std::string& name : link_names(runs.get())) {
    const Handle g = open_group(runs.get(), name);
    ResultsSummary::Controller c;
    c.name = name;
    c.status = read_all<std::int8_t>(g.get(), "status", H5T_NATIVE_INT8, 1);
    const auto itse = read_all<double>(g.get(), "itse", H5T_NATIVE_DOUBLE, 6);
    for (std::size_t k = 0; k + 6 <= itse.size(); k += 6) c.itse.emplace_back(&itse[k]);
    c.wall_time = read_all<double>(g.get(), "wall_time", H5T_NATIVE_DOUBLE, 1);
    s.controllers.push_back(std::move(c));
  }
  return s;
}

struct ResultsFile::Impl {
  Handle file;
  std::string path;
  std::vector<std::string> controllers;
};

ResultsFile::ResultsFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultsFile::ResultsFile(ResultsFile&&) noexcept = default;
ResultsFile& ResultsFile::operator=(ResultsFile&&) noexcept = default;
ResultsFile::~ResultsFile() = default;

ResultsFile ResultsFile::create(const std::string& path, const ResultsHeader& header,
                                bool overwrite) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as exceptions
  if (std::filesystem::exists(path) && !overwrite) {
    throw InputError(path +
                     " exists: pass --overwrite to replace it or --resume to add the "
                     "missing trials");
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->controllers = header.controllers;
  impl->file = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                      "creating " + path);
  const hid_t root = impl->file.get();
  set_string(root, "format", "stewartlab-results");
  set_scalar(root, "format_version", H5T_NATIVE_INT, kResultsFormatVersion);
  set_string(root, "stewartlab_version", STEWARTLAB_VERSION);
  set_string(root, "git_revision", STEWARTLAB_GIT_REVISION);
  set_string(root, "study", header.study);
  set_string(root, "config", header.config);
  set_scalar(root, "seed", H5T_NATIVE_UINT64, header.seed);
  set_scalar(root, "trials_planned", H5T_NATIVE_INT64, header.trials);
  set_string(root, "created_utc", utc_now());
  set_scalar(root, "complete", H5T_NATIVE_INT, 0);

  const Handle trials = create_group(root, "trials");
  create_rows(trials.get(), "id", H5T_NATIVE_INT64, 0, "1", "trial number");
  create_rows(trials.get(), "seed", H5T_NATIVE_UINT64, 0, "1",
              "the trial's seed (its draws and its velocity noise)");
  const Handle params = create_group(trials.get(), "params");
  for (int k = 0; k < 4; ++k) {
    create_rows(params.get(), kParamNames[k], H5T_NATIVE_DOUBLE, 0, kParamUnits[k],
                kParamDescriptions[k]);
  }
  const Handle runs = create_group(root, "runs");
  const Handle text = utf8_string_type();
  for (const std::string& name : header.controllers) {
    const Handle group = create_group(runs.get(), name);
    create_rows(group.get(), "status", H5T_NATIVE_INT8, 0, "1", "how the run ended");
    set_string(group.get(), "status_mapping", run_status_mapping());
    create_rows(group.get(), "message", text.get(), 0, "1", "why the run ended early, if it did");
    for (const auto& d : kRunDatasets) {
      create_rows(group.get(), d.name, H5T_NATIVE_DOUBLE, d.cols, d.units, d.description,
                  d.columns);
    }
  }
  create_group(root, "timeseries");
  check(H5Fflush(root, H5F_SCOPE_GLOBAL), "flush");
  return ResultsFile(std::move(impl));
}

ResultsFile ResultsFile::resume(const std::string& path, const ResultsHeader& header) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::exists(path)) {
    throw InputError(path + " does not exist: nothing to resume (drop --resume to start it)");
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->controllers = header.controllers;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) throw InputError(path + ": not a readable HDF5 file");
  impl->file = Handle(file, H5Fclose, "opening " + path);
  if (get_string(file, "format") != "stewartlab-results") {
    throw InputError(path + ": not a stewartlab results file");
  }
  const std::string stored_config = get_string(file, "config");
  if (stored_config != header.config) {
    const auto held = static_cast<std::int64_t>(row_count(open_group(file, "trials").get(), "id"));
    throw InputError(resume_refusal(path, stored_config, header.config, held));
  }
  const Handle trials = open_group(file, "trials");
  const Handle params = open_group(trials.get(), "params");
  const Handle runs = open_group(file, "runs");
  // Whole trials only: cut every row dataset to the shortest (a kill between the trial's row
  // and its runs' rows leaves them unequal).
  std::vector<Handle> groups;
  std::vector<std::pair<hid_t, const char*>> row_datasets = {{trials.get(), "id"},
                                                             {trials.get(), "seed"}};
  for (const char* name : kParamNames) row_datasets.emplace_back(params.get(), name);
  for (const std::string& c : header.controllers) {
    if (!exists(runs.get(), c)) throw InputError(path + ": has no runs of controller " + c);
    const hid_t group = groups.emplace_back(open_group(runs.get(), c)).get();
    row_datasets.emplace_back(group, "status");
    row_datasets.emplace_back(group, "message");
    for (const auto& d : kRunDatasets) row_datasets.emplace_back(group, d.name);
  }
  hsize_t rows = row_count(trials.get(), "id");
  for (const auto& [group, name] : row_datasets) rows = std::min(rows, row_count(group, name));
  for (const auto& [group, name] : row_datasets) set_row_count(group, name, rows);
  ResultsFile results(std::move(impl));
  // Signals of trials whose rows were dropped are dropped too.
  const auto kept = results.trial_ids();
  const Handle timeseries = open_group(file, "timeseries");
  for (std::int64_t id = 0; id < header.trials; ++id) {
    const std::string name = "trial_" + std::to_string(id);
    if (exists(timeseries.get(), name) && std::find(kept.begin(), kept.end(), id) == kept.end()) {
      check(H5Ldelete(timeseries.get(), name.c_str(), H5P_DEFAULT), "dropping " + name);
    }
  }
  set_scalar(file, "complete", H5T_NATIVE_INT, 0);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush");
  return results;
}

std::vector<std::int64_t> ResultsFile::trial_ids() const {
  const Handle trials = open_group(impl_->file.get(), "trials");
  const Handle ds(H5Dopen2(trials.get(), "id", H5P_DEFAULT), H5Dclose, "dataset id");
  std::vector<std::int64_t> ids(row_count(trials.get(), "id"));
  if (!ids.empty()) {
    check(H5Dread(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data()),
          "reading trial ids");
  }
  return ids;
}

void ResultsFile::append(const TrialRecord& record) {
  const hid_t file = impl_->file.get();
  const Handle trials = open_group(file, "trials");
  const Handle runs = open_group(file, "runs");
  // Runs first, the trial's own row last: a kill in between leaves the trial out entirely.
  for (std::size_t c = 0; c < impl_->controllers.size(); ++c) {
    const Handle group = open_group(runs.get(), impl_->controllers[c]);
    const TrialResult& r = *record.runs[c].result;
    const TheoryBounds& b = record.runs[c].bounds;
    const auto status = static_cast<std::int8_t>(r.status);
    append_row(group.get(), "status", H5T_NATIVE_INT8, &status, 0);
    const Handle text = utf8_string_type();
    const char* message = r.message.c_str();
    append_row(group.get(), "message", text.get(), &message, 0);
    for (const auto& d : kRunDatasets) {
      append_row(group.get(), d.name, H5T_NATIVE_DOUBLE, d.value(r, b), d.cols);
    }
  }
  if (record.keep_timeseries) {
    const Handle timeseries = open_group(file, "timeseries");
    const std::string trial_name = "trial_" + std::to_string(record.id);
    if (exists(timeseries.get(), trial_name)) {
      check(H5Ldelete(timeseries.get(), trial_name.c_str(), H5P_DEFAULT), "replacing signals");
    }
    const Handle trial = create_group(timeseries.get(), trial_name);
    for (std::size_t c = 0; c < impl_->controllers.size(); ++c) {
      const SignalLog& log = record.runs[c].result->log;
      const Handle g = create_group(trial.get(), impl_->controllers[c]);
      const hsize_t n = log.size();
      write_matrix(g.get(), "t", log.t.data(), n, 0, "s", "time", nullptr);
      write_matrix(g.get(), "q", flat(log.q), n, 6, kTaskUnits, "true pose of the plate",
                   kTaskColumns);
      write_matrix(g.get(), "q_des", flat(log.q_des), n, 6, kTaskUnits, "reference pose q^d",
                   kTaskColumns);
      write_matrix(g.get(), "e", flat(log.e), n, 6, kTaskUnits, "true error q - q^d", kTaskColumns);
      write_matrix(g.get(), "qdot_meas", flat(log.qdot_meas), n, 6,
                   "m/s (X,Y,Z), rad/s (alpha,beta,gamma: Euler-angle rates)",
                   "measured task rates (with velocity noise)", kTaskColumns);
      write_matrix(g.get(), "force", flat(log.force), n, 6, "N",
                   "actuator forces held over the next control period", kLegColumns);
      write_matrix(g.get(), "s", flat(log.s), n, 6, "m/s (X,Y,Z), rad/s (alpha,beta,gamma)",
                   "the law's generalized error s (zero for laws without one)", kTaskColumns);
      write_matrix(g.get(), "leg_length", flat(log.leg_length), n, 6, "m", "leg lengths",
                   kLegColumns);
      write_matrix(g.get(), "friction", flat(log.friction), n, 6, "N",
                   "actuator friction force on the legs", kLegColumns);
      write_matrix(g.get(), "constraint_error", log.constraint_error.data(), n, 0, "m",
                   "largest loop-closure position error", nullptr);
      write_matrix(g.get(), "energy", log.energy.data(), n, 0, "J",
                   "kinetic + gravitational potential energy of the plant", nullptr);
    }
  }
  const Handle params = open_group(trials.get(), "params");
  for (int k = 0; k < 4; ++k) {
    const double v = param_value(record.params, k);
    append_row(params.get(), kParamNames[k], H5T_NATIVE_DOUBLE, &v, 0);
  }
  append_row(trials.get(), "seed", H5T_NATIVE_UINT64, &record.seed, 0);
  append_row(trials.get(), "id", H5T_NATIVE_INT64, &record.id, 0);
  check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush");
}

void ResultsFile::set_complete(bool complete) {
  set_scalar(impl_->file.get(), "complete", H5T_NATIVE_INT, complete ? 1 : 0);
  check(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), "flush");
}

}  // namespace stewartlab
