#pragma once
// A computed-torque PD on the nominal model, a baseline:
//   f = J^-T (M0 (q_ddot^d - Kd e_dot - Kp e) + C0 q_dot' + G0) + f_hat_f.
// Exact linearisation for the plate alone; the legs, friction error and disturbance are left to
// the PD.
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/control/nominal_feedforward.hpp"

namespace stewartlab {

struct ComputedTorqueParams {
  Vec6 kp = Vec6::Constant(900.0);  // 1/s^2 (natural frequency 30 rad/s)
  Vec6 kd = Vec6::Constant(60.0);   // 1/s (critically damped)
  Vec6 friction_hat = Vec6::Constant(900.0);
  ControlModel model = ControlModel::plate;  // M0, C0, G0 or the full platform (legs included)

  void validate(const std::string& where) const;
};

class ComputedTorque final : public Controller {
 public:
  ComputedTorque(const PlatformModel& model, const ComputedTorqueParams& params);
  ControlOutput compute(const Measurement& m, const Reference& ref, double dt) override;

 private:
  ComputedTorqueParams p_;
  NominalFeedforward feedforward_;
};

}  // namespace stewartlab
