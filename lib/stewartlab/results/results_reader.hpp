#pragma once
// Opening a results file for reading, shared by `info` (read_results_summary) and --resume:
// as a single-writer/multiple-reader (SWMR) reader, so that a file being written, or left by a
// writer that was killed, opens too; files of other HDF5 formats open as plain files.
#include <string>

#include "stewartlab/results/hdf5_support.hpp"
#include "stewartlab/results/results_file.hpp"

namespace stewartlab {

constexpr const char* kResultsFormatName = "stewartlab-results";

struct OpenedResults {
  hdf5::Handle file;
  int format_version = 0;
};

// Throws InputError when `path` is missing, not HDF5 or not a stewartlab results file.
OpenedResults open_results_for_reading(const std::string& path);

// Reads every dataset (verifying its checksums) in a child process, so that damage HDF5 does
// not catch ends as an InputError naming the file, never as a crash of this process.
void verify_results_file(const std::string& path);

// The shard a file holds (count 0: the whole study), from its root attributes.
ShardRecord read_shard_record(hid_t file);

// The header a file was created with (what ResultsFile::create wrote), read back so that
// `stewartlab merge` can create the file of the whole study with the shards' layout.
ResultsHeader read_results_header(const OpenedResults& opened, const std::string& path);

}  // namespace stewartlab
