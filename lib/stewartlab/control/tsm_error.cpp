#include "stewartlab/control/tsm_error.hpp"

#include <cmath>

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

void TsmGains::validate(const std::string& where) const {
  require_positive(where, "lambda", Lambda);
  require_open_unit(where, "alpha", alpha);
  require_open_unit(where, "beta", beta);
  require_positive(where, "xi", xi);
  require_positive(where, "k1", K1);
  require_positive(where, "k2", K2);
}

Vec6 sig(const Vec6& y, double gamma) {
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = std::copysign(std::pow(std::abs(y[i]), gamma), y[i]);
  return out;
}

void tsm_terms(const Vec6& e, const Vec6& e_dot, double alpha, double xi, Vec6& sig_e, Vec6& e_r) {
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

TsmError tsm_error(const Measurement& m, const Reference& ref, const TsmGains& gains) {
  TsmError out;
  out.e = m.q - ref.q;
  out.e_dot = m.q_dot - ref.q_dot;
  Vec6 sig_e, e_r;
  tsm_terms(out.e, out.e_dot, gains.alpha, gains.xi, sig_e, e_r);
  out.r = ref.q_dot - gains.Lambda.cwiseProduct(sig_e);
  out.r_dot = ref.q_ddot - gains.Lambda.cwiseProduct(e_r);
  out.s = m.q_dot - out.r;
  return out;
}

Vec6 tsm_feedback(const TsmGains& gains, const Vec6& s) {
  return -gains.K1.cwiseProduct(s) - gains.K2.cwiseProduct(sig(s, gains.beta));
}

}  // namespace stewartlab
