#include "stewartlab/results/results_reader.hpp"

#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "stewartlab/error.hpp"
#include "stewartlab/results/attribute_checksum.hpp"
#include "stewartlab/results/file_kind.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/study/crosscheck.hpp"

namespace stewartlab {
namespace {

using hdf5::check;
using hdf5::Handle;

// H5Dread, tried again while it fails. Rows are not compressed, so under SWMR the writer
// rewrites a trial's chunk where it lies (results_file.cpp), and a chunk read during that write
// fails its Fletcher-32 check although the file is sound: python.crash_safety's reader of a
// running study saw it once in CI. The write ends within microseconds, so the read is tried
// again, as HDF5 tries metadata reads again (open_results_for_reading), sleeping twice as long
// each time: 7 attempts wait about 63 ms in all before the failure stands (a damaged file).
herr_t read_retrying(hid_t ds, hid_t memtype, hid_t mem, hid_t file_space, void* buffer) {
  constexpr int kAttempts = 7;
  herr_t status = H5Dread(ds, memtype, mem, file_space, H5P_DEFAULT, buffer);
  for (int attempt = 1; status < 0 && attempt < kAttempts; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1 << (attempt - 1)));
    H5Eclear2(H5E_DEFAULT);  // the failure reported, if any, is the last attempt's
    status = H5Dread(ds, memtype, mem, file_space, H5P_DEFAULT, buffer);
  }
  return status;
}

// Reads every element of a dataset, a block of rows at a time, so that its checksums are
// verified; throws naming the dataset.
void verify_dataset(hid_t file, const std::string& name) {
  try {
    const Handle ds = hdf5::open_dataset(file, name);
    const Handle type(H5Dget_type(ds.get()), H5Tclose, "type");
    if (H5Tdetect_class(type.get(), H5T_VLEN) > 0 || H5Tis_variable_str(type.get()) > 0) {
      throw std::runtime_error("variable-length data is not part of the format");
    }
    const Handle space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 3) throw std::runtime_error("unexpected rank");
    hsize_t dims[3] = {0, 1, 1};
    check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), "extent");
    const std::size_t row_bytes =
        H5Tget_size(type.get()) * (rank > 1 ? dims[1] : 1) * (rank > 2 ? dims[2] : 1);
    const hsize_t block = std::max<hsize_t>(1, (1u << 22) / std::max<std::size_t>(row_bytes, 1));
    std::vector<unsigned char> buffer;
    for (hsize_t start = 0; start < dims[0]; start += block) {
      hsize_t offset[3] = {start, 0, 0},
              count[3] = {std::min(block, dims[0] - start), dims[1], dims[2]};
      buffer.resize(row_bytes * count[0]);
      const Handle file_space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
      check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offset, nullptr, count, nullptr),
            "selection");
      const Handle mem(H5Screate_simple(rank, count, nullptr), H5Sclose, "memory space");
      check(read_retrying(ds.get(), type.get(), mem.get(), file_space.get(), buffer.data()),
            "reading");
    }
  } catch (const std::exception& err) {
    throw InputError("dataset /" + name + " is damaged: " + err.what());
  }
}

template <class T>
std::vector<T> read_rows(hid_t file, const std::string& name, hid_t memtype, hsize_t rows,
                         std::size_t per_row) {
  // Not refreshed (H5Drefresh, costly: the summary of 1000 controllers spent half its time in
  // it): read_summary counts the trials of a running study's file, in a handle of its own,
  // before it opens any other dataset, so this one's metadata is no older than the count.
  const Handle ds = hdf5::open_dataset(file, name);
  if (hdf5::rows(ds.get()) < rows) throw std::runtime_error("/" + name + " has too few rows");
  std::vector<T> values(rows * per_row);
  if (rows == 0) return values;
  const Handle space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t offset[2] = {0, 0}, count[2] = {rows, per_row};
  // One value per row, or a row of per_row columns (a table of one column among them: the
  // requirements of a study with one).
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank < 1 || rank > 2 || (rank == 2 ? dims[1] : 1) != per_row) {
    throw std::runtime_error("/" + name + ": unexpected shape");
  }
  check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, offset, nullptr, count, nullptr),
        "selection");
  const Handle mem(H5Screate_simple(rank, count, nullptr), H5Sclose, "memory space");
  // An enumeration is read with its own type (HDF5 converts enumerations only to enumerations).
  const Handle own(H5Dget_type(ds.get()), H5Tclose, "type");
  if (H5Tget_class(own.get()) == H5T_ENUM) {
    if (H5Tget_size(own.get()) != sizeof(T)) throw std::runtime_error("/" + name + ": bad type");
    memtype = own.get();
  }
  check(read_retrying(ds.get(), memtype, mem.get(), space.get(), values.data()),
        "reading /" + name);
  return values;
}

// Row `row` of a fixed-length string dataset (/runs/<c>/message), up to its padding.
std::string read_text_row(hid_t file, const std::string& name, hsize_t row) {
  const Handle ds = hdf5::open_dataset(file, name);  // not refreshed: as read_rows
  if (hdf5::rows(ds.get()) <= row) throw std::runtime_error("/" + name + " has too few rows");
  const Handle type(H5Dget_type(ds.get()), H5Tclose, "type");
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0) {
    throw std::runtime_error("/" + name + ": not a fixed-length string");
  }
  std::vector<char> text(H5Tget_size(type.get()) + 1, '\0');  // NUL-terminated whatever the pad
  const Handle space(H5Dget_space(ds.get()), H5Sclose, "dataspace");
  hsize_t offset[1] = {row}, count[1] = {1};
  check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, offset, nullptr, count, nullptr),
        "selection");
  const Handle mem(H5Screate_simple(1, count, nullptr), H5Sclose, "memory space");
  check(read_retrying(ds.get(), type.get(), mem.get(), space.get(), text.data()),
        "reading /" + name);
  return std::string(text.data());
}

// Runs `body` in a child process first: damage that HDF5 does not catch may crash it (a
// signal), which must end as an error here, not as a crash. Returns the child's InputError as
// one of ours.
template <class Body>
void survive_in_child(const std::string& path, Body body) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return body();
  const pid_t child = fork();
  if (child < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    return body();
  }
  if (child == 0) {
    close(pipe_fds[0]);
    int code = 0;
    try {
      body();
    } catch (const std::exception& err) {
      const std::string message = err.what();
      const ssize_t written = write(pipe_fds[1], message.data(), message.size());
      (void)written;  // the parent reports a damaged file either way
      code = 2;
    }
    _exit(code);
  }
  close(pipe_fds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, n);
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    throw InputError(path + " is damaged: reading it crashed the HDF5 library (signal " +
                     std::to_string(WTERMSIG(status)) + ")");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    throw InputError(message.empty() ? path + " is damaged" : message);
  }
}

// Every dataset's data and every object's attributes against their checksums. Returns whether
// the attributes had checksums (files written before them have none).
bool verify_all_datasets(const std::string& path, hid_t id) {
  std::vector<std::string> datasets;
  if (hdf5::collect_dataset_paths(id, datasets) < 0) {
    throw InputError(path + " is damaged: listing its datasets failed: " + hdf5::error_detail());
  }
  for (const auto& name : datasets) verify_dataset(id, name);
  try {
    return verify_attribute_checksums(id);
  } catch (const std::exception& err) {
    throw InputError(path + " is damaged: " + err.what());
  }
}

ResultsSummary read_summary(const std::string& path, bool verify);

// The requirement columns of a file (none: a study without [requirements]), from the first
// controller's requirement_margin (every controller's has the same).
std::vector<RequirementColumn> read_requirement_columns(hid_t file,
                                                        const std::vector<std::string>& controllers) {
  std::vector<RequirementColumn> columns;
  if (controllers.empty()) return columns;
  const std::string name = "runs/" + controllers.front() + "/requirement_margin";
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return columns;
  const Handle ds = hdf5::open_dataset(file, name);
  const auto names = hdf5::get_strings(ds.get(), "columns");
  const auto units = hdf5::get_strings(ds.get(), "units");
  if (names.size() != units.size()) throw std::runtime_error(name + ": columns and units differ");
  for (std::size_t k = 0; k < names.size(); ++k) columns.push_back({names[k], units[k]});
  return columns;
}

}  // namespace

void verify_results_file(const std::string& path) {
  survive_in_child(path, [&] {
    const OpenedResults opened = open_results_for_reading(path);
    verify_all_datasets(path, opened.file.get());
  });
}

OpenedResults open_results_for_reading(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  require_regular_file(path, "a results file is one");  // HDF5 would wait forever on a FIFO
  // An SWMR reader retries a metadata read whose checksum fails (the writer may be mid-flush),
  // sleeping twice as long each time: HDF5's default of 100 attempts never ends on a damaged
  // file. 24 attempts wait about 17 ms in all.
  const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access properties");
  check(H5Pset_metadata_read_attempts(fapl.get(), 24), "metadata read attempts");
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl.get());
  if (id < 0) id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);  // not an SWMR file
  if (id < 0) {
    const std::string detail = hdf5::error_detail();
    // HDF5's signature at the start says a damaged file from one of another kind.
    throw InputError(path + (H5Fis_hdf5(path.c_str()) > 0
                                 ? ": a damaged HDF5 file: it cannot be opened (" + detail + ")"
                                 : ": not a readable HDF5 file (it has no HDF5 signature: not a "
                                   "stewartlab results file; " +
                                       detail + ")"));
  }
  OpenedResults opened{Handle(id, H5Fclose, "opening " + path), 0};
  try {
    if (!hdf5::has_attribute(id, "format")) {
      throw InputError(path +
                       ": not a stewartlab results file (an HDF5 file with no format "
                       "attribute '" +
                       kResultsFormatName + "')");
    }
    const std::string format = hdf5::get_string(id, "format");
    if (format != kResultsFormatName) {
      throw InputError(path + ": its format attribute is '" + format + "', not '" +
                       kResultsFormatName +
                       "': another program's HDF5 file, or a stewartlab results file whose root "
                       "attributes are damaged");
    }
    if (H5Aexists(id, "format_version") <= 0) throw InputError(path + ": no format_version");
    opened.format_version = static_cast<int>(hdf5::get_int64(id, "format_version"));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& err) {
    throw InputError(path + ": damaged root attributes: " + err.what());
  }
  return opened;
}

ResultsSummary read_results_summary(const std::string& path, bool verify) {
  if (verify) survive_in_child(path, [&] { read_summary(path, true); });
  return read_summary(path, false);
}

namespace {

// The file opened for reading, refused unless it is of this format version.
OpenedResults open_this_version(const std::string& path) {
  OpenedResults opened = open_results_for_reading(path);
  if (opened.format_version != kResultsFormatVersion) {
    throw InputError(path + ": results format version " + std::to_string(opened.format_version) +
                     "; this stewartlab reads version " + std::to_string(kResultsFormatVersion) +
                     " (run the study again to write one)");
  }
  return opened;
}

ResultsSummary read_summary(const std::string& path, bool verify) {
  if (verify) {
    // In a handle of its own: the metadata it caches of a running study's file would be older
    // than the trial count read below.
    const OpenedResults verified = open_this_version(path);
    verify_all_datasets(path, verified.file.get());
  }
  const OpenedResults opened = open_this_version(path);
  const hid_t id = opened.file.get();
  try {
    ResultsSummary s;
    // Counted before any other dataset's metadata is in this handle's cache, so that every
    // dataset read below has at least the rows counted (read_rows does not refresh). A file
    // being written (or left by a kill) may hold part of the next trial: whole trials are
    // those with an id row.
    const hsize_t trials = hdf5::rows(hdf5::open_dataset(id, "trials/id").get());
    const ResultsHeader header = read_results_header(opened, path);
    s.attributes_checksummed = hdf5::has_attribute(id, kAttributeChecksumName);
    s.format_version = opened.format_version;
    s.study = header.study;
    s.stewartlab_version = hdf5::get_string(id, "stewartlab_version");
    s.git_revision = hdf5::get_string(id, "git_revision");
    s.created_utc = hdf5::get_string(id, "created_utc");
    s.seed = header.seed;
    s.trials_planned = header.trials;
    s.trial_ids = read_rows<std::int64_t>(id, "trials/id", H5T_NATIVE_INT64, trials, 1);
    s.complete = static_cast<std::int64_t>(trials) == s.trials_planned;
    s.timeseries_trials =
        std::min<std::int64_t>({static_cast<std::int64_t>(trials), header.timeseries_trials,
                                static_cast<std::int64_t>(hdf5::rows(
                                    hdf5::open_dataset(id, "timeseries/trial_id").get()))});
    s.shard = header.shard;
    const toml::table config = toml::parse(header.config);
    s.crosscheck_tolerance =
        config["study"]["plant"]["crosscheck_tolerance"].value_or(CrosscheckSpec{}.tolerance);
    s.study_trials = config["study"]["trials"].value_or(std::int64_t{0});
    s.final_window = config["study"]["run"]["final_window"].value_or(0.0);
    s.requirements = header.requirements;
    for (const std::string& name : header.controllers) {
      ResultsSummary::Controller c;
      c.name = name;
      const std::string group = "runs/" + name + "/";
      c.law = hdf5::get_string(hdf5::open_group(id, "runs/" + name).get(), "law");
      c.status = read_rows<std::int8_t>(id, group + "status", H5T_NATIVE_INT8, trials, 1);
      auto read_task = [&](const char* dataset, std::vector<Vec6>& out) {
        const auto v = read_rows<double>(id, group + dataset, H5T_NATIVE_DOUBLE, trials, 6);
        for (std::size_t k = 0; k + 6 <= v.size(); k += 6) out.emplace_back(&v[k]);
      };
      read_task("itse", c.itse);
      auto largest_per_trial = [&](const char* dataset) {
        std::vector<Vec6> rows;
        read_task(dataset, rows);
        std::vector<double> largest;
        largest.reserve(rows.size());
        for (const Vec6& v : rows) largest.push_back(v.maxCoeff());
        return largest;
      };
      c.final_error = largest_per_trial("max_abs_error_final");
      c.peak_force = largest_per_trial("peak_force");
      read_task("crosscheck_pose_error", c.crosscheck_pose_error);
      read_task("crosscheck_force_error", c.crosscheck_force_error);
      c.wall_time = read_rows<double>(id, group + "wall_time", H5T_NATIVE_DOUBLE, trials, 1);
      if (!s.requirements.empty()) {
        const std::size_t n = s.requirements.size();
        const auto v =
            read_rows<double>(id, group + "requirement_margin", H5T_NATIVE_DOUBLE, trials, n);
        for (std::size_t k = 0; k + n <= v.size(); k += n) {
          c.requirement_margin.emplace_back(v.begin() + k, v.begin() + k + n);
        }
      }
      for (std::size_t k = 0;
           k < c.status.size() && c.first_failures.size() < ResultsSummary::kFailuresRead; ++k) {
        if (c.status[k] != static_cast<std::int8_t>(RunStatus::ok)) {
          c.first_failures.push_back({k, read_text_row(id, group + "message", k)});
        }
      }
      s.controllers.push_back(std::move(c));
    }
    return s;
  } catch (const InputError&) {
    throw;  // read_results_header's, naming the file already
  } catch (const std::exception& err) {
    throw InputError(path + ": damaged or incomplete results file: " + err.what());
  }
}

}  // namespace

ShardRecord read_shard_record(hid_t file) {
  ShardRecord r;
  if (hdf5::has_attribute(file, "shard_count")) {
    r.index = hdf5::get_int64(file, "shard_index");
    r.count = hdf5::get_int64(file, "shard_count");
  }
  return r;
}

ShardRecord read_shard_record(const std::string& path) {
  return read_shard_record(open_results_for_reading(path).file.get());
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

LegPoints read_points(hid_t file, const std::string& name) {
  const auto v = read_rows<double>(file, name, H5T_NATIVE_DOUBLE, kLegCount, 3);
  LegPoints points{};
  for (int i = 0; i < kLegCount; ++i) points[i] = Vec3(&v[3 * i]);
  return points;
}

}  // namespace

ResultsHeader read_results_header(const OpenedResults& opened, const std::string& path) {
  const hid_t id = opened.file.get();
  try {
    ResultsHeader h;
    h.study = hdf5::get_string(id, "study");
    h.config = hdf5::get_string(id, "config");
    h.seed = hdf5::get_uint64(id, "seed");
    h.trials = hdf5::get_int64(id, "trials_planned");
    h.controllers = hdf5::get_strings(id, "controllers");
    h.timeseries_trials = hdf5::get_int64(id, "timeseries_trials_planned");
    h.samples = hdf5::get_int64(hdf5::open_group(id, "timeseries").get(), "samples");
    h.model_name = hdf5::get_string(hdf5::open_group(id, "model").get(), "name");
    h.base_points = read_points(id, "model/base_points");
    h.top_points = read_points(id, "model/top_points");
    const auto stroke = read_rows<double>(id, "model/stroke", H5T_NATIVE_DOUBLE, 2, 1);
    h.stroke_min = stroke[0];
    h.stroke_max = stroke[1];
    const Handle params = hdf5::open_group(id, "trials/params");
    std::vector<std::string> names;
    check(H5Literate(params.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names),
          "listing /trials/params");
    for (const std::string& name : names) {
      const Handle ds = hdf5::open_dataset(params.get(), name);
      h.params.push_back({name, hdf5::get_string(ds.get(), "units"),
                          hdf5::get_string(ds.get(), "description"),
                          hdf5::get_string(ds.get(), "distribution")});
    }
    h.shard = read_shard_record(id);
    h.requirements = read_requirement_columns(id, h.controllers);
    return h;
  } catch (const std::exception& err) {
    throw InputError(path + ": damaged or incomplete results file: " + err.what());
  }
}

}  // namespace stewartlab

