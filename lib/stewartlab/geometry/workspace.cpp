#include "stewartlab/geometry/workspace.hpp"

#include <sstream>

#include "stewartlab/error.hpp"

namespace stewartlab {

std::optional<std::string> stroke_violation(const PlatformModel& model, const Vec6& lengths) {
  for (int i = 0; i < kLegCount; ++i) {
    if (!(lengths[i] >= model.stroke_min && lengths[i] <= model.stroke_max)) {
      std::ostringstream msg;
      msg << "leg " << i + 1 << " length " << lengths[i] << " m is outside the stroke ["
          << model.stroke_min << ", " << model.stroke_max << "] m";
      return msg.str();
    }
  }
  return std::nullopt;
}

std::optional<std::string> workspace_violation(const PlatformModel& model, const LegKinematics& kin,
                                               double max_condition_number) {
  if (auto stroke = stroke_violation(model, kin.length)) return stroke;
  // The Cholesky test decides most poses without an SVD (a study checks thousands at start).
  if (!condition_number_at_most(kin.J, max_condition_number)) {
    std::ostringstream msg;
    msg << "the pose is singular: condition number of J is " << condition_number(kin.J)
        << " (at most " << max_condition_number << " allowed)";
    return msg.str();
  }
  return std::nullopt;
}

LegKinematics reachable_leg_kinematics(const PlatformModel& model, const Vec6& q,
                                       const std::string& context) {
  LegKinematics kin;
  leg_kinematics(model, q, kin);
  if (auto violation = workspace_violation(model, kin)) {
    throw KinematicsError(context + ": " + *violation);
  }
  return kin;
}

}  // namespace stewartlab
