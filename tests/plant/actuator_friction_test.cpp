// Actuator friction against its closed form: Coulomb's a_f tanh(v / v_s) (sign(v) when v_s = 0)
// plus the viscous b v, both opposing the leg rate, leg by leg.
#include <gtest/gtest.h>

#include <cmath>

#include "stewartlab/plant/plant_conditions.hpp"

namespace stewartlab {
namespace {

TEST(ActuatorFriction, CoulombPlusViscousOpposeEachLegsRate) {
  ActuatorFriction f;
  f.coulomb << 1000.0, 900.0, 800.0, 700.0, 600.0, 500.0;
  f.viscous << 10.0, 20.0, 30.0, 40.0, 50.0, 0.0;
  f.smoothing_velocity = 0.01;
  Vec6 v;
  v << 0.2, -0.1, 0.005, 0.0, -0.03, 1.0;
  const Vec6 force = f.force(v);
  for (int i = 0; i < kLegCount; ++i) {
    const double expected = -f.coulomb[i] * std::tanh(v[i] / 0.01) - f.viscous[i] * v[i];
    EXPECT_NEAR(force[i], expected, 1e-12 * f.coulomb[i]) << "leg " << i;
    EXPECT_LE(force[i] * v[i], 0.0);  // dissipative
  }
  f.smoothing_velocity = 0.0;  // the paper's literal sign()
  EXPECT_DOUBLE_EQ(f.force(v)[1], 900.0 + 20.0 * 0.1);
  EXPECT_DOUBLE_EQ(f.force(v)[3], 0.0);
}

}  // namespace
}  // namespace stewartlab
