#pragma once
// A study's trials and their runs: a trial is one uncertainty realization, on which every
// controller of the study runs (paired comparison); each run is one closed-loop simulation.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "stewartlab/laws/theory_bounds.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/runner/study_context.hpp"
#include "stewartlab/sim/closed_loop.hpp"
#include "stewartlab/study/crosscheck.hpp"

namespace stewartlab {

// One controller's run in a trial, as the study records it: the closed-loop run, the law's
// Theorem 1 bounds for it, and the check of the task-space plant against Simbody.
struct ControllerRun {
  RunResult result;
  TheoryBounds bounds;
  CrosscheckError crosscheck;  // NaN: the run was not checked
};

// Everything one trial produced: every controller on the same realization.
struct TrialOutcome {
  std::int64_t id = 0;
  std::uint64_t seed = 0;
  TrialParams params;
  std::vector<ControllerRun> runs;  // one per controller, in the study's order
  bool keep_timeseries = false;
};

// Trial `id`'s realization: its seed, parameters and whether its signals are kept (no runs).
TrialOutcome prepare_trial(const StudySpec& spec, std::int64_t id);

// Makes a run's task-space plant in place of run_controller's own: a test seam, through which a
// fast plant with a known error (a wrong leg inertia) shows what the cross-check reports.
using TaskSpacePlantMaker =
    std::function<std::unique_ptr<Plant>(const PlatformModel&, const PlantConditions&)>;

// Runs controller `c` of the study on the prepared trial.
// `abandon`: see run_closed_loop. `task_space`: see TaskSpacePlantMaker (null: the real plant).
ControllerRun run_controller(
    const LoadedStudy& study, const StudyContext& context, const TrialOutcome& trial, std::size_t c,
    const std::atomic<bool>* abandon = nullptr, const TaskSpacePlantMaker* task_space = nullptr);

// Runs trial `id` of the study: every controller on the same realization.
TrialOutcome run_study_trial(const LoadedStudy& study, const StudyContext& context,
                             std::int64_t id);

// Where a study's runs execute, when not on this process's threads alone (MPI: on other
// processes too, mpi/mpi_study.cpp): run_study starts `slots` threads, and slot k's
// thread has run(k, trial, c, abandon) do run_controller's job.
struct RunExecutor {
  int slots = 1;
  std::function<ControllerRun(int slot, const TrialOutcome& trial, std::size_t c,
                              const std::atomic<bool>* abandon)>
      run;
};

}  // namespace stewartlab
