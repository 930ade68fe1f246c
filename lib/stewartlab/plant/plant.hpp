#pragma once
// The plant interface that controllers and the trial runner use: a plant is reset to a state,
// given actuator forces held until the next call (zero-order hold), and advanced in time. Two
// plants implement it: the Simbody closed chain (the faithful one) and the nominal plate alone
// (for tests and checks). They report true values; sensing is separate (sensor.hpp).
#include "stewartlab/types.hpp"

namespace stewartlab {

// The plant's true state at its current time.
struct PlantState {
  double t = 0.0;                         // s
  Vec6 q = Vec6::Zero();                  // task pose (m, rad)
  Vec6 q_dot = Vec6::Zero();              // task rates (m/s, rad/s)
  Vec6 leg_length = Vec6::Zero();         // m
  Vec6 leg_rate = Vec6::Zero();           // m/s
  Vec6 actuator_force = Vec6::Zero();     // N, the held command
  Vec6 friction_force = Vec6::Zero();     // N, on the legs now (opposes leg_rate)
  Vec6 disturbance_force = Vec6::Zero();  // N, on the legs now
  double constraint_error = 0.0;          // m, largest loop-closure position error
  double energy = 0.0;                    // J, kinetic + gravitational potential
};

class Plant {
 public:
  virtual ~Plant() = default;

  // Places the plant at pose q with task rates q_dot at time 0, forces zero. Throws
  // KinematicsError when the state cannot be taken (outside the workspace).
  virtual void reset(const Vec6& q, const Vec6& q_dot) = 0;

  // Actuator forces (N, positive extends), held from now until the next call.
  virtual void set_actuator_forces(const Vec6& f) = 0;

  // Integrates to time t >= state().t. Throws std::runtime_error when integration fails;
  // state() is then the last state the plant reached.
  virtual void advance_to(double t) = 0;

  virtual const PlantState& state() const = 0;
};

}  // namespace stewartlab
