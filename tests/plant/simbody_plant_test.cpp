// The Simbody plant in time: energy conservation and dissipation, agreement with the nominal
// plate plant when the legs are massless, the demo PID's violent start on the default setting,
// and one plant per thread.
#include "stewartlab/plant/simbody_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "stewartlab/plant/plate_plant.hpp"
#include "support/paper_run.hpp"
#include "support/sanitized.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

// Thrown upwards and spinning slowly, so that it rises and falls back within the stroke in 1 s.
Vec6 launch_rate() { return (Vec6() << 0.1, -0.05, 1.0, 0.1, -0.05, 0.1).finished(); }

TEST(SimbodyPlant, EnergyIsConservedWithoutFrictionOrActuation) {
  SimbodyPlant plant(default_model(), PlantConditions{}, testing::tight_integrator());
  plant.reset(default_model().home_pose, launch_rate());
  const double E0 = plant.state().energy;
  double drift = 0.0;
  for (int k = 1; k <= 100; ++k) {
    plant.advance_to(0.01 * k);
    drift = std::max(drift, std::abs(plant.state().energy - E0));
  }
  std::cout << "energy drift over 1 s: " << drift << " J of " << E0 << " J\n";
  EXPECT_LT(drift, 1e-6 * std::abs(E0));
  // It moved: the test is not run at rest.
  EXPECT_GT((plant.state().q - default_model().home_pose).norm(), 0.05);
}

TEST(SimbodyPlant, FrictionOnlyRemovesEnergy) {
  PlantConditions c;
  c.friction.coulomb = Vec6::Constant(1000.0);
  c.friction.smoothing_velocity = 1e-3;
  SimbodyPlant plant(default_model(), c, testing::tight_integrator());
  plant.reset(default_model().home_pose, launch_rate());
  double previous = plant.state().energy;
  const double E0 = previous;
  for (int k = 1; k <= 100; ++k) {
    plant.advance_to(0.01 * k);
    EXPECT_LE(plant.state().energy, previous + 1e-9 * std::abs(E0)) << "t = " << 0.01 * k;
    previous = plant.state().energy;
  }
  EXPECT_LT(previous, E0 - 100.0);  // and it did remove some
}

TEST(SimbodyPlant, MasslessLegsMatchTheNominalPlateModel) {
  // Open loop under constant forces: the Simbody plate (legs massless) against integrating
  // M0 q_ddot + C0 q_dot + G0 = J^T f with Dormand-Prince.
  PlantConditions c;
  c.leg_mass_scale.setZero();
  SimbodyPlant simbody(default_model(), c, testing::tight_integrator());
  PlatePlant nominal(default_model(), c);
  const Vec6 q0 = default_model().home_pose;
  const Vec6 rate = (Vec6() << 0.05, -0.02, 0.1, 0.05, 0.02, -0.05).finished();
  Vec6 f;
  f << 3300.0, 3000.0, 3200.0, 3100.0, 2950.0, 3250.0;
  simbody.reset(q0, rate);
  nominal.reset(q0, rate);
  simbody.set_actuator_forces(f);
  nominal.set_actuator_forces(f);
  double worst = 0.0;
  for (int k = 1; k <= 100; ++k) {
    simbody.advance_to(0.01 * k);
    nominal.advance_to(0.01 * k);
    worst = std::max(worst, (simbody.state().q - nominal.state().q).cwiseAbs().maxCoeff());
  }
  std::cout << "max |q_simbody - q_nominal| over 1 s: " << worst << "\n";
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT((simbody.state().q - q0).norm(), 0.05);
}

// The demo PID's start (studies/paper.toml's leg_pid: forces up to 770 kN against the 0.25 m
// initial error) with the legs at 0.7 of their mass, the low end of the robustness study's range,
// over the transient's first 0.1 s (where the runs depart most from each other). Fixed 1 ms RK2
// steps (plant.fixed_step) open the loops there (1.5e-5 m at 0.03 s: the run diverges); the
// error-controlled default shortens those steps and follows a tight run.
TEST(SimbodyPlant, DemoPidStartWithLightLegsStaysClosedOnTheDefaultSetting) {
  const LoadedStudy study = testing::paper_study("leg_pid");
  PlantConditions light_legs = study.spec.conditions;
  light_legs.leg_mass_scale.setConstant(0.7);
  const auto run = [&](const IntegratorSpec& integrator) {
    SimbodyPlant plant(study.model, light_legs, integrator);
    return testing::run_paper_controller(study, plant, 0.1);
  };
  IntegratorSpec fixed_1ms;  // the default before error control, projection threshold included
  fixed_1ms.kind = IntegratorKind::runge_kutta_2;
  fixed_1ms.fixed_step = 1e-3;
  fixed_1ms.accuracy = 1e-3;
  const RunResult fixed = run(fixed_1ms);
  EXPECT_EQ(fixed.status, RunStatus::diverged) << "fixed 1 ms steps must fail on this start";

  const RunResult ours = run(IntegratorSpec{});
  const RunResult tight = run(testing::tight_integrator());
  ASSERT_EQ(ours.status, RunStatus::ok) << ours.message;
  ASSERT_EQ(tight.status, RunStatus::ok) << tight.message;
  ASSERT_EQ(ours.log.size(), tight.log.size());
  const auto [position, angle] = testing::largest_pose_deviation(ours.log, tight.log);
  const double loop_opening =
      *std::max_element(ours.log.constraint_error.begin(), ours.log.constraint_error.end());
  std::cout << "default against the tight run over 0.1 s: " << position << " m, " << angle
            << " rad; loops closed to " << loop_opening << " m\n";
  // Measured 2.0e-7 m and 3.7e-7 rad, while the plate moves 0.25 m (RK2 at accuracy 1e-3, the
  // default before, was 1.7e-5 m and 3.0e-5 rad; fixed 1 ms steps on the nominal legs, which
  // they survive, are 3.7e-5 m and 7.8e-5 rad from it over 0.3 s).
  EXPECT_LT(position, 1e-6);
  EXPECT_LT(angle, 1e-6);
  EXPECT_LT(loop_opening, 1e-7);  // a tenth of the bound at which a run ends as diverged
}

// The default on every law of studies/paper.toml (its friction, noise and reference) against a
// tight run, over the start: the 0.25 m initial error's transient and the laws' first switching,
// where the closed loops depart from the tight run most (kWindow below). The previous default,
// RK2 at accuracy 1e-3, is run too: its deviation shows that the window sees the error this
// default removes.
TEST(SimbodyPlant, TheDefaultStaysWithin1e6OfATightRunOnEveryPaperLaw) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  constexpr double kWindow = 1.0;  // s
  IntegratorSpec before;
  before.accuracy = 1e-3;
  before.kind = IntegratorKind::runge_kutta_2;
  double worst_before = 0.0;
  for (const char* law :
       {"tsmc_prototype", "robust_nonlinear", "ctsmc", "leg_pid", "computed_torque"}) {
    const LoadedStudy study = testing::paper_study(law);
    const auto run = [&](const IntegratorSpec& integrator) {
      SimbodyPlant plant(study.model, study.spec.conditions, integrator);
      return testing::run_paper_controller(study, plant, kWindow);
    };
    const RunResult tight = run(testing::tight_integrator());
    const RunResult ours = run(IntegratorSpec{});
    const RunResult old = run(before);
    ASSERT_EQ(tight.status, RunStatus::ok) << law << ": " << tight.message;
    ASSERT_EQ(ours.status, RunStatus::ok) << law << ": " << ours.message;
    ASSERT_EQ(ours.log.size(), tight.log.size()) << law;
    const auto [position, angle] = testing::largest_pose_deviation(ours.log, tight.log);
    const auto [old_position, old_angle] = testing::largest_pose_deviation(old.log, tight.log);
    std::cout << law << ": default " << position << " m, " << angle << " rad; accuracy 1e-3 "
              << old_position << " m, " << old_angle << " rad\n";
    EXPECT_LT(position, 1e-6) << law;
    EXPECT_LT(angle, 1e-6) << law;
    worst_before = std::max({worst_before, old_position, old_angle});
  }
  EXPECT_GT(worst_before, 1e-6) << "the window no longer shows the previous default's error";
}

// A 0.3 s run with changing forces, returning the final pose.
Vec6 short_run(const PlatformModel& model) {
  PlantConditions c;
  c.friction.coulomb = Vec6::Constant(1000.0);
  c.friction.smoothing_velocity = 1e-3;
  SimbodyPlant plant(model, c);
  plant.reset(model.home_pose, Vec6::Zero());
  for (int k = 0; k < 300; ++k) {
    plant.set_actuator_forces(Vec6::Constant(4500.0 + 500.0 * std::sin(0.05 * k)));
    plant.advance_to((k + 1) * 1e-3);
  }
  return plant.state().q;
}

TEST(SimbodyPlant, OnePlantPerThreadGivesTheSameNumbersAsOneAfterAnother) {
  const Vec6 a = short_run(default_model());
  const Vec6 b = short_run(default_model());
  Vec6 ta, tb;
  std::thread first([&] { ta = short_run(default_model()); });
  std::thread second([&] { tb = short_run(default_model()); });
  first.join();
  second.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(ta, a);
  EXPECT_EQ(tb, a);
}

}  // namespace
}  // namespace stewartlab
