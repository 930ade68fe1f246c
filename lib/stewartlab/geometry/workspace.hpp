#pragma once
// Whether a pose is one the platform can take: legs inside the stroke, J well conditioned.
#include <optional>
#include <string>

#include "stewartlab/geometry/leg_kinematics.hpp"

namespace stewartlab {

// Beyond this condition number of J a pose counts as singular.
constexpr double kDefaultMaxConditionNumber = 1e6;

// A description of the first violation at the pose `kin` was computed for, or nothing if the
// pose is reachable.
std::optional<std::string> workspace_violation(
    const PlatformModel& model, const LegKinematics& kin,
    double max_condition_number = kDefaultMaxConditionNumber);

// Leg kinematics at q; throws KinematicsError "<context>: <violation>" when q is not reachable.
LegKinematics reachable_leg_kinematics(const PlatformModel& model, const Vec6& q,
                                       const std::string& context);

// The same for six leg lengths alone (the stroke check).
std::optional<std::string> stroke_violation(const PlatformModel& model, const Vec6& lengths);

}  // namespace stewartlab
