#include "stewartlab/study/sampled_loop.hpp"

#include <sstream>

namespace stewartlab {

SampledLoopCheck sampled_loop_check(const RobustTermParams& p, double m_low, double period) {
  const double rho = p.rho.rho0;
  const double edge = rho / (1.0 - p.k);  // ||v|| at the layer's edge (outside it, literal form)
  SampledLoopCheck c;
  switch (p.switching) {
    case RobustSwitch::continuous:
      c.width = p.epsilon / rho;
      c.inner_gain = rho * rho / ((1.0 - p.k) * p.epsilon);
      break;
    case RobustSwitch::literal:
      c.width = p.epsilon;
      c.inner_gain = rho * rho / ((1.0 - p.k) * p.epsilon);
      break;
    case RobustSwitch::boundary_layer:
      c.width = p.phi;
      c.inner_gain = edge / p.phi;
      break;
  }
  c.min_width = edge * period / (2.0 * m_low);
  c.max_gain = 2.0 * m_low / period;
  return c;
}

std::string sampled_loop_warning(const ControllerSpec& controller, double m_low, double period) {
  const RobustTermParams* p = controller.setup->robust_term();
  if (!p) return "";
  const SampledLoopCheck c = sampled_loop_check(*p, m_low, period);
  if (c.resolved()) return "";
  const char* layer = p->switching == RobustSwitch::continuous ? "epsilon / rho0"
                      : p->switching == RobustSwitch::literal  ? "epsilon"
                                                               : "phi";
  std::ostringstream msg;
  msg.precision(3);
  msg << "controller '" << controller.name << "' (" << controller.law << "), control period "
      << period * 1e3 << " ms, m_low = " << m_low << " kg: ";
  if (c.width < c.min_width) {
    msg << "v's boundary layer " << layer << " = " << c.width << " m/s is below the " << c.min_width
        << " m/s the period resolves (rho0 / (1 - k) T / (2 m_low))";
    if (c.inner_gain > c.max_gain) msg << ", and ";
  }
  if (c.inner_gain > c.max_gain) {
    msg << "v's inner gain " << c.inner_gain
        << " N s/m is above the sampled-loop limit 2 m_low / T = " << c.max_gain << " N s/m";
  }
  if (c.width < c.min_width) {
    msg << ": v acts as a switch of about " << p->rho.rho0 / (1.0 - p->k)
        << " N held for a control period";
  } else {
    msg << ": inside its layer v over-corrects s at every period (the loop may diverge)";
  }
  return msg.str();
}

}  // namespace stewartlab
