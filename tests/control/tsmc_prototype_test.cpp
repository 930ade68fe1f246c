// eq. (11): Remark 9 (alpha = beta = 1, Lambda~ = Lambda, K~ = K1 + K2 makes the TSMC prototype
// equal to the robust nonlinear law of eq. (12)), and parameter validation.
#include "stewartlab/control/tsmc_prototype.hpp"

#include <gtest/gtest.h>

#include "stewartlab/control/robust_nonlinear.hpp"
#include "stewartlab/error.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

TEST(TsmcPrototype, Remark9EqualsRobustNonlinearWithLinearExponents) {
  std::mt19937_64 rng(40);
  std::uniform_real_distribution<double> gain(0.5, 2.0);
  for (int n = 0; n < 200; ++n) {
    TsmcPrototypeParams tsmc;
    tsmc.tsm.alpha = 1.0;
    tsmc.tsm.beta = 1.0;
    for (int i = 0; i < 6; ++i) {
      tsmc.tsm.Lambda[i] = gain(rng);
      tsmc.tsm.K1[i] = 5000.0 * gain(rng);
      tsmc.tsm.K2[i] = 5000.0 * gain(rng);
    }
    tsmc.robust.rho = {200.0 * gain(rng), 1000.0, 100.0};
    tsmc.robust.k = 0.3;
    RobustNonlinearParams rn;
    rn.Lambda = tsmc.tsm.Lambda;
    rn.K = tsmc.tsm.K1 + tsmc.tsm.K2;
    rn.robust = tsmc.robust;
    TsmcPrototype law11(default_model(), tsmc);
    RobustNonlinear law12(default_model(), rn);

    Measurement m;
    m.q = testing::random_pose(rng);
    m.q_dot = testing::random_vec6(rng, 0.5);
    Reference ref;
    ref.q = testing::random_pose(rng, 0.05, 0.05) + (m.q - default_model().home_pose);
    ref.q_dot = testing::random_vec6(rng, 0.5);
    ref.q_ddot = testing::random_vec6(rng, 2.0);
    const ControlOutput a = law11.compute(m, ref, 1e-3);
    const ControlOutput b = law12.compute(m, ref, 1e-3);
    EXPECT_LT((a.force - b.force).norm(), 1e-9 * b.force.norm()) << "state " << n;
    EXPECT_LT((a.s - b.s).norm(), 1e-12 * (1 + b.s.norm()));
  }
}

TEST(TsmcPrototype, ValidationRejectsValuesOutsideThePapersConditions) {
  const std::string where = "controllers.tsmc_prototype";
  auto message = [&](auto mutate) {
    TsmcPrototypeParams p;
    p.robust.rho.rho0 = 100.0;
    mutate(p);
    try {
      p.validate(where);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([](auto&) {}), "");
  EXPECT_NE(message([](auto& p) { p.tsm.alpha = 1.2; }).find("'alpha' = 1.2 must be in (0, 1)"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.tsm.beta = 0.0; }).find("'beta'"), std::string::npos);
  EXPECT_NE(message([](auto& p) { p.tsm.K1[2] = -1.0; }).find("'k1[3]' = -1 must be > 0"),
            std::string::npos);
  EXPECT_NE(message([](auto& p) { p.robust.k = 1.5; }).find("'k'"), std::string::npos);
  EXPECT_NE(message([](auto& p) { p.robust.epsilon = 0.0; }).find("'epsilon'"), std::string::npos);
  EXPECT_NE(message([](auto& p) { p.tsm.xi = -1e-3; }).find("'xi'"), std::string::npos);
}

}  // namespace
}  // namespace stewartlab
