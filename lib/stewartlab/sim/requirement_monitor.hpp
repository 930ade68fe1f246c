#pragma once
// The robustness margins of a run's requirements (sim/requirement.hpp), computed sample by
// sample on the control grid (every control instant, whether or not the signals are logged).
#include <vector>

#include "stewartlab/sim/requirement.hpp"

namespace stewartlab {

class RequirementMonitor {
 public:
  // `pulse_end`: the end of the run's force pulse (s), where an eventually_always window opens.
  RequirementMonitor(const std::vector<RequirementSpec>& specs, double pulse_end);

  // One control instant: the true error and the held and commanded forces.
  void add(double t, const Vec6& e, const Vec6& force, const Vec6& force_command);

  // Each requirement's margin, in `specs` order. A run that did not reach its end (`completed`
  // false) violates every requirement: -inf (its signals after the fault do not exist). So
  // does an eventually_always requirement whose window holds no control instant of the run.
  std::vector<double> finish(bool completed) const;

 private:
  struct Tracked {
    RequirementSpec spec;
    double window_start = 0.0, window_end = 0.0;  // s: `always` interval, or the F window
    Vec6 always_min;           // min over the samples in the interval, per channel index
    std::vector<Vec6> window;  // eventually_always: bound - |x| at each window sample
    Vec6 after_window_min;     // eventually_always: min of bound - |x| after the window
  };
  std::vector<Tracked> tracked_;
};

}  // namespace stewartlab
