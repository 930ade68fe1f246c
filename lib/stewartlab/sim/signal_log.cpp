#include "stewartlab/sim/signal_log.hpp"

namespace stewartlab {

void SignalLog::reserve(std::size_t n) {
  t.reserve(n);
  for (auto* v : {&q, &q_des, &e, &qdot_meas, &force, &force_command, &s, &leg_length, &friction}) v->reserve(n);
  constraint_error.reserve(n);
  energy.reserve(n);
}

}  // namespace stewartlab
