#pragma once
// The paper's Property 1: bounds m_low I < M0(q) < m_high I over a workspace, estimated by
// sampling reachable poses. Theorem 1's residual sets and settling time use them.
#include <cstdint>
#include <functional>
#include <vector>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// A box of poses around home: home +- half_width per axis (m for X, Y, Z; rad for angles).
struct WorkspaceBox {
  Vec6 half_width = (Vec6() << 0.5, 0.5, 0.5, 0.3, 0.3, 0.3).finished();
};

struct InertiaBounds {
  double m_low;   // smallest eigenvalue of M0 seen
  double m_high;  // largest eigenvalue of M0 seen
  int poses;      // reachable poses sampled
};

// Samples `samples` poses uniformly in the box (seeded, reproducible), keeps the reachable ones
// (legs within stroke, J well conditioned) and returns the eigenvalue range of M0 over them.
InertiaBounds inertia_bounds(const PlatformModel& model, const WorkspaceBox& box, int samples,
                             std::uint64_t seed);

// The same over the box low <= q <= high (per axis; m for X, Y, Z; rad for angles).
InertiaBounds inertia_bounds(const PlatformModel& model, const Vec6& low, const Vec6& high,
                             int samples, std::uint64_t seed);

// `samples` poses drawn uniformly in the box low <= q <= high (seeded, reproducible).
std::vector<Vec6> sample_poses(const Vec6& low, const Vec6& high, int samples, std::uint64_t seed);

// The eigenvalue range of `inertia(q)` over the reachable ones among `poses` (legs within
// stroke, J well conditioned); throws KinematicsError when none is reachable.
InertiaBounds inertia_bounds_at(const PlatformModel& model, const std::vector<Vec6>& poses,
                                const std::function<Mat6(const Vec6&)>& inertia);

}  // namespace stewartlab
