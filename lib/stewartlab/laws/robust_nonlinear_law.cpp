// The robust nonlinear law of [10] (control/robust_nonlinear.hpp) as a study law, with
// Remark 10's bounds, eq. (32)-(34).
#include <cmath>

#include "stewartlab/control/robust_nonlinear.hpp"
#include "stewartlab/config/toml_vec6.hpp"
#include "stewartlab/laws/builtin_laws.hpp"
#include "stewartlab/laws/shared_law_tables.hpp"

namespace stewartlab {
namespace {

class RobustNonlinearSetup final : public ControllerSetup<RobustNonlinear, RobustNonlinearParams> {
 public:
  using ControllerSetup::ControllerSetup;

  TheoryBounds bounds(double m_low, double m_high, double s_initial_norm) const override {
    TheoryBounds b;
    const double eps = params.robust.proof_epsilon();
    const double k_min = params.K.minCoeff();
    b.delta = std::sqrt(m_high * eps / (4.0 * m_low * k_min));
    for (int i = 0; i < 6; ++i) b.e_bound[i] = b.delta / params.Lambda[i];
    b.e_dot_bound = 2.0 * b.delta;
    b.t1 = (2.0 / eps) * (m_high * s_initial_norm * s_initial_norm - m_low * eps / (4.0 * k_min));
    b.available = true;
    return b;
  }

  const RobustTermParams* robust_term() const override { return &params.robust; }
};

}  // namespace

LawEntry robust_nonlinear_law() {
  std::vector<LawParameter> parameters = {
      {"lambda", "1/s", "diag of Lambda~ of the linear surface s~ = e_dot + Lambda~ e"},
      {"k_gain", "N s/m", "diag of K~ (six numbers or one)"},
  };
  for (const LawParameter& p : robust_term_parameters()) parameters.push_back(p);
  parameters.push_back(friction_hat_parameter());
  parameters.push_back(control_model_parameter());
  return {"robust_nonlinear",
          "the robust nonlinear law of [10], eq. (12): linear surface + the same robust term v",
          std::move(parameters), [](TomlReader& t, const PlatformModel&, const std::string& where) {
            RobustNonlinearParams p;
            p.Lambda = vec6_or_scalar(t, "lambda", p.Lambda);
            p.K = vec6_or_scalar(t, "k_gain", p.K);
            p.robust = read_robust_term(t);
            p.friction_hat = vec6_or_scalar(t, "friction_hat", p.friction_hat);
            p.model = read_control_model(t);
            p.validate(where);
            return std::make_shared<const RobustNonlinearSetup>(p);
          }};
}

}  // namespace stewartlab
