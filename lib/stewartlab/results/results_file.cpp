#include "stewartlab/results/results_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>

#include "stewartlab/config/config_diff.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/results/attribute_checksum.hpp"
#include "stewartlab/results/hdf5_support.hpp"
#include "stewartlab/results/output_path.hpp"
#include "stewartlab/results/results_reader.hpp"
#include "stewartlab/results/trial_journal.hpp"
#include "stewartlab/results/writer_lock.hpp"
#include "stewartlab/study/controller_names.hpp"

namespace stewartlab {
namespace {

using hdf5::check;
using hdf5::Handle;

// Which axes a dataset's last dimension has: the task axes, the legs, or none (one value).
enum class Columns { none, task, legs };

std::vector<std::string> column_names(Columns columns) {
  if (columns == Columns::task) return {"X", "Y", "Z", "alpha", "beta", "gamma"};
  if (columns == Columns::legs) return {"leg1", "leg2", "leg3", "leg4", "leg5", "leg6"};
  return {};
}

// Units and names of a dataset: `linear` for X, Y, Z (and legs, and single values), `angular`
// for alpha, beta, gamma.
void describe(hid_t obj, Columns columns, const char* linear, const char* angular,
              const char* description) {
  hdf5::set_string(obj, "description", description);
  if (columns == Columns::none) {
    hdf5::set_string(obj, "units", linear);
    return;
  }
  hdf5::set_strings(obj, "columns", column_names(columns));
  std::vector<std::string> units(6, linear);
  if (columns == Columns::task) std::fill(units.begin() + 3, units.end(), angular);
  hdf5::set_strings(obj, "units", units);
}

// No dataset is compressed. Rows written one trial at a time cannot be: under SWMR every
// trial's flush writes the chunk it fills anew, and a compressed chunk, whose size changes, goes
// to a new place in the file (HDF5 does not reuse the space it leaves), while an uncompressed one
// is rewritten in place. Measured on 1000 trials x 3 laws of 10 ms (`stewartlab study
// studies/robustness.toml --plant task_space --trials 1000 --controllers
// tsmc_prototype,robust_nonlinear,ctsmc --set run.duration=0.01 --threads 1`): compressed, the
// file took 161 MB for 1.3 MB of rows and the writing 7.5 s of CPU; uncompressed, 3.7 MB and
// 1.4 s (32-row chunks). The signals are not either: shuffle and deflate (level 1 to 6 alike)
// shrank a kept 5 s run's 2.5 MB only 1.9 times (noisy doubles) for about 50 ms of CPU, twice
// the run itself on the task-space plant (docs/validation/kept-signals.md).

// Samples per chunk of a signal row: the row split into equal chunks of at most
// kMaxChunkSamples, so that the last chunk is not mostly fill (a 5001-sample run in chunks of
// 4096 wrote and checksummed 8192 samples per signal).
constexpr hsize_t kMaxChunkSamples = 4096;
hsize_t chunk_samples(hsize_t samples) {
  const hsize_t chunks = (samples + kMaxChunkSamples - 1) / kMaxChunkSamples;
  return (samples + chunks - 1) / chunks;
}

// A chunked, checksummed dataset of rows: dims (rows, row...), first dimension extendible
// (initially `initial_rows`).
Handle create_dataset(hid_t group, const char* name, hid_t type, const std::vector<hsize_t>& row,
                      hsize_t chunk_rows, hsize_t initial_rows = 0, bool extendible = true) {
  std::vector<hsize_t> dims{initial_rows}, maxdims{extendible ? H5S_UNLIMITED : initial_rows},
      chunk{chunk_rows};
  for (hsize_t d : row) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d);
  }
  if (row.size() == 2) chunk[1] = chunk_samples(row[0]);  // signals of 6 columns: long rows
  const int rank = static_cast<int>(dims.size());
  const Handle space(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose,
                     std::string("space of ") + name);
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset properties");
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), std::string("chunking ") + name);
  check(H5Pset_fletcher32(dcpl.get()), std::string("checksum of ") + name);
  if (H5Tget_class(type) == H5T_FLOAT) {
    const double nan = std::numeric_limits<double>::quiet_NaN();  // runs that end early
    check(H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan), "fill value");
  }
  return Handle(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                H5Dclose, std::string("creating dataset ") + name);
}

// A dataset with a row per trial (of `row`'s shape), appended trial by trial.
Handle create_trial_rows(hid_t group, const char* name, hid_t type,
                         const std::vector<hsize_t>& row = {}) {
  return create_dataset(group, name, type, row, 32);
}

// Writes `count` leading elements along the second dimension (all of it when 0) of row `row`,
// growing the dataset to row + 1 rows if needed.
void write_row(hid_t ds, hsize_t row, hid_t memtype, const void* data, hsize_t count = 0) {
  const Handle space(H5Dget_space(ds), H5Sclose, "dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[3] = {0, 0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[0] < row + 1) {
    dims[0] = row + 1;
    check(H5Dset_extent(ds, dims), "extending a dataset");
  }
  const Handle file_space(H5Dget_space(ds), H5Sclose, "dataspace");
  hsize_t start[3] = {row, 0, 0}, block[3] = {1, dims[1], dims[2]};
  if (count > 0 && rank > 1) block[1] = count;
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, block, nullptr),
        "row selection");
  const Handle mem_space(H5Screate_simple(rank, block, nullptr), H5Sclose, "row space");
  check(H5Dwrite(ds, memtype, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
        "writing a row");
}

// Grows a dataset to `rows` rows (new rows hold the fill value: NaN for signals).
void grow(hid_t ds, hsize_t rows) {
  const Handle space(H5Dget_space(ds), H5Sclose, "dataspace");
  hsize_t dims[3] = {0, 0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[0] >= rows) return;
  dims[0] = rows;
  check(H5Dset_extent(ds, dims), "extending a dataset");
}

// Bytes of a row of `ds` of elements of `type` (`count` leading elements of the second
// dimension when not 0), as write_row writes it.
std::size_t row_bytes(hid_t ds, RowType type, hsize_t count) {
  const Handle space(H5Dget_space(ds), H5Sclose, "dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[3] = {0, 1, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank > 1 && count > 0) dims[1] = count;
  return row_type_size(type) * (rank > 1 ? dims[1] : 1) * (rank > 2 ? dims[2] : 1);
}

// The numeric per-run datasets of /runs/<controller>/: one row per trial (6 columns or one
// value), and where each row's values come from.
struct RunDataset {
  const char* name;
  Columns columns;
  const char* units;          // of X, Y, Z, of the legs, or of the one value
  const char* angular_units;  // of alpha, beta, gamma
  const char* description;
  const double* (*value)(const RunRecord&);
};

#define METRIC(field) [](const RunRecord& r) { return &r.result->metrics.field[0]; }
#define METRIC_SCALAR(field) [](const RunRecord& r) { return &r.result->metrics.field; }
#define BOUND(field) [](const RunRecord& r) { return &r.bounds.field[0]; }
#define BOUND_SCALAR(field) [](const RunRecord& r) { return &r.bounds.field; }

const RunDataset kRunDatasets[] = {
    {"itse", Columns::task, "m^2 s", "rad^2 s",
     "integral of t e(t)^2 over the run, true error, trapezoid on the control grid", METRIC(itse)},
    {"iae", Columns::task, "m s", "rad s", "integral of |e(t)|", METRIC(iae)},
    {"rms_error", Columns::task, "m", "rad", "root mean square of e(t)", METRIC(rms_error)},
    {"max_abs_error_final", Columns::task, "m", "rad",
     "max |e| over the final window (the last second)", METRIC(max_abs_error_final)},
    {"settling_time", Columns::task, "s", "s",
     "from then on |e_i| stays within the settling band (NaN: never)", METRIC(settling_time)},
    {"recovery_time", Columns::task, "s", "s",
     "after the disturbance starts, until |e_i| is back in the settling band for good (NaN: "
     "never, or no disturbance)",
     METRIC(recovery_time)},
    {"rms_force", Columns::legs, "N", "", "root mean square actuator force", METRIC(rms_force)},
    {"peak_force", Columns::legs, "N", "", "max |actuator force|", METRIC(peak_force)},
    {"chattering", Columns::legs, "N", "",
     "total variation of the actuator force, sum |f_k - f_k-1|", METRIC(chattering)},
    {"e_bound_final", Columns::task, "m", "rad",
     "measured max |e'_i| over the final window (Theorem 1)", METRIC(e_bound_final)},
    {"e_dot_bound_final", Columns::task, "m/s", "rad/s",
     "measured max |e_dot'_i| over the final window (Theorem 1)", METRIC(e_dot_bound_final)},
    {"theory_e_bound", Columns::task, "m", "rad",
     "paper's bound on |e_i|: eq. (30), or (34) for [10]", BOUND(e_bound)},
    {"wall_time", Columns::none, "s", "", "wall-clock time of the run",
     [](const RunRecord& r) { return &r.result->wall_time; }},
    {"duration", Columns::none, "s", "",
     "simulated time reached (less than planned if the run ended early)", METRIC_SCALAR(duration)},
    {"s_initial", Columns::none, "m/s, rad/s (norm over mixed axes)", "", "||s(0)||",
     METRIC_SCALAR(s_initial)},
    {"s_bound_final", Columns::none, "m/s, rad/s (norm over mixed axes)", "",
     "measured max ||s|| over the final window", METRIC_SCALAR(s_bound_final)},
    {"theory_delta", Columns::none, "m/s, rad/s (norm over mixed axes)", "",
     "paper's bound Delta on ||s||: eq. (27), or (33) for [10]", BOUND_SCALAR(delta)},
    {"theory_e_dot_bound", Columns::none, "m/s, rad/s (norm over mixed axes)", "",
     "paper's bound 2 Delta on |e_dot_i|: eq. (31)", BOUND_SCALAR(e_dot_bound)},
    {"theory_t1", Columns::none, "s", "",
     "paper's settling-time estimate t1: eq. (26), or (32) for [10]", BOUND_SCALAR(t1)},
    {"crosscheck_pose_error", Columns::task, "m", "rad",
     "task-space plant only: max |q - q_simbody| over the same run repeated on Simbody, on the "
     "control grid (NaN: not checked; inf: one run ended before the other)",
     [](const RunRecord& r) { return r.crosscheck.pose.data(); }},
    {"crosscheck_force_error", Columns::legs, "N", "",
     "task-space plant only: max |f - f_simbody| over the same run repeated on Simbody (NaN: "
     "not checked; inf: one run ended before the other)",
     [](const RunRecord& r) { return r.crosscheck.force.data(); }},
    // The actuators (plant.force_limit, plant.control_delay): peak_force above is the delivered.
    {"saturation_time", Columns::legs, "s", "",
     "time the actuator force was held at its limit, plant.force_limit (0 without one)",
     METRIC(saturation_time)},
    {"peak_demanded_force", Columns::legs, "N", "",
     "max |force the controller commanded|, before plant.control_delay and plant.force_limit",
     METRIC(peak_demanded_force)},
};

#undef METRIC
#undef METRIC_SCALAR
#undef BOUND
#undef BOUND_SCALAR

// The signals of /timeseries/<controller>/: one row per kept trial, samples x (6 or 1).
struct Signal {
  const char* name;
  Columns columns;
  const char* units;
  const char* angular_units;
  const char* description;
  const double* (*values)(const SignalLog&);
};

const double* flat(const std::vector<Vec6>& rows) {
  return rows.empty() ? nullptr : rows.front().data();
}

#define LOG6(field) [](const SignalLog& log) { return flat(log.field); }
#define LOG1(field) [](const SignalLog& log) { return log.field.data(); }

const Signal kRunSignals[] = {
    {"q", Columns::task, "m", "rad", "true pose of the plate", LOG6(q)},
    {"e", Columns::task, "m", "rad", "true error q - q^d", LOG6(e)},
    {"qdot_meas", Columns::task, "m/s", "rad/s",
     "measured task rates (with velocity noise; alpha, beta, gamma: Euler-angle rates)",
     LOG6(qdot_meas)},
    {"force", Columns::legs, "N", "", "actuator forces held over the next control period",
     LOG6(force)},
    {"force_command", Columns::legs, "N", "",
     "the controller's command, before plant.control_delay and plant.force_limit (force is what "
     "the actuators held)",
     LOG6(force_command)},
    {"s", Columns::task, "m/s", "rad/s",
     "the law's generalized (sliding) error s (NaN for laws without one)", LOG6(s)},
    {"leg_length", Columns::legs, "m", "", "leg lengths", LOG6(leg_length)},
    {"friction", Columns::legs, "N", "", "actuator friction force on the legs", LOG6(friction)},
    {"constraint_error", Columns::none, "m", "", "largest loop-closure position error",
     LOG1(constraint_error)},
    {"energy", Columns::none, "J", "", "kinetic + gravitational potential energy of the plant",
     LOG1(energy)},
};

#undef LOG6
#undef LOG1

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

constexpr std::size_t kMessageBytes = 256;
constexpr int kLastRunStatus = static_cast<int>(RunStatus::error);

Handle message_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "message type");
  check(H5Tset_size(type.get(), kMessageBytes), "message size");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "message padding");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "message charset");
  return type;
}

Handle status_type() {
  Handle type(H5Tenum_create(H5T_NATIVE_INT8), H5Tclose, "status type");
  for (int code = 0; code <= kLastRunStatus; ++code) {
    const auto value = static_cast<std::int8_t>(code);
    check(H5Tenum_insert(type.get(), run_status_name(static_cast<RunStatus>(code)), &value),
          "status names");
  }
  return type;
}

// A message cut to the fixed length, on a UTF-8 character boundary.
std::array<char, kMessageBytes> fixed_message(const std::string& text) {
  std::array<char, kMessageBytes> out{};
  std::size_t n = std::min(text.size(), kMessageBytes - 1);
  while (n > 0 && n < text.size() && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  std::memcpy(out.data(), text.data(), n);
  return out;
}

// The [study.controllers.<name>] table of the resolved config as attributes of `group`:
// numbers, lists of numbers, texts and flags, nested tables as "table.key".
void write_parameters(hid_t group, const toml::table& table, const std::string& prefix) {
  for (const auto& [key, node] : table) {
    const std::string name = prefix + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      write_parameters(group, *sub, name + ".");
    } else if (const auto* array = node.as_array()) {
      std::vector<double> numbers;
      std::vector<std::string> texts;
      for (const auto& item : *array) {
        if (auto v = item.value<double>()) numbers.push_back(*v);
        if (auto s = item.value<std::string>()) texts.push_back(*s);
      }
      if (texts.size() == array->size() && !texts.empty()) {
        hdf5::set_strings(group, name.c_str(), texts);
      } else if (numbers.size() == array->size() && !numbers.empty()) {
        hdf5::set_doubles(group, name.c_str(), numbers);
      }
    } else if (auto s = node.value_exact<std::string>()) {
      hdf5::set_string(group, name.c_str(), *s);
    } else if (auto b = node.value_exact<bool>()) {
      hdf5::set_int64(group, name.c_str(), *b ? 1 : 0);
    } else if (auto i = node.value_exact<std::int64_t>()) {
      hdf5::set_int64(group, name.c_str(), *i);
    } else if (auto d = node.value<double>()) {
      hdf5::set_double(group, name.c_str(), *d);
    }
  }
}

const toml::table* controller_table(const toml::table& config, const std::string& name) {
  return config["study"]["controllers"][name].as_table();
}

void write_points(hid_t group, const char* name, const LegPoints& points, const char* what) {
  std::vector<double> values;
  for (const Vec3& p : points) values.insert(values.end(), p.data(), p.data() + 3);
  const Handle ds =
      create_dataset(group, name, H5T_NATIVE_DOUBLE, {3}, kLegCount, kLegCount, false);
  check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        std::string("writing ") + name);
  hdf5::set_string(ds.get(), "description", what);
  hdf5::set_strings(ds.get(), "columns", {"x", "y", "z"});
  hdf5::set_strings(ds.get(), "units", {"m", "m", "m"});
}

// The requirement datasets of a controller's group: one column per requirement.
void write_requirement_layout(hid_t group, const std::vector<RequirementColumn>& requirements) {
  std::vector<std::string> names, units;
  for (const RequirementColumn& r : requirements) {
    names.push_back(r.name);
    units.push_back(r.units);
  }
  const std::vector<hsize_t> row{requirements.size()};
  const Handle margin = create_trial_rows(group, "requirement_margin", H5T_NATIVE_DOUBLE, row);
  hdf5::set_string(margin.get(), "description",
                   "each requirement's robustness margin: how far the run's worst instant is "
                   "from violating it (negative: violated; -inf: the run ended early)");
  hdf5::set_strings(margin.get(), "columns", names);
  hdf5::set_strings(margin.get(), "units", units);
  const Handle pass = create_trial_rows(group, "requirement_pass", H5T_NATIVE_INT64, row);
  hdf5::set_string(pass.get(), "description",
                   "1 if the run met the requirement (margin >= 0), else 0");
  hdf5::set_strings(pass.get(), "columns", names);
  hdf5::set_strings(pass.get(), "units", std::vector<std::string>(names.size(), "1"));
}

// Every group, dataset and attribute of a version-2 file, with no trial in it.
void write_layout(hid_t root, const ResultsHeader& header) {
  hdf5::set_string(root, "format", kResultsFormatName);
  hdf5::set_int64(root, "format_version", kResultsFormatVersion);
  hdf5::set_string(root, "stewartlab_version", STEWARTLAB_VERSION);
  hdf5::set_string(root, "git_revision", STEWARTLAB_GIT_REVISION);
  hdf5::set_string(root, "study", header.study);
  hdf5::set_string(root, "config", header.config);
  hdf5::set_uint64(root, "seed", header.seed);
  hdf5::set_int64(root, "trials_planned", header.trials);
  hdf5::set_int64(root, "timeseries_trials_planned", header.timeseries_trials);
  hdf5::set_strings(root, "controllers", header.controllers);
  hdf5::set_string(root, "created_utc", utc_now());
  if (header.shard.count > 0) {
    hdf5::set_int64(root, "shard_index", header.shard.index);
    hdf5::set_int64(root, "shard_count", header.shard.count);
  }

  const Handle model = hdf5::create_group(root, "model");
  hdf5::set_string(model.get(), "name", header.model_name);
  write_points(model.get(), "base_points", header.base_points,
               "b_i, the legs' base joints in the base frame");
  write_points(model.get(), "top_points", header.top_points,
               "a_i, the legs' top joints in the plate frame (origin at its mass centre)");
  {
    const double limits[2] = {header.stroke_min, header.stroke_max};
    const Handle ds = create_dataset(model.get(), "stroke", H5T_NATIVE_DOUBLE, {}, 2, 2, false);
    check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, limits),
          "writing stroke");
    hdf5::set_string(ds.get(), "description",
                     "shortest and longest allowed leg length (joint centre to joint centre)");
    hdf5::set_strings(ds.get(), "columns", {"min", "max"});
    hdf5::set_strings(ds.get(), "units", {"m", "m"});
  }

  const Handle trials = hdf5::create_group(root, "trials");
  describe(create_trial_rows(trials.get(), "id", H5T_NATIVE_INT64).get(), Columns::none, "1", "",
           "trial number (0, 1, ...: whole trials; readers count trials by it)");
  describe(create_trial_rows(trials.get(), "seed", H5T_NATIVE_UINT64).get(), Columns::none, "1", "",
           "the trial's seed (its draws and its velocity noise)");
  const Handle params = hdf5::create_group(trials.get(), "params");
  for (const ParameterInfo& p : header.params) {
    const Handle ds = create_trial_rows(params.get(), p.name.c_str(), H5T_NATIVE_DOUBLE);
    describe(ds.get(), Columns::none, p.unit.c_str(), "", p.description.c_str());
    hdf5::set_string(ds.get(), "distribution", p.distribution);
  }

  const toml::table config = toml::parse(header.config);
  const Handle runs = hdf5::create_group(root, "runs");
  const Handle status = status_type(), message = message_type();
  for (const std::string& name : header.controllers) {
    const Handle group = hdf5::create_group(runs.get(), name);
    const toml::table* table = controller_table(config, name);
    if (!table || !table->contains("law")) hdf5::set_string(group.get(), "law", name);
    if (table) write_parameters(group.get(), *table, "");
    describe(create_trial_rows(group.get(), "trial_id", H5T_NATIVE_INT64).get(), Columns::none, "1",
             "", "the trial of each row");
    describe(create_trial_rows(group.get(), "status", status.get()).get(), Columns::none, "1", "",
             "how the run ended (an enumeration)");
    describe(create_trial_rows(group.get(), "message", message.get()).get(), Columns::none, "1", "",
             "why the run ended early, if it did (UTF-8, cut to 255 bytes)");
    for (const auto& d : kRunDatasets) {
      const std::vector<hsize_t> row =
          d.columns == Columns::none ? std::vector<hsize_t>{} : std::vector<hsize_t>{6};
      describe(create_trial_rows(group.get(), d.name, H5T_NATIVE_DOUBLE, row).get(), d.columns,
               d.units, d.angular_units, d.description);
    }
    if (!header.requirements.empty()) write_requirement_layout(group.get(), header.requirements);
  }

  const Handle timeseries = hdf5::create_group(root, "timeseries");
  const auto samples = static_cast<hsize_t>(std::max<std::int64_t>(header.samples, 1));
  hdf5::set_int64(timeseries.get(), "samples", header.samples);
  describe(create_trial_rows(timeseries.get(), "trial_id", H5T_NATIVE_INT64).get(), Columns::none,
           "1", "", "the trial of each row (the first trials keep signals)");
  describe(create_dataset(timeseries.get(), "t", H5T_NATIVE_DOUBLE, {samples}, 1).get(),
           Columns::none, "s", "", "time of each sample (NaN past the longest run's end)");
  describe(create_dataset(timeseries.get(), "q_des", H5T_NATIVE_DOUBLE, {samples, 6}, 1).get(),
           Columns::task, "m", "rad", "reference pose q^d");
  describe(
      create_dataset(timeseries.get(), "disturbance", H5T_NATIVE_DOUBLE, {samples, 6}, 1).get(),
      Columns::legs, "N", "", "external force pulse along each leg, f_d");
  for (const std::string& name : header.controllers) {
    const Handle group = hdf5::create_group(timeseries.get(), name);
    describe(create_trial_rows(group.get(), "samples", H5T_NATIVE_INT64).get(), Columns::none, "1",
             "", "samples the run logged (fewer if it ended early)");
    for (const auto& s : kRunSignals) {
      const std::vector<hsize_t> row = s.columns == Columns::none
                                           ? std::vector<hsize_t>{samples}
                                           : std::vector<hsize_t>{samples, 6};
      describe(create_dataset(group.get(), s.name, H5T_NATIVE_DOUBLE, row, 1).get(), s.columns,
               s.units, s.angular_units, s.description);
    }
  }
  write_attribute_checksums(root);  // last: every attribute is in
}

// Paths of every row dataset of a layout (all but /model), found by walking the file.
std::vector<std::string> row_datasets(hid_t file) {
  std::vector<std::string> names;
  check(hdf5::collect_dataset_paths(file, names), "listing datasets");
  names.erase(std::remove_if(names.begin(), names.end(),
                             [](const std::string& name) { return name.rfind("model/", 0) == 0; }),
              names.end());
  return names;
}

bool is_timeseries(const std::string& name) { return name.rfind("timeseries/", 0) == 0; }

// The memory type of each element type a trial's rows have.
struct RowTypes {
  Handle status = status_type(), message = message_type();
  hid_t of(RowType type) const {
    switch (type) {
      case RowType::int64:
        return H5T_NATIVE_INT64;
      case RowType::uint64:
        return H5T_NATIVE_UINT64;
      case RowType::status:
        return status.get();
      case RowType::message:
        return message.get();
      default:
        return H5T_NATIVE_DOUBLE;
    }
  }
};

// The element type of a dataset of the layout.
RowType row_type_of(hid_t dataset, const std::string& name) {
  const Handle type(H5Dget_type(dataset), H5Tclose, "type of " + name);
  switch (H5Tget_class(type.get())) {
    case H5T_INTEGER:
      return H5Tget_sign(type.get()) == H5T_SGN_NONE ? RowType::uint64 : RowType::int64;
    case H5T_ENUM:
      return RowType::status;
    case H5T_STRING:
      return RowType::message;
    default:
      return RowType::float64;
  }
}

// One row write of `n` elements at `values`.
template <class T>
RowWrite row_of(std::string dataset, RowType type, const T* values, std::size_t n,
                std::uint64_t count = 0) {
  RowWrite r{std::move(dataset), type, count, {}};
  const auto* bytes = reinterpret_cast<const unsigned char*>(values);
  if (n > 0) r.bytes.assign(bytes, bytes + n * sizeof(T));
  return r;
}

// A signal row of `samples` samples of `width` values (none: the row stays NaN).
RowWrite signal_row(std::string dataset, const double* values, std::size_t samples,
                    std::size_t width) {
  return row_of(std::move(dataset), RowType::float64, values, samples * width, samples);
}

// Every row write of a trial, in the writer's order: what the file gets and the journal keeps.
JournalTrial trial_rows(const TrialRecord& record, const ResultsHeader& header) {
  JournalTrial t;
  t.id = record.id;
  t.keep_timeseries = record.keep_timeseries;
  auto& rows = t.rows;
  for (std::size_t c = 0; c < header.controllers.size(); ++c) {
    const std::string group = "runs/" + header.controllers[c] + "/";
    const RunResult& r = *record.runs[c].result;
    rows.push_back(row_of(group + "trial_id", RowType::int64, &record.id, 1));
    const auto code = static_cast<std::int8_t>(r.status);
    rows.push_back(row_of(group + "status", RowType::status, &code, 1));
    const auto text = fixed_message(r.message);
    rows.push_back(row_of(group + "message", RowType::message, text.data(), text.size()));
    for (const auto& d : kRunDatasets) {
      rows.push_back(row_of(group + d.name, RowType::float64, d.value(record.runs[c]),
                            d.columns == Columns::none ? 1 : 6));
    }
    if (!header.requirements.empty()) {
      if (r.requirement_margins.size() != header.requirements.size()) {
        throw std::logic_error("a run has " + std::to_string(r.requirement_margins.size()) +
                               " requirement margins, the file " +
                               std::to_string(header.requirements.size()));
      }
      std::vector<std::int64_t> pass;
      for (double margin : r.requirement_margins) pass.push_back(margin >= 0.0 ? 1 : 0);
      rows.push_back(row_of(group + "requirement_margin", RowType::float64,
                            r.requirement_margins.data(), pass.size()));
      rows.push_back(row_of(group + "requirement_pass", RowType::int64, pass.data(), pass.size()));
    }
  }
  if (record.keep_timeseries) {
    const auto capacity = static_cast<std::size_t>(std::max<std::int64_t>(header.samples, 1));
    const SignalLog* longest = nullptr;
    for (const auto& run : record.runs) {
      if (!longest || run.result->log.size() > longest->size()) longest = &run.result->log;
    }
    rows.push_back(row_of("timeseries/trial_id", RowType::int64, &record.id, 1));
    const std::size_t n = std::min(longest->size(), capacity);
    std::vector<Vec6> disturbance;
    for (std::size_t k = 0; k < n; ++k)
      disturbance.push_back(record.disturbance.force(longest->t[k]));
    rows.push_back(signal_row("timeseries/t", longest->t.data(), n, 1));
    rows.push_back(signal_row("timeseries/q_des", flat(longest->q_des), n, 6));
    rows.push_back(signal_row("timeseries/disturbance", flat(disturbance), n, 6));
    for (std::size_t c = 0; c < header.controllers.size(); ++c) {
      const std::string group = "timeseries/" + header.controllers[c] + "/";
      const SignalLog& log = record.runs[c].result->log;
      const auto samples = static_cast<std::int64_t>(std::min(log.size(), capacity));
      rows.push_back(row_of(group + "samples", RowType::int64, &samples, 1));
      for (const auto& s : kRunSignals) {
        rows.push_back(signal_row(group + s.name, s.values(log), static_cast<std::size_t>(samples),
                                  s.columns == Columns::none ? 1 : 6));
      }
    }
  }
  for (std::size_t k = 0; k < header.params.size(); ++k) {
    rows.push_back(row_of("trials/params/" + header.params[k].name, RowType::float64,
                          &record.params.recorded.at(k), 1));
  }
  rows.push_back(row_of("trials/seed", RowType::uint64, &record.seed, 1));
  rows.push_back(row_of("trials/id", RowType::int64, &record.id, 1));  // last: it makes it count
  return t;
}

// The trial in row `row` of a verified file of the same layout (its signals in row
// `timeseries_row` of /timeseries; none if negative), as the writer's row writes.
JournalTrial file_trial(hid_t from, const std::vector<std::string>& names, hsize_t row,
                        std::int64_t timeseries_row, const RowTypes& types) {
  JournalTrial t;
  const bool keep_timeseries = timeseries_row >= 0;
  t.keep_timeseries = keep_timeseries;
  auto read = [&](const std::string& name) {
    const Handle src = hdf5::open_dataset(from, name);
    const Handle space(H5Dget_space(src.get()), H5Sclose, "space of " + name);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[3] = {0, 1, 1};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    RowWrite r{name, row_type_of(src.get(), name), 0, {}};
    r.bytes.resize(row_type_size(r.type) * (rank > 1 ? dims[1] : 1) * (rank > 2 ? dims[2] : 1));
    const hsize_t at = is_timeseries(name) ? static_cast<hsize_t>(timeseries_row) : row;
    hsize_t start[3] = {at, 0, 0}, count[3] = {1, dims[1], dims[2]};
    check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          "selecting a row of " + name);
    const Handle mem(H5Screate_simple(rank, count, nullptr), H5Sclose, "row space");
    check(H5Dread(src.get(), types.of(r.type), mem.get(), space.get(), H5P_DEFAULT,
                  r.bytes.data()),
          "reading " + name);
    return r;
  };
  for (const auto& name : names) {
    if (name == "trials/id" || (is_timeseries(name) && !keep_timeseries)) continue;
    t.rows.push_back(read(name));
  }
  t.rows.push_back(read("trials/id"));
  std::memcpy(&t.id, t.rows.back().bytes.data(), sizeof t.id);
  return t;
}

// The trial of a file's rows (file_trial), decoded into what its TrialRecord was made from: the
// writer's tables (kRunDatasets) read backwards, each value written where the writer took it.
RecordedTrial recorded_trial(const JournalTrial& rows, const ResultsHeader& header) {
  RecordedTrial trial;
  trial.id = rows.id;
  trial.params.assign(header.params.size(), std::numeric_limits<double>::quiet_NaN());
  trial.runs.resize(header.controllers.size());
  std::vector<RunRecord> records;
  for (RecordedRun& run : trial.runs) records.push_back({&run.result, {}, {}});
  auto doubles = [](const RowWrite& r, double* to, std::size_t n) {
    if (r.bytes.size() != n * sizeof(double)) {
      throw std::logic_error("/" + r.dataset + ": a row of " + std::to_string(r.bytes.size()) +
                             " bytes, not " + std::to_string(n) + " values");
    }
    std::memcpy(to, r.bytes.data(), r.bytes.size());
  };
  const std::string params = "trials/params/";
  for (const RowWrite& r : rows.rows) {
    if (r.dataset == "trials/seed") {
      std::memcpy(&trial.seed, r.bytes.data(), sizeof trial.seed);
    } else if (r.dataset.rfind(params, 0) == 0) {
      for (std::size_t k = 0; k < header.params.size(); ++k) {
        if (header.params[k].name == r.dataset.substr(params.size())) {
          doubles(r, &trial.params[k], 1);
        }
      }
    }
    for (std::size_t c = 0; c < header.controllers.size(); ++c) {
      const std::string group = "runs/" + header.controllers[c] + "/";
      if (r.dataset.rfind(group, 0) != 0) continue;
      const std::string name = r.dataset.substr(group.size());
      RunResult& result = trial.runs[c].result;
      if (name == "status") {
        result.status = static_cast<RunStatus>(static_cast<std::int8_t>(r.bytes.at(0)));
      } else if (name == "message") {
        const auto* text = reinterpret_cast<const char*>(r.bytes.data());
        result.message.assign(text, strnlen(text, r.bytes.size()));
      } else if (name == "requirement_margin") {
        result.requirement_margins.resize(r.bytes.size() / sizeof(double));
        doubles(r, result.requirement_margins.data(), result.requirement_margins.size());
      }
      for (const auto& d : kRunDatasets) {
        // The value's address in records[c], which points into `trial`: not const there.
        if (name == d.name) {
          doubles(r, const_cast<double*>(d.value(records[c])), d.columns == Columns::none ? 1 : 6);
        }
      }
    }
  }
  for (std::size_t c = 0; c < records.size(); ++c) {
    trial.runs[c].bounds = records[c].bounds;
    trial.runs[c].crosscheck = records[c].crosscheck;
  }
  return trial;
}

}  // namespace

struct ResultsFile::Impl {
  WriterLock lock;  // first in, last out
  Handle file;
  std::string path, temp_path;
  // The journal of this file's finished trials: written as journal_temp beside temp_path and
  // renamed with it.
  JournalWriter journal;
  std::string journal_path, journal_temp;
  bool on_path = false;  // temp_path renamed onto path (and journal_temp onto journal_path)
  // A resume's file: close() puts it on the path though no trial of its own came, as the
  // continuation of the old file (a repaired one, one whose journal a complete file no longer
  // needs). Dropped unclosed (a refusal's exception), it leaves the old file as it was.
  bool resumed = false;
  OptionSpelling spelling = OptionSpelling::command_line;  // of the caller's options, in messages
  ResultsHeader header;
  hsize_t trials = 0, timeseries = 0;  // rows written
  std::int64_t last_id = -1;           // the last trial's id
  std::string repair;                  // how a resume rebuilt a damaged file (empty: it did not)
  bool write_failed = false;           // a write failed: HDF5 is not called again
  RowTypes types;
  // Datasets stay open while the file is: their chunk caches are written by H5Fflush, which
  // reports a failed write (closing a dataset would write them and swallow the error).
  std::map<std::string, Handle> datasets;

  hid_t dataset(const std::string& name) {
    auto it = datasets.find(name);
    if (it == datasets.end())
      it = datasets.emplace(name, hdf5::open_dataset(file.get(), name)).first;
    return it->second.get();
  }

  explicit Impl(WriterLock held) : lock(std::move(held)) {}

  ~Impl() {
    if (write_failed) {
      // HDF5 may have been left inconsistent by the failure (closing a file whose metadata
      // cache failed crashes inside HDF5 1.10): nothing more is asked of it. The trials before
      // the failure were flushed and journalled; the program exits soon (its HDF5 exit
      // handler is off: skip_hdf5_cleanup_at_exit).
      for (auto& entry : datasets) entry.second.abandon();
      file.abandon();
    }
    datasets.clear();
    const bool closed = file.close();
    if (!on_path && !temp_path.empty()) std::remove(temp_path.c_str());
    if (!on_path && !journal_temp.empty()) std::remove(journal_temp.c_str());
    (void)closed;  // a failure was reported by append; the trials before it are whole
  }

  // The file first, then its journal: between the two renames the file on the path is whole
  // and the journal beside it holds a subset of its trials (or another file's, which a resume
  // of a whole file does not read).
  void move_onto_path() {
    for (const auto& [from, to] : {std::pair{&temp_path, &path}, {&journal_temp, &journal_path}}) {
      if (std::rename(from->c_str(), to->c_str()) != 0) {
        throw std::runtime_error(*to + ": replacing it with " + *from +
                                 " failed: " + std::strerror(errno));
      }
    }
    journal.renamed_to(journal_path);
    on_path = true;
  }

  // Writes a trial's rows (its /trials/id row after a flush of the others), flushes, then
  // journals it (the journal takes the rows).
  void write(JournalTrial t) {
    // Rows are in trial order (a study writes trial ids 0, 1, ...; `simulate --trial ID` one).
    if (trials > 0 && t.id <= last_id) {
      throw std::logic_error("trials must be appended in increasing id order");
    }
    for (const RowWrite& r : t.rows) {
      const hid_t ds = dataset(r.dataset);
      const hsize_t row = is_timeseries(r.dataset) ? timeseries : trials;
      if (r.dataset == "trials/id") check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flush");
      if (r.bytes.empty()) {
        grow(ds, row + 1);
        continue;
      }
      if (r.bytes.size() != row_bytes(ds, r.type, r.count)) {
        throw std::runtime_error("a row of " + std::to_string(r.bytes.size()) + " bytes for /" +
                                 r.dataset + ", whose rows have " +
                                 std::to_string(row_bytes(ds, r.type, r.count)));
      }
      write_row(ds, row, types.of(r.type), r.bytes.data(), r.count);
    }
    check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flush");
    ++trials;
    last_id = t.id;
    if (t.keep_timeseries) ++timeseries;
    try {
      journal.append(std::move(t));
    } catch (const std::exception& err) {
      if (!on_path) throw;  // the temporary file goes with the failure (the old one stays)
      throw std::runtime_error("the trial is in the file, but its journal record is not (" +
                               std::string(err.what()) + "): the file holds it whole, " +
                               flag_text(spelling, "resume") + " continues from there");
    }
  }

  [[noreturn]] void fail(const std::string& what, const std::exception& err) {
    write_failed = true;
    throw std::runtime_error(path + ": " + what + ": " + err.what());
  }
};

void skip_hdf5_cleanup_at_exit() { H5dont_atexit(); }

namespace {

// The writer's metadata cache never evicts: HDF5 1.10 cannot evict a dataset's chunk index
// (its extensible array header) under SWMR writing ("H5C_destroy_flush_dependency(): Child
// entry doesn't have a flush dependency parent array", then a crash in H5EA__hdr_dest when the
// file closes). A study's first trial allocates the index of every row dataset, 36 per
// controller: past about 100 controllers they no longer fit HDF5's default cache (at most
// 32 MB) and the first eviction failed. Without evictions the cache holds the metadata of
// every dataset, a few kB each (about 100 MB for 1000 controllers).
void keep_metadata_in_cache(hid_t fapl) {
  H5AC_cache_config_t config{};
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  check(H5Pget_mdc_config(fapl, &config), "metadata cache settings");
  config.evictions_enabled = false;  // HDF5 requires fixed sizes with it:
  config.incr_mode = H5C_incr__off;
  config.flash_incr_mode = H5C_flash_incr__off;
  config.decr_mode = H5C_decr__off;
  check(H5Pset_mdc_config(fapl, &config), "metadata cache without evictions");
}

// Validates the output, takes the writer's lock and creates the temporary file with the whole
// layout, ready to append (SWMR), and its journal.
std::unique_ptr<ResultsFile::Impl> start(const std::string& path, const ResultsHeader& header,
                                         OptionSpelling spelling) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as exceptions
  validate_output_path(path);
  validate_controller_names(header.controllers);
  auto impl = std::make_unique<ResultsFile::Impl>(WriterLock::acquire(path));
  impl->path = path;
  impl->temp_path = path + ".tmp";
  impl->journal_path = journal_path_for(path);
  impl->journal_temp = impl->journal_path + ".tmp";
  impl->header = header;
  impl->spelling = spelling;
  // Left by a writer that was killed (we hold the lock).
  std::remove(impl->temp_path.c_str());
  std::remove(impl->journal_temp.c_str());
  try {
    const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access properties");
    check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST), "format bounds");
    keep_metadata_in_cache(fapl.get());
    impl->file = Handle(H5Fcreate(impl->temp_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                        H5Fclose, "creating " + impl->temp_path);
    write_layout(impl->file.get(), header);
    impl->journal = JournalWriter::create(impl->journal_temp,
                                          {header.study, header.config, header.seed,
                                           header.shard.index, header.shard.count});
  } catch (const std::exception& err) {
    impl->fail("creating the results file", err);
  }
  return impl;
}

void start_appending(ResultsFile::Impl& impl) {
  try {
    check(H5Fstart_swmr_write(impl.file.get()), "starting single-writer/multiple-reader mode");
    check(H5Fflush(impl.file.get(), H5F_SCOPE_GLOBAL), "flush");
  } catch (const std::exception& err) {
    impl.fail("creating the results file", err);
  }
}

// Copies the whole trials of a verified file of the same study (its config was compared).
void copy_trials(ResultsFile::Impl& impl, hid_t old) {
  const auto names = row_datasets(impl.file.get());
  // Whole trials: those with a /trials/id row and a row in every other row dataset.
  hsize_t trials = hdf5::rows(hdf5::open_dataset(old, "trials/id").get());
  const auto kept = static_cast<hsize_t>(impl.header.timeseries_trials);
  for (const auto& name : names) {
    const hsize_t n = hdf5::rows(hdf5::open_dataset(old, name).get());
    if (!is_timeseries(name)) {
      trials = std::min(trials, n);
    } else if (n < std::min(trials, kept)) {
      trials = n;
    }
  }
  for (hsize_t r = 0; r < trials; ++r) {
    impl.write(file_trial(old, names, r, r < kept ? static_cast<std::int64_t>(r) : -1, impl.types));
  }
}

// Writes the journalled trials into the new file; `damage` says why the file was not copied.
void rebuild_from_journal(ResultsFile::Impl& impl, const std::string& damage) {
  JournalReader reader(impl.journal_path);
  const JournalHeader& stored = reader.header();
  if ((stored.config != impl.header.config && !grows_study(stored.config, impl.header.config)) ||
      stored.seed != impl.header.seed) {
    throw InputError(damage + "; its journal cannot rebuild it: " +
                     resume_refusal(impl.journal_path, stored.config, impl.header.config,
                                    journal_trial_count(impl.journal_path), impl.spelling));
  }
  // A journal from before shards were recorded in it (count 0) is taken as the study's own.
  if (stored.shard_count > 0 && (stored.shard_index != impl.header.shard.index ||
                                 stored.shard_count != impl.header.shard.count)) {
    throw InputError(damage + "; its journal " + impl.journal_path + " is of shard " +
                     std::to_string(stored.shard_index) + "/" + std::to_string(stored.shard_count) +
                     ": resume it with that " + option_text(impl.spelling, "shard"));
  }
  UsableJournal usable =
      usable_journal_trials(reader, impl.header.shard.index, impl.header.shard.count);
  try {
    for (JournalTrial& t : usable.trials) impl.write(std::move(t));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& err) {
    throw InputError(impl.journal_path + ": rebuilding " + impl.path + " from it failed: " +
                     err.what());
  }
  std::string notes = reader.torn().empty() ? "" : "it ended in " + reader.torn();
  if (!usable.repairs().empty()) notes += (notes.empty() ? "" : "; ") + usable.repairs();
  impl.repair = damage + "; rebuilt its " + std::to_string(impl.trials) +
                " finished trial(s) from " + impl.journal_path +
                (notes.empty() ? "" : " (" + notes + ")");
}

}  // namespace

ResultsFile::ResultsFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultsFile::ResultsFile(ResultsFile&&) noexcept = default;
ResultsFile& ResultsFile::operator=(ResultsFile&&) noexcept = default;
ResultsFile::~ResultsFile() = default;

void check_results_may_be_created(const std::string& given_path, bool overwrite,
                                  OptionSpelling spelling, bool resumable) {
  const std::string path = resolve_output_path(given_path);
  const std::string overwrite_flag = flag_text(spelling, "overwrite"),
                    resume_flag = flag_text(spelling, "resume");
  if (!overwrite && std::filesystem::exists(path)) {
    validate_output_path(path);
    WriterLock::acquire(path);  // a running study's lock is the better reason to name
    throw InputError(path + " exists: pass " + overwrite_flag + " to replace it" +
                     (resumable ? " or " + resume_flag + " to add the missing trials" : ""));
  }
  const std::string journal = journal_path_for(path);
  if (!overwrite && std::filesystem::exists(journal)) {
    validate_output_path(path);
    WriterLock::acquire(path);
    throw InputError(journal + " holds " + std::to_string(journal_trial_count(journal)) +
                     " finished trial(s) of a study whose file " + path +
                     (resumable ? " is missing: " + resume_flag + " rebuilds the file from them, " +
                                      overwrite_flag + " discards them"
                                : " is missing: pass " + overwrite_flag + " to discard them"));
  }
}

ResultsFile ResultsFile::create(const std::string& given_path, const ResultsHeader& header,
                                bool overwrite, OptionSpelling spelling, bool resumable) {
  check_results_may_be_created(given_path, overwrite, spelling, resumable);
  const std::string path = resolve_output_path(given_path);
  auto impl = start(path, header, spelling);
  if (!overwrite && std::filesystem::exists(path)) {
    throw InputError(path + " appeared while this study started; it was not replaced");
  }
  start_appending(*impl);
  // A new file is on its path at once (readers see the study start); a replaced one only when
  // its first trial is in (append).
  if (!std::filesystem::exists(path)) impl->move_onto_path();
  return ResultsFile(std::move(impl));
}

ResultsFile ResultsFile::resume(const std::string& given_path, const ResultsHeader& header,
                                OptionSpelling spelling) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string path = resolve_output_path(given_path);
  const std::string journal = journal_path_for(path);
  const std::string overwrite_flag = flag_text(spelling, "overwrite"),
                    resume_flag = flag_text(spelling, "resume");
  const bool exists = std::filesystem::exists(path);
  if (!exists && !std::filesystem::exists(journal)) {
    validate_output_path(path);
    throw InputError(path + " does not exist: nothing to resume (drop " + resume_flag +
                     " to start it)");
  }
  auto impl = start(path, header, spelling);
  // Why the old file cannot be copied (empty: it can); then the journal rebuilds it.
  std::string damage = exists ? "" : path + " does not exist";
  if (exists) {
    try {
      verify_results_file(path);
    } catch (const InputError& err) {
      damage = err.what();
    }
  }
  if (damage.empty()) {
    // The old file, as a reader sees it (also one whose writer was killed).
    const OpenedResults old = open_results_for_reading(path);
    if (old.format_version != kResultsFormatVersion) {
      throw InputError(path + ": format version " + std::to_string(old.format_version) + ", " +
                       resume_flag + " continues version " + std::to_string(kResultsFormatVersion) +
                       " files only; use " + overwrite_flag + " to start again");
    }
    std::string config;
    try {
      config = hdf5::get_string(old.file.get(), "config");
    } catch (const std::exception& err) {
      damage = path + ": damaged: " + err.what();
    }
    if (damage.empty() && config != header.config && !grows_study(config, header.config)) {
      // Every dataset was read above (verify_results_file): the trial count is there to take.
      const auto held = static_cast<std::int64_t>(
          hdf5::rows(hdf5::open_dataset(old.file.get(), "trials/id").get()));
      throw InputError(resume_refusal(path, config, header.config, held, spelling));
    }
    try {
      if (damage.empty()) copy_trials(*impl, old.file.get());
    } catch (const std::exception& err) {
      damage = path + " is damaged (" + err.what() + ")";
    }
  }
  if (!damage.empty()) {
    if (!std::filesystem::exists(journal)) {
      throw InputError(damage + "; it cannot be resumed (use " + overwrite_flag +
                       " to start again)");
    }
    if (impl->trials > 0) {  // a copy that failed part way: start the new file again
      impl.reset();
      impl = start(path, header, spelling);
    }
    rebuild_from_journal(*impl, damage);
  }
  start_appending(*impl);
  impl->resumed = true;  // on the path with its first trial (append) or when closed
  return ResultsFile(std::move(impl));
}

std::vector<std::int64_t> ResultsFile::trial_ids() const {
  const Handle ds = hdf5::open_dataset(impl_->file.get(), "trials/id");
  std::vector<std::int64_t> ids(hdf5::rows(ds.get()));
  if (!ids.empty()) {
    check(H5Dread(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data()),
          "reading trial ids");
  }
  return ids;
}

const std::string& ResultsFile::repair() const { return impl_->repair; }

std::vector<RecordedTrial> ResultsFile::recorded_trials() const {
  Impl& impl = *impl_;
  const auto names = row_datasets(impl.file.get());
  std::vector<RecordedTrial> trials;
  for (hsize_t row = 0; row < impl.trials; ++row) {
    trials.push_back(
        recorded_trial(file_trial(impl.file.get(), names, row, -1, impl.types), impl.header));
  }
  return trials;
}

void ResultsFile::append(const TrialRecord& record) {
  Impl& impl = *impl_;
  try {
    impl.write(trial_rows(record, impl.header));
  } catch (const std::exception& err) {
    impl.fail("writing trial " + std::to_string(record.id) + " failed", err);
  }
  if (!impl.on_path) impl.move_onto_path();  // --overwrite: the first trial is in
}

void ResultsFile::append_copy(const OpenedResults& source, std::int64_t id, std::int64_t row,
                              std::int64_t timeseries_row) {
  Impl& impl = *impl_;
  try {
    JournalTrial t = file_trial(source.file.get(), row_datasets(impl.file.get()),
                                      static_cast<hsize_t>(row), timeseries_row, impl.types);
    if (t.id != id) {
      throw std::logic_error("row " + std::to_string(row) + " holds trial " +
                             std::to_string(t.id) + ", not " + std::to_string(id));
    }
    impl.write(std::move(t));  // journalled too, like every trial the writer takes
  } catch (const std::exception& err) {
    impl.fail("copying trial " + std::to_string(id) + " failed", err);
  }
  if (!impl.on_path) impl.move_onto_path();
}

void ResultsFile::close() {
  Impl& impl = *impl_;
  impl.datasets.clear();
  if (!impl.file.close()) {
    throw std::runtime_error(impl.path + ": closing failed: " + hdf5::error_detail());
  }
  if (impl.resumed && !impl.on_path) impl.move_onto_path();
  // A complete file closed cleanly needs no journal (and a plain HDF5 open reads it).
  if (impl.on_path && static_cast<std::int64_t>(impl.trials) == impl.header.trials) {
    impl.journal = JournalWriter();
    std::remove(impl.journal_path.c_str());
  }
}

bool ResultsFile::discard() {
  Impl& impl = *impl_;
  impl.datasets.clear();
  impl.file.close();
  impl.journal = JournalWriter();
  if (!impl.on_path) return false;  // ~Impl removes the temporary files
  std::remove(impl.path.c_str());
  std::remove(impl.journal_path.c_str());
  return true;
}

}  // namespace stewartlab
