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
#include "stewartlab/control/tsm_error.hpp"

namespace stewartlab {

struct CtsmcParams {
  TsmGains tsm;  // K1, K2 are K_CTSMC1, K_CTSMC2
  Vec6 friction_hat = Vec6::Constant(900.0);
  ControlModel model = ControlModel::plate;  // M0, C0, G0 (the paper's) or the full platform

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
