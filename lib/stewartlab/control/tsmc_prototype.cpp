#include "stewartlab/control/tsmc_prototype.hpp"

#include "stewartlab/control/parameter_checks.hpp"
#include "stewartlab/control/tsm_error.hpp"

namespace stewartlab {

void TsmcPrototypeParams::validate(const std::string& where) const {
  require_positive(where, "lambda", Lambda);
  require_open_unit(where, "alpha", alpha);
  require_open_unit(where, "beta", beta);
  require_positive(where, "xi", xi);
  require_positive(where, "k1", K1);
  require_positive(where, "k2", K2);
  require_non_negative(where, "friction_hat", friction_hat);
  robust.validate(where);
}

TsmcPrototype::TsmcPrototype(const PlatformModel& model, const TsmcPrototypeParams& params)
    : p_(params), feedforward_(model) {}

ControlOutput TsmcPrototype::compute(const Measurement& m, const Reference& ref, double) {
  const TsmError t = tsm_error(m, ref, p_.Lambda, p_.alpha, p_.xi);
  feedforward_.evaluate(m);
  const Vec6 feedback = -p_.K1.cwiseProduct(t.s) - p_.K2.cwiseProduct(sig(t.s, p_.beta));
  const Vec6 v = robust_term(p_.robust, t.s, t.e, t.e_dot);
  return {feedforward_.leg_forces(t.r, t.r_dot, feedback + v, p_.friction_hat), t.s};
}

}  // namespace stewartlab
