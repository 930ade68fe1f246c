#pragma once
// The fast task-space plant checks itself against the Simbody closed chain during a study: one
// run of every Nth trial is repeated on Simbody with the same controller, sensor noise and
// forces' law, and the two trajectories are compared sample by sample on the control grid.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "stewartlab/sim/signal_log.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

struct CrosscheckSpec {
  std::int64_t every = 50;  // check a run of the trials whose id is a multiple of this (0: none)
  // m for X, Y, Z and rad for the angles. The check runs Simbody with the study's integrator,
  // whose default keeps the paper study's closed loops (friction, switching laws, the 0.25 m
  // start) within 1e-6 m and 1e-6 rad of a tight reference, and the task-space plant is within
  // about 3e-8 of it there (docs/validation/simbody-accuracy.md): the sum of the two errors is
  // about 1e-6, so this bound leaves a factor five for Simbody's own error and reports a fast
  // plant 1e-5 m off (tests/study/crosscheck_test.cpp injects one). A study that loosens the
  // Simbody integrator loosens the check with it and should raise the tolerance.
  double tolerance = 5e-6;
};

// NaN (the default) for a run that was not checked.
struct CrosscheckError {
  // max over the run of |q_fast - q_simbody| per axis (m, rad)
  Vec6 pose = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
  // max over the run of |f_fast - f_simbody| per leg (N)
  Vec6 force = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
};

// Whether the run of controller `c` (of `controllers`) in trial `id` is checked. Only a study on
// the task-space plant checks itself. A checked trial repeats one of its runs, the controllers
// in turn (trial 0 the first, trial N the second, ...): the check is of the plant, so it samples
// the draws and the motions the laws make, at a cost that does not grow with the controller
// count (a Simbody run costs about 30 fast ones, docs/validation/performance.md).
bool crosscheck_run(const CrosscheckSpec& spec, bool task_space_plant, std::int64_t id,
                    std::size_t c, std::size_t controllers);

// The largest discrepancies between two runs logged at every control period. A run that ends
// earlier than the other disagrees with it: its discrepancies are infinite.
CrosscheckError compare_runs(const SignalLog& fast, const SignalLog& reference);

// Whether a checked run's pose discrepancy is above the tolerance (NaN: unchecked, never).
bool crosscheck_exceeds(const Vec6& pose_error, double tolerance);

}  // namespace stewartlab
