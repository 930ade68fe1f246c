#pragma once
// Inverse kinematics of the six legs and the Jacobian J with l_dot = J q_dot.
#include "stewartlab/geometry/rotation.hpp"
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// Everything inverse kinematics gives at one pose q.
struct LegKinematics {
  EulerTrig trig;       // the angles' sines and cosines
  Mat3 R;               // plate rotation, body to world
  Mat3 Q;               // Euler-rate map, w = Q theta_dot (rotation.hpp)
  LegPoints top_world;  // m, R a_i: top points relative to the plate centre, world axes
  LegPoints vector;     // m, d_i = p + R a_i - b_i, from base point to top point
  LegPoints axis;       // unit leg axes n_i = d_i / l_i
  Vec6 length;          // m, l_i = |d_i|
  Mat6 J;               // l_dot = J q_dot; row i = [n_i^T, (R a_i x n_i)^T Q]
};

// Fills `out` for pose q = [X, Y, Z, alpha, beta, gamma]. No allocation.
void leg_kinematics(const PlatformModel& model, const Vec6& q, LegKinematics& out);

// Convenience forms returning by value.
Vec6 leg_lengths(const PlatformModel& model, const Vec6& q);
Mat6 jacobian(const PlatformModel& model, const Vec6& q);

// Singularity measure: the 2-norm condition number of J (infinity when J is singular).
double condition_number(const Mat6& J);

// Whether condition_number(J) <= bound: the same decision at a fraction of the SVD's cost when J
// is well inside a bound up to about 6e6 (a Cholesky test proves it), the SVD otherwise. For checks
// made every control period.
bool condition_number_at_most(const Mat6& J, double bound);

}  // namespace stewartlab
