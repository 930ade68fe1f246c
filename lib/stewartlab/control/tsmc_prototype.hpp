#pragma once
// The paper's TSMC prototype robust nonlinear law, eq. (11):
//   f = f_eq + J^-T v
//   f_eq = J^-T (M0 r_dot' + C0 r' + G0 + J^T f_hat_f - K1 s' - K2 sig(s')^beta)
// with r', r_dot', s' of eq. (8), (9) (tsm_error.hpp) and v the Lyapunov-redesign term
// (robust_term.hpp).
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/control/nominal_feedforward.hpp"
#include "stewartlab/control/robust_term.hpp"
#include "stewartlab/control/tsm_error.hpp"

namespace stewartlab {

struct TsmcPrototypeParams {
  TsmGains tsm;                               // Lambda, alpha, beta, xi, K1, K2
  RobustTermParams robust;                    // v: rho(e, e_dot), k, epsilon
  Vec6 friction_hat = Vec6::Constant(900.0);  // N, a_hat_f per leg
  ControlModel model = ControlModel::plate;   // M0, C0, G0 (the paper's) or the full platform

  void validate(const std::string& where) const;
};

class TsmcPrototype final : public Controller {
 public:
  TsmcPrototype(const PlatformModel& model, const TsmcPrototypeParams& params);
  ControlOutput compute(const Measurement& m, const Reference& ref, double dt) override;

 private:
  TsmcPrototypeParams p_;
  NominalFeedforward feedforward_;
};

}  // namespace stewartlab
