#include "stewartlab/sim/theorem1.hpp"

#include <cmath>

namespace stewartlab {
namespace {

// eq. (27): Delta^2 = m_high eps / (2 m_low k_min (1 + N)) with N = Delta^(beta - 1), i.e.
// Delta^2 + Delta^(beta + 1) = m_high eps / (2 m_low k_min): increasing in Delta, so bisection.
double tsm_delta(double rhs, double beta) {
  double lo = 0.0, hi = std::max(1.0, std::sqrt(rhs));
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * mid + std::pow(mid, beta + 1.0) < rhs ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The epsilon of the proof's (24), V_dot <= -a3 + epsilon / 4. With the boundary-layer form
// the same step gives -rho ||s||^2 / phi + rho ||s|| <= rho phi / 4, so epsilon becomes rho phi,
// with rho at zero error (rho0): near the residual set the errors are small.
double proof_epsilon(const RobustTermParams& p) {
  return p.switching == RobustSwitch::boundary_layer ? p.rho.rho0 * p.phi : p.epsilon;
}

}  // namespace

TheoryBounds theory_bounds(const LawParams& law, double m_low, double m_high,
                           double s_initial_norm) {
  TheoryBounds b;
  if (const auto* p = std::get_if<TsmcPrototypeParams>(&law)) {
    const double eps = proof_epsilon(p->robust);
    const TsmGains& g = p->tsm;
    const double k_min = std::min(g.K1.minCoeff(), g.K2.minCoeff());
    b.delta = tsm_delta(m_high * eps / (2.0 * m_low * k_min), g.beta);
    const double N = std::pow(b.delta, g.beta - 1.0);
    for (int i = 0; i < 6; ++i) b.e_bound[i] = std::pow(b.delta / g.Lambda[i], 1.0 / g.alpha);
    b.e_dot_bound = 2.0 * b.delta;
    b.t1 = (2.0 / eps) *
           (m_high * s_initial_norm * s_initial_norm - m_low * eps / (2.0 * k_min * (1.0 + N)));
    b.available = true;
  } else if (const auto* p = std::get_if<RobustNonlinearParams>(&law)) {
    const double eps = proof_epsilon(p->robust);
    const double k_min = p->K.minCoeff();
    b.delta = std::sqrt(m_high * eps / (4.0 * m_low * k_min));
    for (int i = 0; i < 6; ++i) b.e_bound[i] = b.delta / p->Lambda[i];
    b.e_dot_bound = 2.0 * b.delta;
    b.t1 = (2.0 / eps) * (m_high * s_initial_norm * s_initial_norm - m_low * eps / (4.0 * k_min));
    b.available = true;
  }
  return b;
}

}  // namespace stewartlab
