#include "stewartlab/control/computed_torque.hpp"

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

void ComputedTorqueParams::validate(const std::string& where) const {
  require_positive(where, "kp", kp);
  require_positive(where, "kd", kd);
  require_non_negative(where, "friction_hat", friction_hat);
}

ComputedTorque::ComputedTorque(const PlatformModel& model, const ComputedTorqueParams& params)
    : p_(params), feedforward_(model, params.model) {}

ControlOutput ComputedTorque::compute(const Measurement& m, const Reference& ref, double) {
  const Vec6 e = m.q - ref.q;
  const Vec6 e_dot = m.q_dot - ref.q_dot;
  const Vec6 q_ddot = ref.q_ddot - p_.kd.cwiseProduct(e_dot) - p_.kp.cwiseProduct(e);
  feedforward_.evaluate(m);
  // With r = q_dot' the shared form gives M0 q_ddot + C0 q_dot' + G0.
  return {feedforward_.leg_forces(m.q_dot, q_ddot, Vec6::Zero(), p_.friction_hat)};  // no s
}

}  // namespace stewartlab
