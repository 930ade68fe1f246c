#include "stewartlab/control/tsmc_prototype.hpp"

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

void TsmcPrototypeParams::validate(const std::string& where) const {
  tsm.validate(where);
  require_non_negative(where, "friction_hat", friction_hat);
  robust.validate(where);
}

TsmcPrototype::TsmcPrototype(const PlatformModel& model, const TsmcPrototypeParams& params)
    : p_(params), feedforward_(model, params.model) {}

ControlOutput TsmcPrototype::compute(const Measurement& m, const Reference& ref, double) {
  const TsmError t = tsm_error(m, ref, p_.tsm);
  feedforward_.evaluate(m);
  const Vec6 v = robust_term(p_.robust, t.s, t.e, t.e_dot);
  return {feedforward_.leg_forces(t.r, t.r_dot, tsm_feedback(p_.tsm, t.s) + v, p_.friction_hat),
          t.s};
}

}  // namespace stewartlab
