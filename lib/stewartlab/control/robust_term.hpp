#pragma once
// The Lyapunov-redesign robust term v of eq. (11) and (12), shared by the TSMC prototype and the
// robust nonlinear law:
//   v = -rho / (1 - k) s / ||s||      outside the boundary layer,
//   v = -rho^2 / (1 - k) s / epsilon  inside it.
// The paper prints the switch as ||s|| >= epsilon; then v jumps at the boundary unless rho = 1.
// The default switches on rho ||s|| >= epsilon instead, where both branches agree (continuous
// v); the literal form is kept as an option. Both make the layer tiny at the paper's values
// (epsilon / rho ~ 1e-6 m/s), far below what a sampled loop resolves, so a third form, the
// classic boundary layer, saturates s at a width phi chosen in the units of s:
//   v = -rho / (1 - k) sat(s / phi),  sat(y) = y if ||y|| < 1, else y / ||y||.
#include <string>

#include "stewartlab/types.hpp"

namespace stewartlab {

enum class RobustSwitch { continuous, literal, boundary_layer };

// rho(e, e_dot) = rho0 + rho1 ||e|| + rho2 ||e_dot||: a bound on the uncertainty (Assumption 6).
// The paper prints no rho; the defaults are the paper study's choice (studies/paper.toml).
struct RhoFunction {
  double rho0 = 10000.0;  // N (task-space force units)
  double rho1 = 50000.0;  // N per unit ||e||
  double rho2 = 10000.0;  // N per unit ||e_dot||

  double operator()(const Vec6& e, const Vec6& e_dot) const {
    return rho0 + rho1 * e.norm() + rho2 * e_dot.norm();
  }
};

struct RobustTermParams {
  RhoFunction rho;
  double k = 0.1;         // Assumption 5: ||dJ^T Je^-T|| <= k < 1 (not printed: a choice)
  double epsilon = 0.01;  // boundary layer of the continuous and literal forms
  RobustSwitch switching = RobustSwitch::continuous;
  double phi = 0.0;  // boundary_layer's width, in the units of s (m/s, rad/s); must be > 0 then

  // Throws InputError naming `where` when a value is outside what the law allows.
  void validate(const std::string& where) const;

  // The epsilon of the proof's (24), V_dot <= -a3 + epsilon / 4, that Theorem 1's bounds take.
  // With the boundary-layer form the same step gives -rho ||s||^2 / phi + rho ||s|| <=
  // rho phi / 4, so epsilon becomes rho phi, with rho at zero error (rho0): near the residual
  // set the errors are small.
  double proof_epsilon() const {
    return switching == RobustSwitch::boundary_layer ? rho.rho0 * phi : epsilon;
  }
};

// v for generalized error s at errors (e, e_dot); in task-space force units.
Vec6 robust_term(const RobustTermParams& p, const Vec6& s, const Vec6& e, const Vec6& e_dot);

}  // namespace stewartlab
