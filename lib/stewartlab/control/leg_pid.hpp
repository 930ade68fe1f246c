#pragma once
// The MathWorks demo's own controller, a baseline: a PID per leg on leg length,
//   F_i = Kp e_i + Ki int(e_i) + Kd (l_dot_ref,i - l_dot_i),   e_i = l_ref,i - l_i,
// with l_ref, l_dot_ref from inverse kinematics of the reference, l and l_dot from the measured
// pose and rates (l_dot = J(q') q_dot'). The integrator starts preloaded so that Ki int(e) equals
// `preload` (the demo: (m_upper + m_lower + 1.3 m_top / 6) g, about 3998 N per leg).
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/model/platform_model.hpp"

namespace stewartlab {

struct LegPidParams {
  double kp = 4e6;  // N/m
  double ki = 1e6;  // N/(m s)
  double kd = 1e4;  // N s/m
  double preload;   // N, initial integral force per leg

  // The demo's preload for `model`.
  static double demo_preload(const PlatformModel& model);
  void validate(const std::string& where) const;
};

class LegPid final : public Controller {
 public:
  LegPid(const PlatformModel& model, const LegPidParams& params);
  void reset(double t0) override;
  ControlOutput compute(const Measurement& m, const Reference& ref, double dt) override;

 private:
  const PlatformModel& model_;
  LegPidParams p_;
  Vec6 integral_;  // m s, int(e) per leg
  LegKinematics measured_, desired_;
};

}  // namespace stewartlab
