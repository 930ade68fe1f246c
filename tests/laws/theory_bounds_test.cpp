// Theorem 1's bounds, as the laws give them through the registry: Delta solves eq. (27) with N
// at ||s|| = Delta, and as beta -> 1 (N -> 1) the TSMC prototype's Delta tends to Remark 10's for
// [10] with the same k_min.
#include <gtest/gtest.h>

#include <cmath>

#include "stewartlab/control/tsmc_prototype.hpp"
#include "stewartlab/laws/law_registry.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

std::shared_ptr<const LawSetup> read_law(const std::string& law, const toml::table& table = {}) {
  TomlReader t(table, "test", "controllers.test");
  return law_registry().find(law).read(t, testing::default_model(), "test");
}

TEST(TheoryBounds, TsmcPrototypeDeltaSolvesEq27) {
  const TsmcPrototypeParams p;  // the defaults, which an empty table resolves to
  const double m_low = 242.65, m_high = 1216.93;
  const TheoryBounds b = read_law("tsmc_prototype")->bounds(m_low, m_high, 0.3);
  ASSERT_TRUE(b.available);
  const double N = std::pow(b.delta, p.tsm.beta - 1.0);
  const double k_min = 5000.0;
  EXPECT_NEAR(b.delta, std::sqrt(m_high * p.robust.epsilon / (2 * m_low * k_min * (1 + N))), 1e-12);
  EXPECT_NEAR(b.e_bound[0], std::pow(b.delta, 1.0 / 0.6), 1e-15);
  EXPECT_DOUBLE_EQ(b.e_dot_bound, 2 * b.delta);
  EXPECT_NEAR(b.t1, (2 / 0.01) * (m_high * 0.09 - m_low * 0.01 / (2 * k_min * (1 + N))), 1e-9);
}

TEST(TheoryBounds, LinearExponentsGiveRemark10) {
  // beta = 1 itself is outside the law's (0, 1); at 1 - 1e-9, N - 1 is about 7e-9.
  const auto tsmc = read_law("tsmc_prototype", toml::table{{"beta", 1.0 - 1e-9}});
  const auto rn = read_law("robust_nonlinear", toml::table{{"k_gain", 5000.0}});  // same k_min
  const TheoryBounds a = tsmc->bounds(242.65, 1216.93, 0.3);
  const TheoryBounds b = rn->bounds(242.65, 1216.93, 0.3);
  ASSERT_TRUE(a.available && b.available);
  EXPECT_NEAR(a.delta, b.delta, 1e-11);
  EXPECT_NEAR(a.t1, b.t1, 1e-9);
}

TEST(TheoryBounds, BoundaryLayerTakesRho0PhiForEpsilon) {
  // With sat(s / phi) the proof's (24) holds with rho0 phi in place of epsilon.
  const auto bl =
      read_law("tsmc_prototype", toml::table{{"switching", "boundary_layer"}, {"phi", 0.02}});
  const auto eps = read_law("tsmc_prototype", toml::table{{"epsilon", 1e4 * 0.02}});  // rho0 phi
  EXPECT_DOUBLE_EQ(bl->bounds(242.65, 1216.93, 0.3).delta, eps->bounds(242.65, 1216.93, 0.3).delta);
}

TEST(TheoryBounds, NoBoundForTheOtherLaws) {
  for (const char* law : {"ctsmc", "leg_pid", "computed_torque"}) {
    EXPECT_FALSE(read_law(law)->bounds(242.65, 1216.93, 0.3).available) << law;
  }
}

}  // namespace
}  // namespace stewartlab
