#include "stewartlab/control/ctsmc.hpp"

#include "stewartlab/control/parameter_checks.hpp"
#include "stewartlab/control/tsm_error.hpp"

namespace stewartlab {

void CtsmcParams::validate(const std::string& where) const {
  require_positive(where, "lambda", Lambda);
  require_open_unit(where, "alpha", alpha);
  require_open_unit(where, "beta", beta);
  require_positive(where, "xi", xi);
  require_positive(where, "k1", K1);
  require_positive(where, "k2", K2);
  require_non_negative(where, "friction_hat", friction_hat);
}

Ctsmc::Ctsmc(const PlatformModel& model, const CtsmcParams& params)
    : p_(params), feedforward_(model) {}

ControlOutput Ctsmc::compute(const Measurement& m, const Reference& ref, double) {
  const TsmError t = tsm_error(m, ref, p_.Lambda, p_.alpha, p_.xi);
  feedforward_.evaluate(m);
  const Vec6 feedback = -p_.K1.cwiseProduct(t.s) - p_.K2.cwiseProduct(sig(t.s, p_.beta));
  return {feedforward_.leg_forces(t.r, t.r_dot, feedback, p_.friction_hat), t.s};
}

}  // namespace stewartlab
