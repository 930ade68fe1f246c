#pragma once
// Runs a study on one machine: runs (a trial's controllers) spread over threads (each run builds
// its own plant, so no Simbody System is shared; run_scheduler.hpp), results written to the HDF5
// file in trial order as they finish, so that the file holds the same numbers whatever the thread
// count, and a stop or a kill never loses a finished trial.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/runner/shard.hpp"
#include "stewartlab/runner/study_context.hpp"
#include "stewartlab/runner/study_observer.hpp"
#include "stewartlab/runner/trial_runs.hpp"

namespace stewartlab {

struct StudyOptions {
  std::string out;
  int threads = 0;  // 0: worker_threads.hpp (one per core; one for a Python law)
  bool resume = false;
  bool overwrite = false;
  std::optional<std::int64_t> trial;        // run this trial alone (its draws and noise), not all
  std::optional<Shard> shard;               // run this shard's trials alone (not with `trial`)
  std::optional<RunExecutor> executor;      // unset: run_controller on `threads` threads
  // Set (e.g. by SIGINT) to start no new trial: the running ones finish, for at most
  // `stop_wait` seconds, after which they are abandoned (not written).
  const std::atomic<bool>* stop = nullptr;
  double stop_wait = 30.0;  // s
  // Set (e.g. by a second SIGINT) to abandon the running trials at once.
  const std::atomic<bool>* abort = nullptr;
  // Told of progress, a stop, a thread shortage, a repair (none: nobody is told).
  StudyObserver* observer = nullptr;
  // How the messages about the file name the options (out, resume, overwrite, shard).
  OptionSpelling spelling = OptionSpelling::command_line;
};

// What run_study did; the results themselves are in the file (read_results_summary), so that
// memory does not grow with the trials.
struct StudyReport {
  std::int64_t trials_total = 0;
  std::int64_t trials_in_file = 0;
  std::int64_t trials_run = 0;  // of those in the file, the ones run now (not resumed)
  bool interrupted = false;
};

// Throws InputError when `out` cannot take the study's results: a path the writer refuses
// (output_path.hpp: not a regular file, other names, too long a name), or the study or model
// file itself. Run before the study's preparation, so that the refusal comes first.
void check_study_output(const StudySpec& spec, const std::string& out);

// The header of the study's results file: `trials` planned, of `shard` when given.
ResultsHeader results_header(const LoadedStudy& study, std::int64_t trials,
                             const std::optional<Shard>& shard);

// The record of a written trial: its realization and every controller's run (referenced).
TrialRecord trial_record(const StudySpec& spec, const TrialOutcome& outcome);

StudyReport run_study(const LoadedStudy& study, const StudyOptions& options);

}  // namespace stewartlab
