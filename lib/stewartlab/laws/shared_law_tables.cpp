#include "stewartlab/laws/shared_law_tables.hpp"

#include "stewartlab/config/toml_vec6.hpp"

namespace stewartlab {

TsmGains read_tsm_gains(TomlReader& t) {
  TsmGains g;
  g.Lambda = vec6_or_scalar(t, "lambda", g.Lambda);
  g.alpha = t.number_or("alpha", g.alpha);
  g.beta = t.number_or("beta", g.beta);
  g.xi = t.number_or("xi", g.xi);
  g.K1 = vec6_or_scalar(t, "k1", g.K1);
  g.K2 = vec6_or_scalar(t, "k2", g.K2);
  return g;
}

RobustTermParams read_robust_term(TomlReader& t) {
  RobustTermParams p;
  const auto rho = t.numbers_or_scalar("rho", 3, {p.rho.rho0, p.rho.rho1, p.rho.rho2});
  p.rho = {rho[0], rho[1], rho[2]};
  p.k = t.number_or("k", p.k);
  p.epsilon = t.number_or("epsilon", p.epsilon);
  const std::string switching = t.string_or("switching", "continuous");
  if (switching == "continuous") {
    p.switching = RobustSwitch::continuous;
  } else if (switching == "literal") {
    p.switching = RobustSwitch::literal;
  } else if (switching == "boundary_layer") {
    p.switching = RobustSwitch::boundary_layer;
    // No paper value to default to: the width trades chattering against precision.
    if (!t.has("phi")) t.fail("phi", "required with switching = \"boundary_layer\" (m/s, rad/s)");
    p.phi = t.positive("phi");
  } else {
    t.fail("switching",
           "must be \"continuous\" (rho ||s|| >= epsilon), \"literal\" "
           "(||s|| >= epsilon) or \"boundary_layer\" (sat(s / phi)), got \"" +
               switching + "\"");
  }
  return p;
}

std::vector<LawParameter> tsm_gains_parameters() {
  return {
      {"lambda", "m^(1-alpha)/s", "diag of Lambda, eq. (6) (six numbers or one)"},
      {"alpha", "1", "p1/p2 of the terminal sliding surface, in (0, 1)"},
      {"beta", "1", "exponent of the TSM feedback K2 sig(s)^beta, in (0, 1)"},
      {"xi", "m, rad", "eq. (7)'s singularity guard"},
      {"k1", "N s/m", "diag of K1 (six numbers or one)"},
      {"k2", "N (s/m)^beta", "diag of K2 (six numbers or one)"},
  };
}

std::vector<LawParameter> robust_term_parameters() {
  return {
      {"rho", "N, N/m, N s/m", "[rho0, rho1, rho2]: rho = rho0 + rho1 ||e|| + rho2 ||e_dot||"},
      {"k", "1", "Assumption 5's bound ||dJ^T Je^-T|| <= k < 1"},
      {"epsilon", "N m/s", "boundary layer of v (on rho ||s||; on ||s||, m/s, if literal)"},
      {"switching", "",
       "\"continuous\" (rho ||s|| >= epsilon), \"literal\" (||s|| >= epsilon) or "
       "\"boundary_layer\" (sat(s / phi))"},
      {"phi", "m/s, rad/s", "boundary_layer's width in ||s|| (required with that form only)"},
  };
}

ControlModel read_control_model(TomlReader& t) {
  const std::string model = t.string_or("model", "plate");
  if (model == "plate") return ControlModel::plate;
  if (model == "full") return ControlModel::full;
  t.fail("model",
         "must be \"plate\" (the top plate alone: M0, C0, G0) or \"full\" (the whole platform, "
         "legs included), got \"" + model + "\"");
}

LawParameter control_model_parameter() {
  return {"model", "",
          "\"plate\" (M0, C0, G0 of the plate alone, the paper's) or \"full\" (the whole "
          "platform's M, C, G, legs included)"};
}

LawParameter friction_hat_parameter() {
  return {"friction_hat", "N", "nominal Coulomb friction a_hat_f per leg (six numbers or one)"};
}

}  // namespace stewartlab
