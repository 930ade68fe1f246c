// The trial runner ends a run that goes wrong with a status and the metrics so far, never with a
// crash: a plate left without forces falls out of the stroke; a controller giving NaN forces is
// caught; a too-tight constraint bound is reported as divergence; a plant that fails once its
// motion has left the stroke ends the run at the stroke limit.
#include "stewartlab/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <limits>
#include <memory>

#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

struct ConstantForce final : Controller {
  Vec6 force;
  explicit ConstantForce(const Vec6& f) : force(f) {}
  ControlOutput compute(const Measurement&, const Reference&, double) override {
    return {force, Vec6::Zero()};
  }
};

RunSpec two_seconds() {
  RunSpec spec;
  spec.duration = 2.0;
  spec.metrics.duration = 2.0;
  spec.start_pose = default_model().home_pose;
  return spec;
}

SinusoidTrajectory at_home() {
  SinusoidTrajectory t;
  t.offset = default_model().home_pose;
  return t;
}

TEST(Trial, FallingPlateEndsAtTheStrokeLimitWithMetricsSoFar) {
  PlatePlant plant(default_model(), PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce none(Vec6::Zero());
  const RunResult r =
      run_closed_loop(default_model(), plant, sensor, none, at_home(), two_seconds());
  EXPECT_EQ(r.status, RunStatus::stroke_limit);
  EXPECT_NE(r.message.find("outside the stroke"), std::string::npos) << r.message;
  // Free fall: z = 2 - g t^2 / 2 reaches the base plane at 0.64 s; a leg leaves its stroke around
  // then (the legs' horizontal reach, 2.44 m, is close to the shortest stroke, 2.37 m).
  EXPECT_GT(r.metrics.duration, 0.4);
  EXPECT_LT(r.metrics.duration, 2.0);
  EXPECT_GT(r.metrics.itse[2], 0.0);
  EXPECT_EQ(r.log.size(), r.log.t.size());
  EXPECT_NEAR(r.log.t.back(), r.metrics.duration, 1e-12);
}

TEST(Trial, NonFiniteForceIsReportedAsDivergence) {
  PlatePlant plant(default_model(), PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce nan(Vec6::Constant(std::numeric_limits<double>::quiet_NaN()));
  const RunResult r =
      run_closed_loop(default_model(), plant, sensor, nan, at_home(), two_seconds());
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_NE(r.message.find("not finite"), std::string::npos) << r.message;
  // Diverged at t = 0: nothing was simulated, so no metric may look like perfect tracking.
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isnan(r.metrics.itse[i])) << i;
    EXPECT_TRUE(std::isnan(r.metrics.max_abs_error_final[i])) << i;
  }
}

TEST(Trial, ARunThatWouldSimulateNothingIsRefused) {
  PlatePlant plant(default_model(), PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce none(Vec6::Zero());
  RunSpec spec = two_seconds();
  spec.duration = 1e-7;
  EXPECT_THROW(run_closed_loop(default_model(), plant, sensor, none, at_home(), spec),
               std::invalid_argument);
  spec.duration = 1e300;
  EXPECT_THROW(run_closed_loop(default_model(), plant, sensor, none, at_home(), spec),
               std::invalid_argument);
  EXPECT_FALSE(run_spec_violation(two_seconds()).has_value());
}

TEST(Trial, AnAbandonedRunEndsAtOnce) {
  PlatePlant plant(default_model(), PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce none(Vec6::Zero());
  const std::atomic<bool> abandon{true};
  const RunResult r =
      run_closed_loop(default_model(), plant, sensor, none, at_home(), two_seconds(), &abandon);
  EXPECT_EQ(r.status, RunStatus::error);
  EXPECT_NE(r.message.find("abandoned"), std::string::npos) << r.message;
  EXPECT_DOUBLE_EQ(r.metrics.duration, 0.0);
}

TEST(Trial, ConstraintErrorAboveItsBoundIsReportedAsDivergence) {
  SimbodyPlant plant(default_model(), PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce hold(Vec6::Constant(4078.79));
  RunSpec spec = two_seconds();
  spec.limits.max_constraint_error = 1e-300;  // any error at all
  spec.start_rate[0] = 0.3;
  const RunResult r = run_closed_loop(default_model(), plant, sensor, hold, at_home(), spec);
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_NE(r.message.find("constraint error"), std::string::npos) << r.message;
}

// Fails on its first advance, as an integrator that cannot follow a runaway motion does, after
// reaching a state with leg 3 at `leg3_length`.
struct FailingPlant final : Plant {
  double leg3_length;
  PlantState s;
  explicit FailingPlant(double length) : leg3_length(length) {}
  void reset(const Vec6& q, const Vec6& q_dot) override {
    s.q = q;
    s.q_dot = q_dot;
    s.leg_length = leg_lengths(default_model(), q);
  }
  void set_actuator_forces(const Vec6&) override {}
  void advance_to(double t) override {
    s.t = 0.25 * t;  // where it got to
    s.leg_length[2] = leg3_length;
    throw std::runtime_error("cannot advance");
  }
  const PlantState& state() const override { return s; }
};

TEST(Trial, APlantFailingOutsideTheStrokeEndsTheRunAtTheStrokeLimit) {
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce none(Vec6::Zero());
  FailingPlant out(6.0);  // the stroke ends at 4.73 m
  const RunResult r = run_closed_loop(default_model(), out, sensor, none, at_home(), two_seconds());
  EXPECT_EQ(r.status, RunStatus::stroke_limit);
  EXPECT_NE(r.message.find("leg 3 length 6 m is outside the stroke"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("cannot advance"), std::string::npos) << r.message;
  // Within its range, the failure is the plant's: an error.
  FailingPlant inside(3.0);
  const RunResult e =
      run_closed_loop(default_model(), inside, sensor, none, at_home(), two_seconds());
  EXPECT_EQ(e.status, RunStatus::error);
  EXPECT_EQ(e.message, "cannot advance");
}

TEST(Trial, StartOutsideTheWorkspaceIsAnErrorStatus) {
  PlatePlant plant(default_model(), PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce none(Vec6::Zero());
  RunSpec spec = two_seconds();
  spec.start_pose[2] = 5.0;
  const RunResult r = run_closed_loop(default_model(), plant, sensor, none, at_home(), spec);
  EXPECT_EQ(r.status, RunStatus::error);
  EXPECT_NE(r.message.find("outside the stroke"), std::string::npos) << r.message;
}

// Every plant under forces or friction its integrator cannot follow (a 1e300 N command; the
// largest friction a study takes, 1e9 N, sticking the legs within a stiff band): the run ends as
// diverged within a few control periods' bounded work, never in an integration without end.
struct StiffCase {
  const char* plant;
  std::function<std::unique_ptr<Plant>(const PlantConditions&)> make;
};

class StiffInput : public ::testing::TestWithParam<StiffCase> {};

// Runs 0.05 s under `force`; returns the run's result after checking that it ended early and
// soon: within the first control periods, each bounded to plant_step_limit steps (10000 at
// 1 kHz). The wall-time bound is generous (a loaded machine): without the limit the plate plant
// integrated these runs without end and Simbody took minutes.
RunResult expect_bounded_end(Plant& plant, const Vec6& force) {
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ConstantForce push(force);
  RunSpec spec = two_seconds();
  spec.duration = spec.metrics.duration = 0.05;
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = run_closed_loop(default_model(), plant, sensor, push, at_home(), spec);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(r.status, RunStatus::ok) << r.message;
  EXPECT_LT(r.log.t.size(), 5u) << r.message;  // ended in the first control periods
  EXPECT_LT(seconds, 60.0);
  return r;
}

TEST_P(StiffInput, AHugeForceEndsTheRunEarly) {
  // Diverged at the step limit, or as a non-finite state: either way it ends.
  const auto plant = GetParam().make(PlantConditions{});
  expect_bounded_end(*plant, Vec6::Constant(1e300));
}

TEST_P(StiffInput, TheLargestFrictionEndsTheRunAsDivergedQuickly) {
  PlantConditions stiff;
  stiff.friction.coulomb.setConstant(1e9);
  stiff.friction.smoothing_velocity = 0.01;
  const auto plant = GetParam().make(stiff);
  // Its stiff band, 1e9 N / 0.01 m/s on a plate of 1217 kg, has an eigenvalue near 1e8 / s:
  // explicit steps of about 1e-8 s, some 1e5 per control period.
  const RunResult r = expect_bounded_end(*plant, Vec6::Constant(4078.79));
  EXPECT_EQ(r.status, RunStatus::diverged) << r.message;
  EXPECT_NE(r.message.find("integration steps in one control period"), std::string::npos)
      << r.message;
}

INSTANTIATE_TEST_SUITE_P(
    Trial, StiffInput,
    ::testing::Values(
        StiffCase{"plate",
                  [](const PlantConditions& c) -> std::unique_ptr<Plant> {
                    return std::make_unique<PlatePlant>(default_model(), c);
                  }},
        StiffCase{"task_space",
                  [](const PlantConditions& c) -> std::unique_ptr<Plant> {
                    return std::make_unique<TaskSpacePlant>(default_model(), c);
                  }},
        StiffCase{"simbody",
                  [](const PlantConditions& c) -> std::unique_ptr<Plant> {
                    return std::make_unique<SimbodyPlant>(default_model(), c);
                  }}),
    [](const auto& info) { return std::string(info.param.plant); });

}  // namespace
}  // namespace stewartlab
