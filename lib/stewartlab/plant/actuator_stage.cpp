#include "stewartlab/plant/actuator_stage.hpp"

#include <stdexcept>
#include <string>

namespace stewartlab {

ActuatorStage::ActuatorStage(const ActuatorSpec& spec)
    : spec_(spec), in_flight_(static_cast<std::size_t>(spec.delay > 0 ? spec.delay : 0),
                              Vec6::Zero()) {
  if (spec.delay < 0 || spec.delay > kMaxControlDelay) {
    throw std::invalid_argument("actuator delay must be 0 .. " + std::to_string(kMaxControlDelay) +
                                " control periods, got " + std::to_string(spec.delay));
  }
  if (!(spec.force_min <= spec.force_max)) {
    throw std::invalid_argument("actuator force limits need force_min <= force_max");
  }
}

const Vec6& ActuatorStage::deliver(const Vec6& command) {
  if (in_flight_.empty()) {
    held_ = command;
  } else {
    held_ = in_flight_[next_];  // sent `delay` periods ago
    in_flight_[next_] = command;
    next_ = (next_ + 1) % in_flight_.size();
  }
  for (int i = 0; i < kLegCount; ++i) {
    saturated_[i] = held_[i] < spec_.force_min || held_[i] > spec_.force_max;
    if (saturated_[i]) held_[i] = held_[i] < spec_.force_min ? spec_.force_min : spec_.force_max;
  }
  return held_;
}

}  // namespace stewartlab
