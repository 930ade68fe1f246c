#pragma once
// The HDF5 results file of DESIGN.md: root attributes, /trials, /runs/<controller>/ and
// /timeseries/trial_<id>/<controller>/. Rows are appended one trial at a time (the trial's row
// and every controller's row together) and the file is flushed after each, so a file read
// mid-study or after a kill holds whole trials only; `complete` turns 1 when every trial is in.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "stewartlab/sim/theorem1.hpp"
#include "stewartlab/sim/trial.hpp"
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

constexpr int kResultsFormatVersion = 1;

struct ResultsHeader {
  std::string study;
  std::string config;  // resolved study and model, TOML
  std::uint64_t seed = 0;
  std::int64_t trials = 0;  // planned
  std::vector<std::string> controllers;
  std::vector<ParameterInfo> params;  // the columns of /trials/params
};

struct RunRecord {
  const TrialResult* result;
  TheoryBounds bounds;
};

struct TrialRecord {
  std::int64_t id = 0;
  std::uint64_t seed = 0;
  TrialParams params;           // params.recorded: one value per header column
  std::vector<RunRecord> runs;  // one per controller, in the header's order
  bool keep_timeseries = false;
};

// What a results file holds, read back (for `stewartlab info`).
struct ResultsSummary {
  std::string study, stewartlab_version, git_revision, created_utc;
  int format_version = 0;
  std::uint64_t seed = 0;
  std::int64_t trials_planned = 0;
  bool complete = false;
  std::vector<std::int64_t> trial_ids;
  std::vector<std::int64_t> timeseries_trials;  // trials whose signals are kept
  struct Controller {
    std::string name;
    std::vector<std::int8_t> status;  // per trial
    std::vector<Vec6> itse;           // per trial
    std::vector<double> wall_time;    // s, per trial
  };
  std::vector<Controller> controllers;
};

// Throws InputError when `path` is not a readable stewartlab results file.
ResultsSummary read_results_summary(const std::string& path);

class ResultsFile {
 public:
  // Creates a new file; refuses to replace an existing one unless `overwrite`.
  static ResultsFile create(const std::string& path, const ResultsHeader& header, bool overwrite);
  // Opens a file to add the missing trials; its config and controllers must equal `header`'s.
  // Rows of a trial cut short by a kill are dropped (that trial runs again).
  static ResultsFile resume(const std::string& path, const ResultsHeader& header);

  ResultsFile(ResultsFile&&) noexcept;
  ResultsFile& operator=(ResultsFile&&) noexcept;
  ~ResultsFile();

  // Ids of the trials already in the file.
  std::vector<std::int64_t> trial_ids() const;

  void append(const TrialRecord& record);
  void set_complete(bool complete);

 private:
  struct Impl;
  explicit ResultsFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace stewartlab
