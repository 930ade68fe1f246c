#pragma once
// A study's trials and their runs: a trial is one uncertainty realization, on which every
// controller of the study runs (paired comparison); each run is one closed-loop simulation.
#include <atomic>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "stewartlab/laws/theory_bounds.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_context.hpp"
#include "stewartlab/sim/trial.hpp"

namespace stewartlab {

// Everything one trial produced: every controller on the same realization.
struct TrialOutcome {
  std::int64_t id = 0;
  std::uint64_t seed = 0;
  TrialParams params;
  std::vector<TrialResult> runs;     // one per controller, in the study's order
  std::vector<TheoryBounds> bounds;  // likewise
  bool keep_timeseries = false;
};

// Trial `id`'s realization: its seed, parameters and whether its signals are kept (no runs).
TrialOutcome prepare_trial(const StudySpec& spec, std::int64_t id);

// Runs controller `c` of the study on the prepared trial; returns its result and bounds.
// `abandon`: see run_trial.
std::pair<TrialResult, TheoryBounds> run_controller(const LoadedStudy& study,
                                                    const StudyContext& context,
                                                    const TrialOutcome& trial, std::size_t c,
                                                    const std::atomic<bool>* abandon = nullptr);

// Runs trial `id` of the study: every controller on the same realization.
TrialOutcome run_study_trial(const LoadedStudy& study, const StudyContext& context,
                             std::int64_t id);

// Where a study's runs execute, when not on this process's threads alone (MPI: on other
// processes too, mpi/mpi_study.cpp): run_study starts `slots` threads, and slot k's
// thread has run(k, trial, c, abandon) do run_controller's job.
struct RunExecutor {
  int slots = 1;
  std::function<std::pair<TrialResult, TheoryBounds>(int slot, const TrialOutcome& trial,
                                                     std::size_t c,
                                                     const std::atomic<bool>* abandon)>
      run;
};

}  // namespace stewartlab
