#pragma once
// What a sampled loop can hold of the robust term v (robust_term.hpp). Under a zero-order hold
// of period T the generalized error obeys, to first order, M (s_k+1 - s_k) = T (v_k + ...).
// Inside v's boundary layer v = -G s with the inner gain G, so s_k+1 = (I - T M^-1 G) s_k,
// which is stable only while G < 2 m_low / T (m_low: M's smallest eigenvalue, whose direction
// goes unstable first). Equivalently the layer must be wider than U T / (2 m_low), with U =
// rho0 / (1 - k) the switch at its edge. Narrower, v acts as a switch of about U held for a
// period, and s chatters by about U T / M whatever epsilon or phi say. rho is taken at zero
// error (rho0), where the layer matters and is widest.
#include <string>

#include "stewartlab/control/robust_term.hpp"
#include "stewartlab/laws/law_registry.hpp"
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

struct SampledLoopCheck {
  double width = 0.0;       // the layer in ||s||: epsilon / rho0, epsilon or phi (m/s, rad/s)
  double min_width = 0.0;   // U T / (2 m_low): the narrowest layer the period resolves
  double inner_gain = 0.0;  // G: rho0^2 / ((1 - k) epsilon), or rho0 / ((1 - k) phi) (N s/m)
  double max_gain = 0.0;    // 2 m_low / T (N s/m)

  bool resolved() const { return width >= min_width && inner_gain <= max_gain; }
};

// `m_low` in kg (and kg m^2: one bound for every task direction), `period` in s.
SampledLoopCheck sampled_loop_check(const RobustTermParams& p, double m_low, double period);

// A warning naming the controller, its law and the numbers when its v is not resolved by the
// control period; empty when it is, or when the law has no v.
std::string sampled_loop_warning(const ControllerSpec& controller, double m_low, double period);

}  // namespace stewartlab
