#include "stewartlab/sim/run_status.hpp"

#include <sstream>

#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/geometry/workspace.hpp"

namespace stewartlab {

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::ok:
      return "ok";
    case RunStatus::diverged:
      return "diverged";
    case RunStatus::singular:
      return "singular";
    case RunStatus::stroke_limit:
      return "stroke_limit";
    case RunStatus::error:
      return "error";
  }
  return "unknown";
}

std::string run_status_mapping() {
  std::string mapping;
  for (int code = 0; code <= 4; ++code) {
    if (code) mapping += ",";
    mapping += std::to_string(code) + "=" + run_status_name(static_cast<RunStatus>(code));
  }
  return mapping;
}

std::optional<Fault> detect_fault(const PlatformModel& model, const PlantState& state,
                                  const FaultLimits& limits) {
  // Called every control period: the message is built only for a fault.
  auto fault = [&](RunStatus status, auto&&... what) {
    std::ostringstream msg;
    msg << "t = " << state.t << " s: ";
    (msg << ... << what);
    return Fault{status, msg.str()};
  };
  if (!state.q.allFinite() || !state.q_dot.allFinite()) {
    return fault(RunStatus::diverged, "the plant state is not finite");
  }
  if (!(state.constraint_error <= limits.max_constraint_error)) {
    return fault(RunStatus::diverged, "constraint error ", state.constraint_error,
                 " m above the bound ", limits.max_constraint_error, " m");
  }
  if (auto stroke = stroke_violation(model, state.leg_length)) {
    return fault(RunStatus::stroke_limit, *stroke);
  }
  const Mat6 J = jacobian(model, state.q);
  if (!condition_number_at_most(J, limits.max_condition_number)) {
    return fault(RunStatus::singular, "J is ill-conditioned (condition number ",
                 condition_number(J), ")");
  }
  return std::nullopt;
}

}  // namespace stewartlab
