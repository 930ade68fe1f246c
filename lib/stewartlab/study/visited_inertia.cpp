#include "stewartlab/study/visited_inertia.hpp"

#include <algorithm>
#include <cmath>

#include "stewartlab/plant/simbody_plant.hpp"

namespace stewartlab {

PoseRange visited_poses(const StudySpec& spec, const Vec6& margin) {
  PoseRange r{spec.run.start_pose, spec.run.start_pose};
  const double step = 1e-3;  // s: fine beside any reference a platform can follow
  const int steps = static_cast<int>(std::ceil(spec.run.duration / step));
  for (int k = 0; k <= steps; ++k) {
    const Vec6 q = spec.trajectory->at(std::min(k * step, spec.run.duration)).q;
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
  std::vector<Vec6> poses{spec.run.start_pose};
  for (int k = 0; k < samples; ++k) {
    poses.push_back(spec.trajectory->at(spec.run.duration * k / std::max(1, samples - 1)).q);
  }
  const std::vector<Vec6> drawn = sample_poses(range.low, range.high, samples, 1);
  poses.insert(poses.end(), drawn.begin(), drawn.end());
  return inertia_bounds_at(model, poses, [&](const Vec6& q) { return plant.task_inertia(q); });
}

}  // namespace stewartlab
