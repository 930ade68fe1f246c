// The paper's TSMC prototype (control/tsmc_prototype.hpp) as a study law, with Theorem 1's bounds:
// Delta of eq. (27), with N = ||s||^(beta-1) taken at ||s|| = Delta (the residual set's edge),
// the error bounds of eq. (30), (31) and the settling time t1 of eq. (26).
#include <cmath>

#include "stewartlab/control/tsmc_prototype.hpp"
#include "stewartlab/config/toml_vec6.hpp"
#include "stewartlab/laws/builtin_laws.hpp"
#include "stewartlab/laws/shared_law_tables.hpp"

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

class TsmcPrototypeSetup final : public ControllerSetup<TsmcPrototype, TsmcPrototypeParams> {
 public:
  using ControllerSetup::ControllerSetup;

  TheoryBounds bounds(double m_low, double m_high, double s_initial_norm) const override {
    TheoryBounds b;
    const double eps = params.robust.proof_epsilon();
    const TsmGains& g = params.tsm;
    const double k_min = std::min(g.K1.minCoeff(), g.K2.minCoeff());
    b.delta = tsm_delta(m_high * eps / (2.0 * m_low * k_min), g.beta);
    const double N = std::pow(b.delta, g.beta - 1.0);
    for (int i = 0; i < 6; ++i) b.e_bound[i] = std::pow(b.delta / g.Lambda[i], 1.0 / g.alpha);
    b.e_dot_bound = 2.0 * b.delta;
    b.t1 = (2.0 / eps) *
           (m_high * s_initial_norm * s_initial_norm - m_low * eps / (2.0 * k_min * (1.0 + N)));
    b.available = true;
    return b;
  }

  const RobustTermParams* robust_term() const override { return &params.robust; }
};

}  // namespace

LawEntry tsmc_prototype_law() {
  std::vector<LawParameter> parameters = tsm_gains_parameters();
  for (const LawParameter& p : robust_term_parameters()) parameters.push_back(p);
  parameters.push_back(friction_hat_parameter());
  parameters.push_back(control_model_parameter());
  return {"tsmc_prototype", "the paper's TSMC prototype, eq. (11): TSM feedback + robust term v",
          std::move(parameters), [](TomlReader& t, const PlatformModel&, const std::string& where) {
            TsmcPrototypeParams p;
            p.tsm = read_tsm_gains(t);
            p.robust = read_robust_term(t);
            p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
            p.model = read_control_model(t);
            p.validate(where);
            return std::make_shared<const TsmcPrototypeSetup>(p);
          }};
}

}  // namespace stewartlab
