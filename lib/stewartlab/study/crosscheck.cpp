#include "stewartlab/study/crosscheck.hpp"

#include <limits>

namespace stewartlab {

bool crosscheck_run(const CrosscheckSpec& spec, bool task_space_plant, std::int64_t id,
                    std::size_t c, std::size_t controllers) {
  if (!task_space_plant || spec.every <= 0 || id % spec.every != 0) return false;
  return static_cast<std::size_t>(id / spec.every) % controllers == c;
}

CrosscheckError compare_runs(const SignalLog& fast, const SignalLog& reference) {
  if (fast.size() != reference.size()) {
    const Vec6 inf = Vec6::Constant(std::numeric_limits<double>::infinity());
    return {inf, inf};
  }
  CrosscheckError out{Vec6::Zero(), Vec6::Zero()};
  for (std::size_t k = 0; k < fast.size(); ++k) {
    out.pose = out.pose.cwiseMax((fast.q[k] - reference.q[k]).cwiseAbs());
    out.force = out.force.cwiseMax((fast.force[k] - reference.force[k]).cwiseAbs());
  }
  return out;
}

bool crosscheck_exceeds(const Vec6& pose_error, double tolerance) {
  return (pose_error.array() > tolerance).any();
}

}  // namespace stewartlab
