#include "stewartlab/control/ctsmc.hpp"

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

void CtsmcParams::validate(const std::string& where) const {
  tsm.validate(where);
  require_non_negative(where, "friction_hat", friction_hat);
}

Ctsmc::Ctsmc(const PlatformModel& model, const CtsmcParams& params)
    : p_(params), feedforward_(model, params.model) {}

ControlOutput Ctsmc::compute(const Measurement& m, const Reference& ref, double) {
  const TsmError t = tsm_error(m, ref, p_.tsm);
  feedforward_.evaluate(m);
  return {feedforward_.leg_forces(t.r, t.r_dot, tsm_feedback(p_.tsm, t.s), p_.friction_hat), t.s};
}

}  // namespace stewartlab
