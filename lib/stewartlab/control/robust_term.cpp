#include "stewartlab/control/robust_term.hpp"

#include <cmath>

#include "stewartlab/control/parameter_checks.hpp"

namespace stewartlab {

void RobustTermParams::validate(const std::string& where) const {
  require_non_negative(where, "rho0", rho.rho0);
  require_non_negative(where, "rho1", rho.rho1);
  require_non_negative(where, "rho2", rho.rho2);
  if (!(rho.rho0 > 0.0))
    fail_parameter(where, "rho0", rho.rho0, "must be > 0 (rho is positive definite)");
  if (!(k >= 0.0 && k < 1.0)) fail_parameter(where, "k", k, "must be in [0, 1)");
  require_positive(where, "epsilon", epsilon);
  if (switching == RobustSwitch::boundary_layer) require_positive(where, "phi", phi);
}

Vec6 robust_term(const RobustTermParams& p, const Vec6& s, const Vec6& e, const Vec6& e_dot) {
  const double rho = p.rho(e, e_dot);
  const double norm_s = s.norm();
  if (p.switching == RobustSwitch::boundary_layer) {
    return -(rho / (1.0 - p.k)) * (norm_s < p.phi ? s / p.phi : s / norm_s);
  }
  const bool outside =
      p.switching == RobustSwitch::continuous ? rho * norm_s >= p.epsilon : norm_s >= p.epsilon;
  if (outside) return -(rho / (1.0 - p.k)) * (s / norm_s);
  return -(rho * rho / (1.0 - p.k)) * (s / p.epsilon);
}

}  // namespace stewartlab
