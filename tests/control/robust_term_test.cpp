// The robust term v: its two branches, continuity of the default form across the boundary
// layer, the jump of the paper's literal switch when rho != 1, and the boundary-layer form's
// closed forms (linear in s inside, rho / (1 - k) in norm outside) and continuity.
#include "stewartlab/control/robust_term.hpp"

#include <gtest/gtest.h>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

RobustTermParams params(RobustSwitch switching) {
  RobustTermParams p;
  p.rho = {50.0, 0.0, 0.0};
  p.k = 0.2;
  p.epsilon = 0.01;
  p.switching = switching;
  return p;
}

Vec6 direction() { return (Vec6() << 1, -2, 3, 0.5, 0, -1).finished().normalized(); }

TEST(RobustTerm, BranchesOutsideAndInsideTheLayer) {
  const RobustTermParams p = params(RobustSwitch::continuous);
  const Vec6 zero = Vec6::Zero();
  const Vec6 s_out = 0.1 * direction();  // rho ||s|| = 5 >= epsilon
  EXPECT_LT((robust_term(p, s_out, zero, zero) - (-50.0 / 0.8) * direction()).norm(), 1e-12);
  const Vec6 s_in = 1e-5 * direction();  // rho ||s|| = 5e-4 < epsilon
  EXPECT_LT((robust_term(p, s_in, zero, zero) - (-2500.0 / 0.8) * s_in / 0.01).norm(), 1e-12);
}

TEST(RobustTerm, DefaultFormIsContinuousAcrossTheBoundary) {
  const RobustTermParams p = params(RobustSwitch::continuous);
  const Vec6 zero = Vec6::Zero();
  const double boundary = p.epsilon / p.rho.rho0;  // ||s|| where rho ||s|| = epsilon
  const Vec6 below = robust_term(p, (boundary * (1 - 1e-9)) * direction(), zero, zero);
  const Vec6 above = robust_term(p, (boundary * (1 + 1e-9)) * direction(), zero, zero);
  EXPECT_LT((below - above).norm(), 1e-6 * above.norm());
}

TEST(RobustTerm, LiteralFormJumpsWhenRhoIsNotOne) {
  const RobustTermParams p = params(RobustSwitch::literal);
  const Vec6 zero = Vec6::Zero();
  const Vec6 below = robust_term(p, (p.epsilon * (1 - 1e-9)) * direction(), zero, zero);
  const Vec6 above = robust_term(p, (p.epsilon * (1 + 1e-9)) * direction(), zero, zero);
  // Inside: rho^2 / (1-k) ~ 3125; outside: rho / (1-k) = 62.5.
  EXPECT_NEAR(below.norm() / above.norm(), 50.0, 1e-6);
}

RobustTermParams boundary_layer(double phi) {
  RobustTermParams p = params(RobustSwitch::boundary_layer);
  p.phi = phi;
  return p;
}

TEST(RobustTerm, BoundaryLayerIsLinearInsideAndSaturatedOutside) {
  const RobustTermParams p = boundary_layer(0.02);
  const Vec6 zero = Vec6::Zero();
  const double gain = 50.0 / 0.8;  // rho / (1 - k)
  // Inside: -rho / (1 - k) s / phi, whatever epsilon says.
  const Vec6 s_in = 0.005 * direction();
  EXPECT_LT((robust_term(p, s_in, zero, zero) - (-gain / 0.02) * s_in).norm(), 1e-12);
  // Outside: the unit vector, norm rho / (1 - k) however large s is.
  for (double r : {0.02 * (1 + 1e-12), 0.5, 1e3}) {
    const Vec6 v = robust_term(p, r * direction(), zero, zero);
    EXPECT_LT((v - (-gain) * direction()).norm(), 1e-9) << r;
  }
  EXPECT_EQ(robust_term(p, zero, zero, zero), zero);  // sat(0) = 0, not 0 / 0
}

TEST(RobustTerm, BoundaryLayerIsContinuousAndLipschitzWithSlopeGainOverPhi) {
  const RobustTermParams p = boundary_layer(0.02);
  const Vec6 zero = Vec6::Zero();
  const double slope = 50.0 / 0.8 / 0.02;  // rho / ((1 - k) phi): the inner gain
  const Vec6 below = robust_term(p, (0.02 * (1 - 1e-9)) * direction(), zero, zero);
  const Vec6 above = robust_term(p, (0.02 * (1 + 1e-9)) * direction(), zero, zero);
  EXPECT_LT((below - above).norm(), 1e-6);
  // ||v(a) - v(b)|| <= slope ||a - b|| for points on both sides of and across the boundary.
  const Vec6 other = (Vec6() << 0, 1, 0, -1, 2, 0).finished().normalized();
  for (double a : {0.001, 0.015, 0.019, 0.021, 0.05}) {
    for (double b : {0.002, 0.018, 0.02, 0.03}) {
      const Vec6 sa = a * direction(), sb = b * other;
      const double dv = (robust_term(p, sa, zero, zero) - robust_term(p, sb, zero, zero)).norm();
      EXPECT_LE(dv, slope * (sa - sb).norm() * (1 + 1e-12)) << a << " " << b;
    }
  }
}

TEST(RobustTerm, BoundaryLayerNeedsAPositiveWidth) {
  RobustTermParams p = boundary_layer(0.0);
  EXPECT_THROW(p.validate("controllers.x"), InputError);
  p.phi = 1e-3;
  EXPECT_NO_THROW(p.validate("controllers.x"));
}

TEST(RobustTerm, RhoGrowsWithTheErrors) {
  RobustTermParams p = params(RobustSwitch::continuous);
  p.rho = {10.0, 100.0, 20.0};
  Vec6 e = Vec6::Zero(), e_dot = Vec6::Zero();
  e[0] = 0.3;
  e_dot[1] = -0.4;
  EXPECT_DOUBLE_EQ(p.rho(e, e_dot), 10.0 + 100.0 * 0.3 + 20.0 * 0.4);
}

TEST(RobustTerm, ValidationNamesTheParameter) {
  RobustTermParams p = params(RobustSwitch::continuous);
  p.k = 1.0;
  try {
    p.validate("controllers.tsmc_prototype");
    FAIL();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what())
                  .find("controllers.tsmc_prototype: parameter 'k' = 1 must be in [0, 1)"),
              std::string::npos)
        << err.what();
  }
}

}  // namespace
}  // namespace stewartlab
