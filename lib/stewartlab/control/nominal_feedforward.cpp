#include "stewartlab/control/nominal_feedforward.hpp"

#include "stewartlab/geometry/universal_joint.hpp"

namespace stewartlab {

NominalFeedforward::NominalFeedforward(const PlatformModel& model, ControlModel control_model)
    : model_(&model), control_model_(control_model) {
  if (control_model_ == ControlModel::full) universal_axes_ = universal_first_axes(model);
}

void NominalFeedforward::evaluate(const Measurement& m) {
  if (control_model_ == ControlModel::full) {
    full_terms(*model_, PlantConditions{}, universal_axes_, m.q, m.q_dot, full_, kin_);
    terms_.M0 = full_.M;
    terms_.C0 = full_.C;
    terms_.G0 = full_.G;
    terms_.J = full_.J;
  } else {
    nominal_terms(*model_, m.q, m.q_dot, terms_);
  }
  leg_rate_.noalias() = terms_.J * m.q_dot;
  JT_lu_.compute(terms_.J.transpose());
}

Vec6 NominalFeedforward::leg_forces(const Vec6& r, const Vec6& r_dot, const Vec6& u,
                                    const Vec6& friction_hat) {
  Vec6 task = terms_.G0 + u;
  task.noalias() += terms_.M0 * r_dot;
  task.noalias() += terms_.C0 * r;
  Vec6 f = JT_lu_.solve(task);
  for (int i = 0; i < kLegCount; ++i) {
    f[i] += friction_hat[i] * static_cast<double>((leg_rate_[i] > 0) - (leg_rate_[i] < 0));
  }
  return f;
}

}  // namespace stewartlab
