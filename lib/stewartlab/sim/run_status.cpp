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
  std::ostringstream msg;
  msg << "t = " << state.t << " s: ";
  if (!state.q.allFinite() || !state.q_dot.allFinite()) {
    msg << "the plant state is not finite";
    return Fault{RunStatus::diverged, msg.str()};
  }
  if (!(state.constraint_error <= limits.max_constraint_error)) {
    msg << "constraint error " << state.constraint_error << " m above the bound "
        << limits.max_constraint_error << " m";
    return Fault{RunStatus::diverged, msg.str()};
  }
  if (auto stroke = stroke_violation(model, state.leg_length)) {
    msg << *stroke;
    return Fault{RunStatus::stroke_limit, msg.str()};
  }
  const double cond = condition_number(jacobian(model, state.q));
  if (!(cond <= limits.max_condition_number)) {
    msg << "J is ill-conditioned (condition number " << cond << ")";
    return Fault{RunStatus::singular, msg.str()};
  }
  return std::nullopt;
}

}  // namespace stewartlab
