#include "stewartlab/study/visited_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/plant/simbody_plant.hpp"

namespace stewartlab {

PoseRange visited_poses(const StudySpec& spec, const Vec6& margin) {
  PoseRange r{spec.trial.start_pose, spec.trial.start_pose};
  const double step = 1e-3;  // s: fine beside any reference a platform can follow
  const int steps = static_cast<int>(std::ceil(spec.trial.duration / step));
  for (int k = 0; k <= steps; ++k) {
    const Vec6 q = spec.trajectory->at(std::min(k * step, spec.trial.duration)).q;
    r.low = r.low.cwiseMin(q);
    r.high = r.high.cwiseMax(q);
  }
  r.low -= margin;
  r.high += margin;
  return r;
}

InertiaBounds nominal_inertia_bounds(const PlatformModel& model, const PoseRange& range,
                                     int samples) {
  return inertia_bounds(model, range.low, range.high, samples, 1);
}

InertiaBounds full_inertia_bounds(const PlatformModel& model, const StudySpec& spec,
                                  const PoseRange& range, int samples) {
  const SimbodyPlant plant(model, spec.conditions, spec.integrator);
  std::vector<Vec6> poses{spec.trial.start_pose};
  for (int k = 0; k < samples; ++k) {
    poses.push_back(spec.trajectory->at(spec.trial.duration * k / std::max(1, samples - 1)).q);
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < samples; ++k) {
    Vec6 q;
    for (int i = 0; i < 6; ++i) q[i] = range.low[i] + (range.high[i] - range.low[i]) * unit(rng);
    poses.push_back(q);
  }
  InertiaBounds bounds{std::numeric_limits<double>::infinity(), 0.0, 0};
  LegKinematics kin;
  for (const Vec6& q : poses) {
    leg_kinematics(model, q, kin);
    if (workspace_violation(model, kin)) continue;
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(plant.task_inertia(q), Eigen::EigenvaluesOnly);
    bounds.m_low = std::min(bounds.m_low, eig.eigenvalues()[0]);
    bounds.m_high = std::max(bounds.m_high, eig.eigenvalues()[5]);
    ++bounds.poses;
  }
  if (bounds.poses == 0) {
    throw KinematicsError("full inertia bounds: none of the sampled poses is reachable");
  }
  return bounds;
}

}  // namespace stewartlab
