#include "stewartlab/control/robust_nonlinear.hpp"

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

void RobustNonlinearParams::validate(const std::string& where) const {
  require_positive(where, "lambda", Lambda);
  require_positive(where, "k_gain", K);
  require_non_negative(where, "friction_hat", friction_hat);
  robust.validate(where);
}

RobustNonlinear::RobustNonlinear(const PlatformModel& model, const RobustNonlinearParams& params)
    : p_(params), feedforward_(model, params.model) {}

ControlOutput RobustNonlinear::compute(const Measurement& m, const Reference& ref, double) {
  const Vec6 e = m.q - ref.q;
  const Vec6 e_dot = m.q_dot - ref.q_dot;
  const Vec6 s = e_dot + p_.Lambda.cwiseProduct(e);
  const Vec6 r = ref.q_dot - p_.Lambda.cwiseProduct(e);
  const Vec6 r_dot = ref.q_ddot - p_.Lambda.cwiseProduct(e_dot);
  feedforward_.evaluate(m);
  const Vec6 u = -p_.K.cwiseProduct(s) + robust_term(p_.robust, s, e, e_dot);
  return {feedforward_.leg_forces(r, r_dot, u, p_.friction_hat), s};
}

}  // namespace stewartlab
