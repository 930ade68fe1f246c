#pragma once
// The continuous TSMC of literature [15], the paper's eq. (13): the same s', r', r_dot' as
// eq. (11), feedback only (no robust term v):
//   f = J^-T (M0 r_dot' + C0 r' + G0 + J^T f_hat_f - K1 s' - K2 sig(s')^beta).
// The paper prints J^T f_hat_f and the feedback outside J^-T, which adds task-space forces to
// leg forces; Remark 14 ("except epsilon the parameters are the same") and [15] make it eq. (11)
// without v, which is what is built here.
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/control/nominal_feedforward.hpp"

namespace stewartlab {

struct CtsmcParams {
  Vec6 Lambda = Vec6::Ones();
  double alpha = 0.6;
  double beta = 0.6;
  double xi = 1e-3;
  Vec6 K1 = Vec6::Constant(5000.0);  // diag of K_CTSMC1
  Vec6 K2 = Vec6::Constant(5000.0);  // diag of K_CTSMC2
  Vec6 friction_hat = Vec6::Constant(900.0);

  void validate(const std::string& where) const;
};

class Ctsmc final : public Controller {
 public:
  Ctsmc(const PlatformModel& model, const CtsmcParams& params);
  ControlOutput compute(const Measurement& m, const Reference& ref, double dt) override;

 private:
  CtsmcParams p_;
  NominalFeedforward feedforward_;
};

}  // namespace stewartlab
