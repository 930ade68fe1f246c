#include "stewartlab/nominal/inertia_bounds.hpp"

#include <Eigen/Eigenvalues>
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
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec6 centre = 0.5 * (low + high), half_width = 0.5 * (high - low);
  InertiaBounds bounds{std::numeric_limits<double>::infinity(), 0.0, 0};
  NominalTerms terms;
  LegKinematics kin;
  for (int n = 0; n < samples; ++n) {
    Vec6 q = centre;
    for (int k = 0; k < 6; ++k) q[k] += half_width[k] * unit(rng);
    nominal_terms(model, q, Vec6::Zero(), terms, kin);
    if (workspace_violation(model, kin)) continue;
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(terms.M0, Eigen::EigenvaluesOnly);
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
