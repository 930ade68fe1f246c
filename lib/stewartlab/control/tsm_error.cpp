#include "stewartlab/control/tsm_error.hpp"

#include <cmath>

namespace stewartlab {

Vec6 sig(const Vec6& y, double gamma) {
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = std::copysign(std::pow(std::abs(y[i]), gamma), y[i]);
  return out;
}

Vec6 singularity_free_rate(const Vec6& e, const Vec6& e_dot, double alpha, double xi) {
  Vec6 e_r;
  for (int i = 0; i < 6; ++i) {
    if (e_dot[i] == 0.0) {
      e_r[i] = 0.0;
    } else {
      // Below xi the gain |e|^(alpha-1), which grows without bound as e -> 0, is frozen.
      const double magnitude = std::max(std::abs(e[i]), xi);
      e_r[i] = alpha * std::pow(magnitude, alpha - 1.0) * e_dot[i];
    }
  }
  return e_r;
}

TsmError tsm_error(const Measurement& m, const Reference& ref, const Vec6& Lambda, double alpha,
                   double xi) {
  TsmError out;
  out.e = m.q - ref.q;
  out.e_dot = m.q_dot - ref.q_dot;
  out.r = ref.q_dot - Lambda.cwiseProduct(sig(out.e, alpha));
  out.r_dot = ref.q_ddot - Lambda.cwiseProduct(singularity_free_rate(out.e, out.e_dot, alpha, xi));
  out.s = m.q_dot - out.r;
  return out;
}

}  // namespace stewartlab
