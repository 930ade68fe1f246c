#pragma once
// What stands between a controller's command and the force the actuators hold: a transport delay
// of whole control periods (plant.control_delay), then the actuators' force limits
// (plant.force_limit). Both are off by default, and then the command is held as it is, bit for
// bit. The closed loop (sim/closed_loop.cpp) passes every command through one ActuatorStage on its
// way to Plant::set_actuator_forces, so the Simbody, task-space and plate plants share this one
// piece of code; a stage belongs to one run (it holds the commands in flight).
#include <cstddef>
#include <limits>
#include <vector>

#include "stewartlab/types.hpp"

namespace stewartlab {

// The most control periods of delay a run may have (at 1 kHz, 10 s of commands in flight).
constexpr int kMaxControlDelay = 10000;

struct ActuatorSpec {
  // N, the smallest and largest force every actuator delivers (positive extends).
  double force_min = -std::numeric_limits<double>::infinity();
  double force_max = std::numeric_limits<double>::infinity();
  int delay = 0;  // control periods from a command to the force it becomes, 0 .. kMaxControlDelay
};

// Which legs' forces are held at a limit.
using LegMask = Eigen::Array<bool, kLegCount, 1>;

class ActuatorStage {
 public:
  // Throws std::invalid_argument for a delay outside 0 .. kMaxControlDelay or force_min >
  // force_max (the study reader refuses both first, naming the key).
  explicit ActuatorStage(const ActuatorSpec& spec);

  // The force to hold over the next control period, given this period's command: the command of
  // `delay` periods ago (zero before the first one arrives, as a plant holds after reset, and as
  // Simulink's delay blocks start), clipped to [force_min, force_max].
  const Vec6& deliver(const Vec6& command);

  // The legs whose last delivered force was clipped.
  const LegMask& saturated() const { return saturated_; }

 private:
  ActuatorSpec spec_;
  std::vector<Vec6> in_flight_;  // the last `delay` commands, a ring (oldest at next_)
  std::size_t next_ = 0;
  Vec6 held_ = Vec6::Zero();
  LegMask saturated_ = LegMask::Constant(false);
};

}  // namespace stewartlab
