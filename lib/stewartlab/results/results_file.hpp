#pragma once
// The HDF5 results file, format version 2 (docs/results-format.md is its reference).
//
// Crash safety: the file is written in HDF5's single-writer/multiple-reader (SWMR) mode. Every
// group, dataset and attribute is created before writing starts; then each trial appends one
// row to every row dataset (the trial's /trials/id row last, after a flush), so that a reader,
// or the file left by a kill -9, holds whole trials plus at most a part of the next one, which
// readers ignore (they count trials by /trials/id). Every dataset carries a Fletcher-32
// checksum. One writer per file (writer_lock.hpp). A new file, a replaced one (--overwrite) and
// a resumed one are written as "F.h5.tmp" and renamed onto F.h5: a new one when its header is
// in, a replaced one when its first trial is in (the old file stays whole until then), a
// resumed one (the old file's whole trials copied into it) when its first trial of its own is in
// or it is closed: a resume refused after it began (a search's, whose recorded draws are not its
// own) leaves the old file and its journal byte for byte as they were.
//
// Beside the file, a journal of its finished trials (trial_journal.hpp, "F.h5.journal") gets
// each trial once it is flushed: a kill inside one of HDF5's metadata flushes can tear the file,
// never the journal's earlier records, and resume() rebuilds a damaged file from it. A complete
// file closed cleanly has no journal.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "stewartlab/config/option_spelling.hpp"
#include "stewartlab/laws/theory_bounds.hpp"
#include "stewartlab/plant/plant_conditions.hpp"
#include "stewartlab/sim/closed_loop.hpp"
#include "stewartlab/study/crosscheck.hpp"
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

constexpr int kResultsFormatVersion = 2;

// Which shard of a study a file holds (study --shard I/N; runner/shard.hpp): root attributes
// shard_index (I) and shard_count (N), absent (count 0 here) in a file of the whole study.
struct ShardRecord {
  std::int64_t index = 0;
  std::int64_t count = 0;
};

struct OpenedResults;

// A column of /runs/<c>/requirement_margin and requirement_pass: a study's requirement
// (sim/requirement.hpp), by name, and its margin's units.
struct RequirementColumn {
  std::string name, units;
};

struct ResultsHeader {
  std::string study;
  std::string config;  // resolved study and model, TOML ([study.controllers.<name>] tables)
  std::uint64_t seed = 0;
  std::int64_t trials = 0;               // planned
  std::vector<std::string> controllers;  // in the study file's order
  std::int64_t timeseries_trials = 0;    // the first this many trials keep their signals
  std::int64_t samples = 0;              // signal samples of a run that reaches its end
  // The model's geometry, for plotting and animation without the model file.
  std::string model_name;
  LegPoints base_points{};
  LegPoints top_points{};
  double stroke_min = 0.0, stroke_max = 0.0;  // m
  std::vector<ParameterInfo> params;  // the columns of /trials/params
  ShardRecord shard;                  // the trials' shard (a shard's file: trials of it only)
  // The study's [requirements]: none, and the file has no requirement datasets.
  std::vector<RequirementColumn> requirements;
};

struct RunRecord {
  const RunResult* result;
  TheoryBounds bounds;
  CrosscheckError crosscheck;  // NaN: not checked
};

struct TrialRecord {
  std::int64_t id = 0;
  std::uint64_t seed = 0;
  TrialParams params;           // params.recorded: one value per header column
  ForcePulse disturbance;       // the trial's force pulse (stored as a signal with the others)
  std::vector<RunRecord> runs;  // one per controller, in the header's order
  bool keep_timeseries = false;
};

// A run of a trial the file holds, read back into what its RunRecord was made from.
struct RecordedRun {
  RunResult result;  // status, message, metrics, requirement margins and wall time; no signals
  TheoryBounds bounds;  // the stored values (`available`, which the file does not keep: false)
  CrosscheckError crosscheck;
};

// A trial the file holds, read back (its signals aside): what a search's resume takes instead
// of running the trial again (search/worst_case_search.cpp).
struct RecordedTrial {
  std::int64_t id = 0;
  std::uint64_t seed = 0;
  std::vector<double> params;     // one per ResultsHeader::params column (TrialParams::recorded)
  std::vector<RecordedRun> runs;  // one per controller, in the header's order
};

// What a results file holds, read back (for the summary of `stewartlab info` and `study`),
// after verifying every dataset's checksum. Per-trial vectors have one entry per whole trial,
// in the file's row order (row k is trial trial_ids[k]).
struct ResultsSummary {
  std::string study, stewartlab_version, git_revision, created_utc;
  int format_version = 0;
  bool attributes_checksummed = false;  // false: a file written before attribute checksums
  std::uint64_t seed = 0;
  std::int64_t trials_planned = 0;
  std::int64_t study_trials = 0;        // the study's `trials` (a shard or one replayed trial
                                        // plans fewer)
  ShardRecord shard;                    // count 0: not a shard's file
  double final_window = 0.0;            // s: run.final_window, of the "final" metrics
  bool complete = false;                // every planned trial is in
  std::vector<std::int64_t> trial_ids;  // whole trials
  std::int64_t timeseries_trials = 0;   // of those, how many keep their signals
  // The messages read per controller: its first failed runs (the summary lists as many).
  static constexpr std::size_t kFailuresRead = 10;
  struct FailedRun {
    std::size_t row = 0;  // of trial_ids
    std::string message;  // why it ended early
  };
  struct Controller {
    std::string name, law;
    std::vector<std::int8_t> status;  // per trial
    std::vector<Vec6> itse;           // per trial
    std::vector<double> final_error;  // m, rad per trial: max |e| over the final window and axes
    std::vector<double> peak_force;   // N per trial: max |actuator force| over the legs
    std::vector<double> wall_time;    // s, per trial
    // Per trial, one margin per requirement (ResultsSummary::requirements; -inf: a run cut
    // short).
    std::vector<std::vector<double>> requirement_margin;
    std::vector<FailedRun> first_failures;  // at most kFailuresRead, in row order
    // Per trial: the check against Simbody of a task-space study (NaN: not checked).
    std::vector<Vec6> crosscheck_pose_error;   // m, rad
    std::vector<Vec6> crosscheck_force_error;  // N
  };
  double crosscheck_tolerance = 0.0;  // m, rad: plant.crosscheck_tolerance of the study
  std::vector<RequirementColumn> requirements;  // the study's, in its order
  std::vector<Controller> controllers;  // in the study file's order
};

// Throws InputError when `path` is not a readable stewartlab results file of this format
// version, or when a dataset is damaged (naming it). `verify`: read every dataset first, in a
// child process (so that damage HDF5 does not catch cannot crash this one); the writer of a
// file it has just closed may skip that (an MPI rank should not fork).
ResultsSummary read_results_summary(const std::string& path, bool verify = true);

// The shard the results file at `path` holds (count 0: the whole study); throws InputError when
// it is not a readable results file.
ShardRecord read_shard_record(const std::string& path);

// For a program's first lines, before any HDF5 call: HDF5's exit handler closes the files a
// program left open, and it crashes on one whose write failed (a full disk: HDF5 1.10 under
// SWMR, a segmentation fault after the error was reported). ResultsFile closes every file it
// opens; a failed one keeps its finished trials (and its journal), so it need not be closed
// again. Not for a process that shares HDF5 with other code (Python's h5py), whose files
// would then not be flushed at exit.
void skip_hdf5_cleanup_at_exit();

// ResultsFile::create's refusals, made before anything is written: InputError when `path`, or
// its journal, exists and `overwrite` is not set (naming the writer that holds it, if one
// does), with create's arguments. For a caller that must know before its own work starts, as
// run_study(processes=N) before its shards run.
void check_results_may_be_created(const std::string& path, bool overwrite,
                                  OptionSpelling spelling, bool resumable = true);

class ResultsFile {
 public:
  // Starts a new file; refuses to replace an existing one unless `overwrite` (`resumable`: the
  // refusal may point at --resume, which a merge does not have). Refuses (InputError) a path
  // that is not a regular file or has other names (output_path.hpp); a symbolic link is
  // followed: the file is written at its target. Every name below is the followed one. The
  // messages, these and resume()'s, name the caller's options as `spelling` spells them
  // ("--overwrite" or "overwrite=True").
  static ResultsFile create(const std::string& path, const ResultsHeader& header, bool overwrite,
                            OptionSpelling spelling, bool resumable = true);
  // Continues a file (also one left by a kill): its config must equal `header`'s. Its whole
  // trials are copied into a fresh file that replaces it at the first append() or at close()
  // (dropped before either, it replaces nothing); a trial cut short runs again. A file
  // that is damaged (or missing) is rebuilt from its journal, whose config must equal too (its
  // records repaired as usable_journal_trials says: never a file with a gap in its ids).
  static ResultsFile resume(const std::string& path, const ResultsHeader& header,
                            OptionSpelling spelling);

  ResultsFile(ResultsFile&&) noexcept;
  ResultsFile& operator=(ResultsFile&&) noexcept;
  // Closes; an --overwrite or a resume whose first trial never came leaves the old file (a
  // resume: unless close() was called).
  ~ResultsFile();

  // Ids of the trials in the file.
  std::vector<std::int64_t> trial_ids() const;
  // After resume(): how a damaged file was rebuilt from its journal (empty when it was not).
  const std::string& repair() const;
  // The trials in the file (after resume(): those it kept), in row order, read back.
  std::vector<RecordedTrial> recorded_trials() const;

  // Appends a trial (ids in order). A failure (full disk) throws naming the file and the
  // system's reason; the trials before it stay readable.
  void append(const TrialRecord& record);
  // Appends trial `id` copied from another results file of the same layout (`stewartlab
  // merge`): its rows `row` and, when it keeps signals, `timeseries_row` (else negative).
  void append_copy(const OpenedResults& source, std::int64_t id, std::int64_t row,
                   std::int64_t timeseries_row);
  // Closes the file, reporting a failure.
  void close();
  // Closes the file and removes what this writer put on its path (the file and its journal),
  // still holding the lock: for a writer stopped part way whose file cannot be continued (a
  // merge). Returns whether anything was removed (false: the path was never replaced, so an old
  // file there is as it was).
  bool discard();

  struct Impl;  // opaque (results_file.cpp)

 private:
  explicit ResultsFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace stewartlab
