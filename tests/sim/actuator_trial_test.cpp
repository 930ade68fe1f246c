// Force limits and control delay in a closed-loop run, on each of the three plants: the demo's
// PID, started 5 cm off its reference, asks for far more than a tight limit; the run records the
// time each leg spent at the limit, the delivered forces stay within it, and the commands beyond
// it are the demanded ones. With a delay of d periods the held forces are the commands shifted by
// d samples. Without either, nothing is saturated and the held force is the command.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "stewartlab/control/leg_pid.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/sim/closed_loop.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

struct PlantCase {
  const char* name;
  std::function<std::unique_ptr<Plant>()> make;
};

void PrintTo(const PlantCase& c, std::ostream* os) { *os << c.name; }

RunSpec off_reference(double duration) {
  RunSpec spec;
  spec.duration = duration;
  spec.metrics.duration = duration;
  spec.metrics.final_window = duration / 2;
  spec.start_pose = default_model().home_pose;
  spec.start_pose[2] += 0.05;  // 5 cm above the reference: the PID's first command is ~200 kN
  return spec;
}

RunResult run_pid(Plant& plant, const RunSpec& spec) {
  Sensor sensor(VelocityNoiseSpec{}, 1);
  LegPidParams p;
  p.preload = LegPidParams::demo_preload(default_model());
  LegPid pid(default_model(), p);
  SinusoidTrajectory at_home;
  at_home.offset = default_model().home_pose;
  return run_closed_loop(default_model(), plant, sensor, pid, at_home, spec);
}

class ActuatorTrial : public ::testing::TestWithParam<PlantCase> {};

TEST_P(ActuatorTrial, WithoutLimitOrDelayNothingSaturatesAndTheCommandIsHeld) {
  auto plant = GetParam().make();
  const RunResult r = run_pid(*plant, off_reference(0.2));
  ASSERT_EQ(r.status, RunStatus::ok) << r.message;
  EXPECT_EQ(r.metrics.saturation_time, Vec6::Zero());
  EXPECT_EQ(r.metrics.peak_demanded_force, r.metrics.peak_force);
  ASSERT_EQ(r.log.force.size(), r.log.force_command.size());
  for (std::size_t k = 0; k < r.log.size(); ++k) ASSERT_EQ(r.log.force[k], r.log.force_command[k]);
}

TEST_P(ActuatorTrial, ATightLimitSaturatesAndRecordsTheTimeAndTheDemand) {
  const double limit = 20000.0;  // N: five times the static load, a tenth of the first command
  RunSpec spec = off_reference(0.2);
  spec.actuators.force_min = -limit;
  spec.actuators.force_max = limit;
  auto plant = GetParam().make();
  const RunResult r = run_pid(*plant, spec);
  ASSERT_EQ(r.status, RunStatus::ok) << r.message;
  const double dt = 1.0 / spec.control_rate;
  Vec6 clipped_time = Vec6::Zero();
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    for (int i = 0; i < 6; ++i) {
      const double demanded = r.log.force_command[k][i], held = r.log.force[k][i];
      ASSERT_LE(std::abs(held), limit) << "k = " << k << ", leg " << i + 1;
      ASSERT_EQ(held, std::clamp(demanded, -limit, limit)) << "k = " << k << ", leg " << i + 1;
      // Every sample but the last is held for one period.
      if (held != demanded && k + 1 < r.log.size()) clipped_time[i] += dt;
    }
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(r.metrics.saturation_time[i], 0.0) << "leg " << i + 1;
    EXPECT_NEAR(r.metrics.saturation_time[i], clipped_time[i], 1e-12) << "leg " << i + 1;
    EXPECT_GT(r.metrics.peak_demanded_force[i], limit) << "leg " << i + 1;
    EXPECT_LE(r.metrics.peak_force[i], limit) << "leg " << i + 1;
  }
}

TEST_P(ActuatorTrial, ADelayedRunHoldsTheCommandsShiftedByTheDelay) {
  const int d = 3;
  RunSpec spec = off_reference(0.2);
  spec.actuators.delay = d;
  auto plant = GetParam().make();
  const RunResult r = run_pid(*plant, spec);
  ASSERT_EQ(r.status, RunStatus::ok) << r.message;
  ASSERT_GT(r.log.size(), 100u);
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    const Vec6 expected = k < d ? Vec6::Zero() : r.log.force_command[k - d];
    ASSERT_EQ(r.log.force[k], expected) << "k = " << k;
  }
  EXPECT_EQ(r.metrics.saturation_time, Vec6::Zero());
}

INSTANTIATE_TEST_SUITE_P(
    Plants, ActuatorTrial,
    ::testing::Values(
        PlantCase{"plate",
                  [] { return std::make_unique<PlatePlant>(default_model(), PlantConditions{}); }},
        PlantCase{"task_space",
                  [] {
                    return std::make_unique<TaskSpacePlant>(default_model(), PlantConditions{});
                  }},
        PlantCase{"simbody",
                  [] {
                    return std::make_unique<SimbodyPlant>(default_model(), PlantConditions{});
                  }}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace stewartlab
