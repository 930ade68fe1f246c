#include "stewartlab/control/tsm_error.hpp"

#include <cmath>

namespace stewartlab {

Vec6 sig(const Vec6& y, double gamma) {
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = std::copysign(std::pow(std::abs(y[i]), gamma), y[i]);
  return out;
}

void tsm_terms(const Vec6& e, const Vec6& e_dot, double alpha, double xi, Vec6& sig_e,
               Vec6& e_r) {
  // Below xi the gain |e|^(alpha-1), which grows without bound as e -> 0, is frozen at its
  // value at xi.
  const double gain_below_xi = alpha * std::pow(xi, alpha - 1.0);
  for (int i = 0; i < 6; ++i) {
    const double magnitude = std::abs(e[i]);
    const double power = std::pow(magnitude, alpha);
    sig_e[i] = std::copysign(power, e[i]);
    const double gain = magnitude >= xi ? alpha * power / magnitude : gain_below_xi;
    e_r[i] = e_dot[i] == 0.0 ? 0.0 : gain * e_dot[i];
  }
}

Vec6 singularity_free_rate(const Vec6& e, const Vec6& e_dot, double alpha, double xi) {
  Vec6 sig_e, e_r;
  tsm_terms(e, e_dot, alpha, xi, sig_e, e_r);
  return e_r;
}

TsmError tsm_error(const Measurement& m, const Reference& ref, const Vec6& Lambda, double alpha,
                   double xi) {
  TsmError out;
  out.e = m.q - ref.q;
  out.e_dot = m.q_dot - ref.q_dot;
  Vec6 sig_e, e_r;
  tsm_terms(out.e, out.e_dot, alpha, xi, sig_e, e_r);
  out.r = ref.q_dot - Lambda.cwiseProduct(sig_e);
  out.r_dot = ref.q_ddot - Lambda.cwiseProduct(e_r);
  out.s = m.q_dot - out.r;
  return out;
}

}  // namespace stewartlab
