#pragma once
// Reference trajectories q^d(t) with their first two derivatives.
#include <memory>

#include "stewartlab/control/controller.hpp"

namespace stewartlab {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual Reference at(double t) const = 0;
};

// Per axis: q_i(t) = offset_i + amplitude_i sin(frequency_i t + phase_i); frequency in rad/s.
struct SinusoidTrajectory final : Trajectory {
  Vec6 offset = Vec6::Zero();     // m, rad
  Vec6 amplitude = Vec6::Zero();  // m, rad
  Vec6 frequency = Vec6::Zero();  // rad/s
  Vec6 phase = Vec6::Zero();      // rad

  Reference at(double t) const override;
};

// A smooth point-to-point move: quintic blend from `start` to `goal` between t0 and t1 (zero
// velocity and acceleration at both ends), holding `start` before and `goal` after.
struct PointToPointTrajectory final : Trajectory {
  Vec6 start = Vec6::Zero();
  Vec6 goal = Vec6::Zero();
  double t0 = 0.0;  // s
  double t1 = 1.0;  // s

  Reference at(double t) const override;
};

}  // namespace stewartlab
