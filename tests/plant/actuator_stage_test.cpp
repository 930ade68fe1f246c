// The actuator stage between a controller and its plant: a delay of d periods holds each command
// d periods later (zero before), limits clip the held force and say which legs they clipped, and
// without either the command passes through unchanged.
#include "stewartlab/plant/actuator_stage.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace stewartlab {
namespace {

Vec6 command_at(int k) {
  Vec6 f;
  for (int i = 0; i < 6; ++i) f[i] = 1000.0 * (k + 1) * (i % 2 ? -1.0 : 1.0) + i;
  return f;
}

TEST(ActuatorStage, WithoutDelayOrLimitTheCommandIsHeldAsItIs) {
  ActuatorStage stage(ActuatorSpec{});
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(stage.deliver(command_at(k)), command_at(k)) << k;
    ASSERT_FALSE(stage.saturated().any()) << k;
  }
}

TEST(ActuatorStage, ADelayHoldsEachCommandThatManyPeriodsLater) {
  for (int d : {1, 3, 7}) {
    ActuatorSpec spec;
    spec.delay = d;
    ActuatorStage stage(spec);
    for (int k = 0; k < 30; ++k) {
      const Vec6 held = stage.deliver(command_at(k));
      ASSERT_EQ(held, k < d ? Vec6::Zero() : command_at(k - d)) << "d = " << d << ", k = " << k;
    }
  }
}

TEST(ActuatorStage, LimitsClipTheDelayedForceAndNameTheClippedLegs) {
  ActuatorSpec spec;
  spec.force_min = -2500.0;
  spec.force_max = 4000.0;
  spec.delay = 1;
  ActuatorStage stage(spec);
  stage.deliver(command_at(2));  // held: zero, within the limits
  EXPECT_FALSE(stage.saturated().any());
  // command_at(2) = [3000, -2999, 3002, -2997, 3004, -2995]: the negative legs are clipped.
  const Vec6 held = stage.deliver(Vec6::Zero());
  for (int i = 0; i < 6; ++i) {
    const double c = command_at(2)[i];
    EXPECT_EQ(held[i], c < -2500.0 ? -2500.0 : c) << i;
    EXPECT_EQ(stage.saturated()[i], c < -2500.0) << i;
  }
}

TEST(ActuatorStage, RefusesWhatNoActuatorIs) {
  ActuatorSpec spec;
  spec.delay = -1;
  EXPECT_THROW(ActuatorStage{spec}, std::invalid_argument);
  spec.delay = kMaxControlDelay + 1;
  EXPECT_THROW(ActuatorStage{spec}, std::invalid_argument);
  spec.delay = 0;
  spec.force_min = 10.0;
  spec.force_max = -10.0;
  EXPECT_THROW(ActuatorStage{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace stewartlab
