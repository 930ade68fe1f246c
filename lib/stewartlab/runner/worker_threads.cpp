#include "worker_threads.hpp"

#include <algorithm>

namespace stewartlab {

std::string controller_holding_one_thread(const StudySpec& spec, int requested, int cores) {
  if (requested > 0 || cores <= 1) return "";
  for (const ControllerSpec& controller : spec.controllers) {
    if (controller.setup && controller.setup->one_call_at_a_time()) return controller.name;
  }
  return "";
}

int worker_threads(const StudySpec& spec, int requested, int cores) {
  if (requested > 0) return requested;
  if (!controller_holding_one_thread(spec, requested, cores).empty()) return 1;
  return std::max(cores, 1);
}

}  // namespace stewartlab
