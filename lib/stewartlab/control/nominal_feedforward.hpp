#pragma once
// The model-based part that eq. (11), (12) and (13) share:
//   f = J^-T (M0 r_dot + C0 r + G0 + u) + f_hat_f,   f_hat_f,i = a_hat_f,i sign(l_dot'_i)
// with M0, C0, G0, J at the measured state (q', q_dot'), l_dot' = J q_dot', and u the law's own
// task-space feedback (-K s ... + v). Holds its scratch so that evaluation does not allocate.
// With ControlModel::full the law knows the whole platform: M, C, G of full_terms (plate and
// the model's twelve leg parts, no payload, legs unscaled) take the place of M0, C0, G0.
#include <Eigen/LU>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "stewartlab/plant/task_space_terms.hpp"

namespace stewartlab {

// Which model a model-based law computes with: the paper's plate alone (M0, C0, G0) or the
// whole platform with its legs (full_terms).
enum class ControlModel { plate, full };

class NominalFeedforward {
 public:
  explicit NominalFeedforward(const PlatformModel& model,
                              ControlModel control_model = ControlModel::plate);

  // Evaluates the model terms at the measurement; call before leg_forces(). With
  // ControlModel::full, terms() holds the whole platform's M, C, G in M0, C0, G0's places.
  void evaluate(const Measurement& m);
  const NominalTerms& terms() const { return terms_; }

  // Leg forces for command vector (r, r_dot), task feedback u and nominal friction a_hat.
  Vec6 leg_forces(const Vec6& r, const Vec6& r_dot, const Vec6& u, const Vec6& friction_hat);

 private:
  const PlatformModel* model_;
  ControlModel control_model_;
  LegPoints universal_axes_;  // for full_terms
  FullTerms full_;
  LegKinematics kin_;
  NominalTerms terms_;
  Vec6 leg_rate_ = Vec6::Zero();
  Eigen::PartialPivLU<Mat6> JT_lu_;
};

}  // namespace stewartlab
