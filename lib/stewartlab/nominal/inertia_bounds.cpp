#include "stewartlab/nominal/inertia_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <random>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"

namespace stewartlab {

InertiaBounds inertia_bounds(const PlatformModel& model, const WorkspaceBox& box, int samples,
                             std::uint64_t seed) {
  return inertia_bounds(model, model.home_pose - box.half_width, model.home_pose + box.half_width,
                        samples, seed);
}

InertiaBounds inertia_bounds(const PlatformModel& model, const Vec6& low, const Vec6& high,
                             int samples, std::uint64_t seed) {
  NominalTerms terms;
  LegKinematics kin;
  return inertia_bounds_at(model, sample_poses(low, high, samples, seed), [&](const Vec6& q) {
    nominal_terms(model, q, Vec6::Zero(), terms, kin);
    return terms.M0;
  });
}

std::vector<Vec6> sample_poses(const Vec6& low, const Vec6& high, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec6 centre = 0.5 * (low + high), half_width = 0.5 * (high - low);
  std::vector<Vec6> poses(static_cast<std::size_t>(std::max(samples, 0)), centre);
  for (Vec6& q : poses) {
    for (int k = 0; k < 6; ++k) q[k] += half_width[k] * unit(rng);
  }
  return poses;
}

InertiaBounds inertia_bounds_at(const PlatformModel& model, const std::vector<Vec6>& poses,
                                const std::function<Mat6(const Vec6&)>& inertia) {
  InertiaBounds bounds{std::numeric_limits<double>::infinity(), 0.0, 0};
  LegKinematics kin;
  for (const Vec6& q : poses) {
    leg_kinematics(model, q, kin);
    if (workspace_violation(model, kin)) continue;
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(inertia(q), Eigen::EigenvaluesOnly);
    bounds.m_low = std::min(bounds.m_low, eig.eigenvalues()[0]);
    bounds.m_high = std::max(bounds.m_high, eig.eigenvalues()[5]);
    ++bounds.poses;
  }
  if (bounds.poses == 0) {
    throw KinematicsError("inertia bounds: none of the sampled poses is reachable");
  }
  return bounds;
}

}  // namespace stewartlab
