#pragma once
// The robust nonlinear law of literature [10], the paper's eq. (12):
//   f = J^-T (M0 r~_dot' + C0 r~' + G0 + J^T f_hat_f - K~ s~') + J^-T v~
// with the linear sliding surface s~' = e_dot' + Lambda~ e', r~' = q_dot^d - Lambda~ e',
// r~_dot' = q_ddot^d - Lambda~ e_dot', and the same robust term v as eq. (11).
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/control/nominal_feedforward.hpp"
#include "stewartlab/control/robust_term.hpp"

namespace stewartlab {

struct RobustNonlinearParams {
  Vec6 Lambda = Vec6::Ones();                 // diag of Lambda~
  Vec6 K = Vec6::Constant(10000.0);           // diag of K~
  RobustTermParams robust;                    // v~: rho(e, e_dot), k, epsilon
  Vec6 friction_hat = Vec6::Constant(900.0);  // N, a_hat_f per leg
  ControlModel model = ControlModel::plate;   // M0, C0, G0 (the paper's) or the full platform

  void validate(const std::string& where) const;
};

class RobustNonlinear final : public Controller {
 public:
  RobustNonlinear(const PlatformModel& model, const RobustNonlinearParams& params);
  ControlOutput compute(const Measurement& m, const Reference& ref, double dt) override;

 private:
  RobustNonlinearParams p_;
  NominalFeedforward feedforward_;
};

}  // namespace stewartlab
