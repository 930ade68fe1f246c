#pragma once
// Forward kinematics: the pose q from six leg lengths, by Newton's method on l(q) = lengths.
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

struct ForwardKinematicsOptions {
  double tolerance = 1e-12;  // m, converged when max_i |l_i(q) - lengths_i| <= tolerance
  int max_iterations = 50;
};

struct ForwardKinematicsResult {
  Vec6 q;           // the pose found
  int iterations;   // Newton iterations taken
  double residual;  // m, max_i |l_i(q) - lengths_i| at q
};

// Newton iteration from `guess` (the home pose is a good one). Throws KinematicsError when a
// length is outside the stroke, J becomes singular on the way, or the iteration does not
// converge within the iteration budget.
ForwardKinematicsResult forward_kinematics(const PlatformModel& model, const Vec6& lengths,
                                           const Vec6& guess,
                                           const ForwardKinematicsOptions& options = {});

}  // namespace stewartlab
