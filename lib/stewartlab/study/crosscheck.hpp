#pragma once
// The fast task-space plant checks itself against the Simbody closed chain during a study: one
// run of every Nth trial is repeated on Simbody with the same controller, sensor noise and
// forces' law, and the two trajectories are compared sample by sample on the control grid.
#include <cstddef>
#include <cstdint>

#include "stewartlab/sim/signal_log.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

struct CrosscheckSpec {
  std::int64_t every = 50;  // check a run of the trials whose id is a multiple of this (0: none)
  // m for X, Y, Z and rad for the angles. The check runs Simbody with the study's integrator:
  // the default (error-controlled RK2) is about 1e-7 m from a tight reference on a calm loop,
  // but in a closed loop with friction and a switching law both plants' small integration
  // errors grow to 1e-5 .. 1e-4 m (measured: 3.5e-5 m, 1.0e-4 m with fixed 1 ms steps, against
  // 1.5e-9 m with a tight Simbody integrator), so a bound below that would blame Simbody's own
  // error on the fast plant; 1e-3 leaves it a factor ten and still catches a wrong model (a
  // missing leg mass moves the pose by centimetres). A study wanting a strict check sets a tight
  // Simbody integrator and a small tolerance.
  double tolerance = 1e-3;
};

struct CrosscheckError {
  Vec6 pose;   // max over the run of |q_fast - q_simbody| per axis (m, rad)
  Vec6 force;  // max over the run of |f_fast - f_simbody| per leg (N)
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
