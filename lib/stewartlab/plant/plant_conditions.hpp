#pragma once
// What the plant has and the controller does not know (the paper's uncertainty), set per run:
// actuator friction, external leg force pulses, a payload on the plate, scaled leg inertia.
#include <cmath>

#include "stewartlab/types.hpp"

namespace stewartlab {

// Friction at each prismatic joint, opposing the motion: Coulomb's f_f,i = a_f,i sign(l_dot_i)
// (the paper's) plus a viscous b_i l_dot_i. With smoothing_velocity v_s > 0, sign(v) is
// replaced by tanh(v / v_s), which keeps the plant's right-hand side smooth for the
// integrator; v_s = 0 is the paper's literal sign().
struct ActuatorFriction {
  Vec6 coulomb = Vec6::Zero();      // N, a_f,i per leg
  Vec6 viscous = Vec6::Zero();      // N s/m, b_i per leg
  double smoothing_velocity = 0.0;  // m/s

  // The friction force on each leg (positive extends) at leg rates `leg_rate`: -f_f,i.
  Vec6 force(const Vec6& leg_rate) const {
    Vec6 f;
    for (int i = 0; i < kLegCount; ++i) {
      const double v = leg_rate[i];
      const double direction = smoothing_velocity > 0.0 ? std::tanh(v / smoothing_velocity)
                                                        : static_cast<double>((v > 0) - (v < 0));
      f[i] = -coulomb[i] * direction - viscous[i] * v;
    }
    return f;
  }
};

// External force along each leg, f_d,i = magnitude_i for start <= t < end, else 0 (the paper:
// 15000 N on every leg for 2 <= t <= 2.1 s). It acts on the plate through J^T like f.
struct ForcePulse {
  Vec6 magnitude = Vec6::Zero();  // N, positive extends
  double start = 0.0;             // s
  double end = 0.0;               // s

  Vec6 force(double t) const { return (t >= start && t < end) ? magnitude : Vec6::Zero(); }
};

// A rigid payload fixed to the plate.
struct Payload {
  double mass = 0.0;               // kg
  Vec3 com_offset = Vec3::Zero();  // m, its mass centre in the plate frame
  Mat3 inertia = Mat3::Zero();     // kg m^2, about its own mass centre, plate axes
};

struct PlantConditions {
  ActuatorFriction friction;
  ForcePulse disturbance;
  Payload payload;
  Vec6 leg_mass_scale = Vec6::Ones();  // per leg: multiplies its parts' mass and inertia
};

}  // namespace stewartlab
