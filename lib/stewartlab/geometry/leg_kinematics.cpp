#include "stewartlab/geometry/leg_kinematics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <limits>

#include "stewartlab/geometry/rotation.hpp"

namespace stewartlab {

void leg_kinematics(const PlatformModel& model, const Vec6& q, LegKinematics& out) {
  const Vec3 p = q.head<3>();
  out.trig = EulerTrig(q[3], q[4], q[5]);
  out.R = rotation(out.trig);
  out.Q = euler_rate_map(out.trig);
  const Mat3& Q = out.Q;
  for (int i = 0; i < kLegCount; ++i) {
    out.top_world[i] = out.R * model.top_points[i];
    out.vector[i] = p + out.top_world[i] - model.base_points[i];
    out.length[i] = out.vector[i].norm();
    out.axis[i] = out.vector[i] / out.length[i];
    // l_dot_i = n_i . (p_dot + w x R a_i) = n_i . p_dot + (R a_i x n_i) . (Q theta_dot)
    out.J.block<1, 3>(i, 0) = out.axis[i].transpose();
    out.J.block<1, 3>(i, 3) = out.top_world[i].cross(out.axis[i]).transpose() * Q;
  }
}

Vec6 leg_lengths(const PlatformModel& model, const Vec6& q) {
  LegKinematics kin;
  leg_kinematics(model, q, kin);
  return kin.length;
}

Mat6 jacobian(const PlatformModel& model, const Vec6& q) {
  LegKinematics kin;
  leg_kinematics(model, q, kin);
  return kin.J;
}

double condition_number(const Mat6& J) {
  const Eigen::JacobiSVD<Mat6> svd(J);
  const double smallest = svd.singularValues()[kLegCount - 1];
  if (!(smallest > 0.0)) return std::numeric_limits<double>::infinity();
  return svd.singularValues()[0] / smallest;
}

bool condition_number_at_most(const Mat6& J, double bound) {
  // cond_2(J) = sigma_max / sigma_min with sigma_max <= ||J||_F. If J^T J - f^2 I, f =
  // 2 ||J||_F / bound, has a Cholesky factor, sigma_min > f, so cond_2(J) < bound / 2: the factor
  // 2 and the shift's floor of 1e-13 ||J||_F^2 (bounds up to about 6e6) keep the shift far above
  // the rounding of J^T J and of the factorization (about 1e-15 ||J||_F^2). Otherwise, and for a
  // J that is not finite, the SVD decides.
  const double norm_squared = J.squaredNorm();
  const double floor_squared = 4.0 * norm_squared / (bound * bound);
  if (floor_squared >= 1e-13 * norm_squared && norm_squared > 0.0) {
    Mat6 shifted = J.transpose() * J;
    shifted.diagonal().array() -= floor_squared;
    if (Eigen::LLT<Mat6>(shifted).info() == Eigen::Success) return true;
  }
  return condition_number(J) <= bound;
}

}  // namespace stewartlab
