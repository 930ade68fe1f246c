#pragma once
// The controller interface: from a measurement and the reference, the six leg forces to hold over
// the next control period. Controllers own their per-run state (PID integrators) and nothing
// else; the PlatformModel they use for the nominal terms is shared and immutable.
#include <limits>
#include <memory>
#include <string>

#include "stewartlab/plant/sensor.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// The desired motion at one instant (q^d and its derivatives).
struct Reference {
  Vec6 q = Vec6::Zero();       // m, rad
  Vec6 q_dot = Vec6::Zero();   // m/s, rad/s
  Vec6 q_ddot = Vec6::Zero();  // m/s^2, rad/s^2
};

// What a control law computed, for the log: the forces and its generalized error.
struct ControlOutput {
  Vec6 force = Vec6::Zero();  // N, leg forces (positive extends)
  // The law's generalized (sliding) error; NaN for laws without one (so that no plot or metric
  // reads it as a perfect zero).
  Vec6 s = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Clears per-run state before a run starts at time t0.
  virtual void reset(double /*t0*/) {}
  // `dt` is the control period the output will be held for (s).
  virtual ControlOutput compute(const Measurement& m, const Reference& ref, double dt) = 0;
};

}  // namespace stewartlab
