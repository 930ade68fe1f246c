// The sampled-loop limits of v: their closed forms at the paper's values, the equivalence of
// the two conditions for a linear layer, and, independently, the sampled map
// s_k+1 = s_k + (T / m) v(s_k) itself: it settles inside a layer wider than the limit and keeps
// chattering inside a narrower one.
#include "stewartlab/study/sampled_loop.hpp"

#include <gtest/gtest.h>

#include "support/test_model.hpp"

namespace stewartlab {
namespace {

// A study's controller of `law` with its table, read and validated through the law registry.
ControllerSpec controller(const std::string& name, const std::string& law,
                          const toml::table& table = {}) {
  TomlReader t(table, "test", "controllers." + name);
  ControllerSpec c;
  c.name = name;
  c.law = law;
  c.setup = law_registry().find(law).read(t, testing::default_model(), "test");
  return c;
}

constexpr double kMass = 300.0, kPeriod = 1e-3;

RobustTermParams paper_v(RobustSwitch switching) {
  RobustTermParams p;  // the paper study's rho, k, epsilon
  p.switching = switching;
  return p;
}

TEST(SampledLoop, PaperValuesAreFarBeyondALoopOfOneMillisecond) {
  const SampledLoopCheck c = sampled_loop_check(paper_v(RobustSwitch::continuous), kMass, kPeriod);
  EXPECT_DOUBLE_EQ(c.width, 0.01 / 1e4);
  EXPECT_NEAR(c.inner_gain, 1e8 / (0.9 * 0.01), 1e-3);
  EXPECT_DOUBLE_EQ(c.max_gain, 2 * kMass / kPeriod);
  EXPECT_NEAR(c.min_width, (1e4 / 0.9) * kPeriod / (2 * kMass), 1e-15);
  EXPECT_FALSE(c.resolved());
  const SampledLoopCheck literal =
      sampled_loop_check(paper_v(RobustSwitch::literal), kMass, kPeriod);
  EXPECT_DOUBLE_EQ(literal.width, 0.01);
  EXPECT_FALSE(literal.resolved());
}

TEST(SampledLoop, ForALinearLayerWidthAndGainLimitsAgree) {
  RobustTermParams p = paper_v(RobustSwitch::boundary_layer);
  const double limit = sampled_loop_check(p, kMass, kPeriod).min_width;
  p.phi = limit;
  EXPECT_NEAR(sampled_loop_check(p, kMass, kPeriod).inner_gain, 2 * kMass / kPeriod, 1e-6);
  p.phi = 1.01 * limit;
  EXPECT_TRUE(sampled_loop_check(p, kMass, kPeriod).resolved());
  p.phi = 0.99 * limit;
  EXPECT_FALSE(sampled_loop_check(p, kMass, kPeriod).resolved());
}

// max ||s|| over the last 100 of 2000 periods of the sampled map, from ||s|| = s0.
double sampled_residual(const RobustTermParams& p, double s0) {
  const Vec6 dir = (Vec6() << 1, 2, -1, 0, 1, 0).finished().normalized();
  Vec6 s = s0 * dir;
  double tail = 0.0;
  for (int k = 0; k < 2000; ++k) {
    s += (kPeriod / kMass) * robust_term(p, s, Vec6::Zero(), Vec6::Zero());
    if (k >= 1900) tail = std::max(tail, s.norm());
  }
  return tail;
}

TEST(SampledLoop, TheSampledMapSettlesOnlyInsideALayerWiderThanTheLimit) {
  RobustTermParams p = paper_v(RobustSwitch::boundary_layer);
  const double limit = sampled_loop_check(p, kMass, kPeriod).min_width;
  p.phi = 1.05 * limit;
  EXPECT_LT(sampled_residual(p, 0.5 * p.phi), 1e-12 * limit);
  p.phi = 0.95 * limit;
  EXPECT_GT(sampled_residual(p, 0.5 * p.phi), 0.5 * limit);  // a limit cycle as wide as the layer
  // The continuous form at the paper's values is a switch of U = rho0 / (1 - k) held for T:
  // ||s|| keeps jumping by U T / m and never enters its 1e-6 m/s layer.
  const double impulse = (1e4 / 0.9) * kPeriod / kMass;
  const double r = sampled_residual(paper_v(RobustSwitch::continuous), 0.3 * impulse);
  EXPECT_GT(r, 0.1 * impulse);
  EXPECT_LE(r, impulse);
}

TEST(SampledLoop, WarningNamesTheControllerTheLawAndTheNumbers) {
  const ControllerSpec c = controller("tsmc_fast", "tsmc_prototype");
  const std::string w = sampled_loop_warning(c, kMass, kPeriod);
  for (const char* part : {"'tsmc_fast' (tsmc_prototype)", "epsilon / rho0 = 1e-06 m/s",
                           "0.0185 m/s", "1.11e+10 N s/m", "6e+05 N s/m", "1e+04 N"}) {
    EXPECT_NE(w.find(part), std::string::npos) << part << " in: " << w;
  }
  // A literal layer wide enough but with too high an inner gain: over-correction, not a switch.
  const ControllerSpec literal = controller(
      "rn", "robust_nonlinear", toml::table{{"switching", "literal"}, {"epsilon", 1.0}});
  const std::string over = sampled_loop_warning(literal, kMass, kPeriod);
  EXPECT_NE(over.find("inner gain 1.11e+08 N s/m is above"), std::string::npos) << over;
  EXPECT_NE(over.find("over-corrects"), std::string::npos) << over;
  EXPECT_EQ(over.find("boundary layer"), std::string::npos) << over;
  EXPECT_EQ(sampled_loop_warning(controller("ctsmc", "ctsmc"), kMass, kPeriod), "");
  const ControllerSpec wide = controller(
      "wide", "tsmc_prototype", toml::table{{"switching", "boundary_layer"}, {"phi", 0.05}});
  EXPECT_EQ(sampled_loop_warning(wide, kMass, kPeriod), "");
}

}  // namespace
}  // namespace stewartlab
