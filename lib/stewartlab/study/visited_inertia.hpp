#pragma once
// Property 1 (m_low I <= M(q) <= m_high I) over the poses a study's runs visit, rather than over
// a box wider than the motion: the reference over the run and the start pose, widened by a
// margin for the tracking error. Two inertias: the nominal M0 (the plate alone, closed form,
// sampled densely) and the full plant's task inertia with its legs (Simbody, at a bounded number
// of poses: each costs an assembly). The legs only add kinetic energy, so M - M0 is positive
// semi-definite and M0's bounds lie below the full plant's.
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/nominal/inertia_bounds.hpp"
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

// Per axis, low <= q <= high (m for X, Y, Z; rad for the angles).
struct PoseRange {
  Vec6 low;
  Vec6 high;
};

// The margin added to the reference's range: 0.05 m and 0.05 rad, several times the paper
// study's errors after its initial transient (which the start pose covers).
inline const Vec6 kVisitedMargin = Vec6::Constant(0.05);

// The reference over [0, duration] (sampled every millisecond) and the start pose, widened by
// `margin` on each side.
PoseRange visited_poses(const StudySpec& spec, const Vec6& margin = kVisitedMargin);

// M0's eigenvalue range over `samples` poses drawn in the range (seeded).
InertiaBounds nominal_inertia_bounds(const PlatformModel& model, const PoseRange& range,
                                     int samples = 20000);

// The Simbody closed chain's task inertia (legs and the study's nominal payload and leg masses
// included) over `samples` reference poses evenly spaced in time, the start pose, and `samples`
// poses drawn in the range; unreachable poses are skipped.
InertiaBounds full_inertia_bounds(const PlatformModel& model, const StudySpec& spec,
                                  const PoseRange& range, int samples = 40);

}  // namespace stewartlab
