// Theorem 1's bounds: Delta solves eq. (27) with N at ||s|| = Delta, and with beta = 1 (N = 1)
// the TSMC prototype's Delta is Remark 10's for [10] with the same k_min.
#include "stewartlab/sim/theorem1.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stewartlab {
namespace {

TEST(Theorem1, DeltaSolvesEq27) {
  TsmcPrototypeParams p;
  const double m_low = 242.65, m_high = 1216.93;
  const TheoryBounds b = theory_bounds(p, m_low, m_high, 0.3);
  ASSERT_TRUE(b.available);
  const double N = std::pow(b.delta, p.tsm.beta - 1.0);
  const double k_min = 5000.0;
  EXPECT_NEAR(b.delta, std::sqrt(m_high * p.robust.epsilon / (2 * m_low * k_min * (1 + N))), 1e-12);
  EXPECT_NEAR(b.e_bound[0], std::pow(b.delta, 1.0 / 0.6), 1e-15);
  EXPECT_DOUBLE_EQ(b.e_dot_bound, 2 * b.delta);
  EXPECT_NEAR(b.t1, (2 / 0.01) * (m_high * 0.09 - m_low * 0.01 / (2 * k_min * (1 + N))), 1e-9);
}

TEST(Theorem1, LinearExponentsGiveRemark10) {
  TsmcPrototypeParams p;
  p.tsm.beta = 1.0;
  RobustNonlinearParams rn;
  rn.K = Vec6::Constant(5000.0);  // k_min equal to the TSMC's
  const TheoryBounds a = theory_bounds(p, 242.65, 1216.93, 0.3);
  const TheoryBounds b = theory_bounds(rn, 242.65, 1216.93, 0.3);
  EXPECT_NEAR(a.delta, b.delta, 1e-12);
  EXPECT_NEAR(a.t1, b.t1, 1e-9);
}

TEST(Theorem1, BoundaryLayerTakesRho0PhiForEpsilon) {
  // With sat(s / phi) the proof's (24) holds with rho0 phi in place of epsilon.
  TsmcPrototypeParams bl, eps;
  bl.robust.switching = RobustSwitch::boundary_layer;
  bl.robust.phi = 0.02;
  eps.robust.epsilon = bl.robust.rho.rho0 * 0.02;
  EXPECT_DOUBLE_EQ(theory_bounds(bl, 242.65, 1216.93, 0.3).delta,
                   theory_bounds(eps, 242.65, 1216.93, 0.3).delta);
}

TEST(Theorem1, NoBoundForCtsmc) {
  EXPECT_FALSE(theory_bounds(CtsmcParams{}, 242.65, 1216.93, 0.3).available);
}

}  // namespace
}  // namespace stewartlab
