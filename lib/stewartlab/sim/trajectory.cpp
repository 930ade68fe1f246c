#include "stewartlab/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace stewartlab {

Reference SinusoidTrajectory::at(double t) const {
  Reference ref;
  for (int i = 0; i < 6; ++i) {
    const double angle = frequency[i] * t + phase[i];
    const double w = frequency[i];
    ref.q[i] = offset[i] + amplitude[i] * std::sin(angle);
    ref.q_dot[i] = amplitude[i] * w * std::cos(angle);
    ref.q_ddot[i] = -amplitude[i] * w * w * std::sin(angle);
  }
  return ref;
}

Reference PointToPointTrajectory::at(double t) const {
  const double T = t1 - t0;
  const double tau = std::clamp((t - t0) / T, 0.0, 1.0);
  // s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives in tau.
  const double s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
  const bool moving = tau > 0.0 && tau < 1.0;
  const double ds = moving ? 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) : 0.0;
  const double dds = moving ? 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) : 0.0;
  const Vec6 delta = goal - start;
  Reference ref;
  ref.q = start + s * delta;
  ref.q_dot = (ds / T) * delta;
  ref.q_ddot = (dds / (T * T)) * delta;
  return ref;
}

}  // namespace stewartlab
