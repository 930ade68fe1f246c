#include "stewartlab/control/leg_pid.hpp"

#include <cmath>

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

double LegPidParams::demo_preload(const PlatformModel& model) {
  const double g = model.gravity.norm();
  return (model.upper_leg.mass + model.lower_leg.mass + 1.3 * model.plate.mass / 6.0) * g;
}

void LegPidParams::validate(const std::string& where) const {
  require_non_negative(where, "kp", kp);
  require_positive(where, "ki", ki);
  require_non_negative(where, "kd", kd);
  if (!std::isfinite(preload)) fail_parameter(where, "preload", preload, "must be finite");
}

LegPid::LegPid(const PlatformModel& model, const LegPidParams& params) : model_(model), p_(params) {
  reset(0.0);
}

void LegPid::reset(double) { integral_.setConstant(p_.preload / p_.ki); }

ControlOutput LegPid::compute(const Measurement& m, const Reference& ref, double dt) {
  leg_kinematics(model_, m.q, measured_);
  leg_kinematics(model_, ref.q, desired_);
  const Vec6 e = desired_.length - measured_.length;
  const Vec6 e_dot = desired_.J * ref.q_dot - measured_.J * m.q_dot;
  integral_ += e * dt;
  return {p_.kp * e + p_.ki * integral_ + p_.kd * e_dot};  // no s
}

}  // namespace stewartlab
