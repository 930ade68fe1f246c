#pragma once
// What a running study tells the program that runs it (progress, a stop under way, a repaired
// file): one interface whose every method does nothing unless overridden.
#include <cstdint>
#include <string>
#include <vector>

#include "stewartlab/runner/trial_runs.hpp"

namespace stewartlab {

class StudyObserver {
 public:
  virtual ~StudyObserver() = default;
  // After each run, from a worker thread under the runner's lock (keep it short): the runs done
  // so far, those already in the file included, and the runs planned.
  virtual void run_done(const RunResult& /*run*/, std::int64_t /*runs_done*/,
                        std::int64_t /*runs_total*/) {}
  // In trial order, after each trial is written: the trials in the file and those planned.
  virtual void trial_written(const TrialOutcome& /*trial*/, std::int64_t /*trials_done*/,
                             std::int64_t /*trials_total*/) {}
  // Once, when a stop is seen, with the ids of the trials it waits for.
  virtual void stopping(const std::vector<std::int64_t>& /*running*/) {}
  // When fewer worker threads than asked for could be created (at least one was).
  virtual void thread_shortage(int /*created*/, int /*wanted*/, const std::string& /*why*/) {}
  // When --resume rebuilt a damaged results file from its journal, saying how.
  virtual void repaired(const std::string& /*how*/) {}
};

}  // namespace stewartlab
