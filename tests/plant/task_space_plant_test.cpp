// The task-space plant in time against a tight Simbody closed-chain run (Runge-Kutta-Merson,
// accuracy 1e-10): the same start and the same force law give the same motion to 1e-7 m and
// 1e-7 rad over 5 s, open loop, under a leg-space PD loop and under the TSMC prototype with
// friction, payload, the pulse and scaled legs. Energy is conserved without friction or forces.
#include "stewartlab/plant/task_space_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/sim/closed_loop.hpp"
#include "support/paper_run.hpp"
#include "support/sanitized.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

// The largest |fast - simbody| in position (m) and in any angle (rad), and over how long.
struct Deviation : testing::PoseDeviation {
  double duration = 0.0;  // s, compared over
};

// Both plants from (q0, q_dot0) for `duration` under a 1 kHz zero-order-hold force law of their
// own state, compared at every control instant until then or until a leg leaves its stroke (as
// a trial would end).
Deviation compare(const PlantConditions& c, const Vec6& q0, const Vec6& q_dot0, double duration,
                  const std::function<Vec6(const PlantState&)>& law,
                  const TaskSpacePlantOptions& options = {}) {
  SimbodyPlant simbody(default_model(), c, testing::tight_integrator());
  TaskSpacePlant fast(default_model(), c, options);
  simbody.reset(q0, q_dot0);
  fast.reset(q0, q_dot0);
  Deviation d;
  const int periods = static_cast<int>(std::lround(duration * 1000.0));
  for (int k = 0; k < periods; ++k) {
    simbody.set_actuator_forces(law(simbody.state()));
    fast.set_actuator_forces(law(fast.state()));
    simbody.advance_to((k + 1) * 1e-3);
    fast.advance_to((k + 1) * 1e-3);
    d.include(fast.state().q, simbody.state().q);
    if (stroke_violation(default_model(), simbody.state().leg_length)) break;
  }
  d.duration = simbody.state().t;
  EXPECT_DOUBLE_EQ(fast.state().t, simbody.state().t);
  const double moved = (simbody.state().q - q0).cwiseAbs().maxCoeff();
  std::cout << "largest deviation over " << d.duration << " s: " << d.position << " m, " << d.angle
            << " rad (moved " << moved << ")\n";
  EXPECT_GT(moved, 0.01);  // not compared at rest
  return d;
}

PlantConditions with_payload(double leg_mass_scale) {
  PlantConditions c;
  c.leg_mass_scale.setConstant(leg_mass_scale);
  c.payload.mass = 300.0;
  c.payload.com_offset = Vec3(0.2, -0.1, 0.15);
  c.payload.inertia = Vec3(20.0, 30.0, 40.0).asDiagonal();
  return c;
}

TEST(TaskSpacePlant, OpenLoopFallMatchesSimbody) {
  // No forces: the platform falls, the legs swinging on their joints; 0.45 s is before the first
  // leg leaves its stroke (the plate is then 1 m lower).
  const Vec6 q_dot0 = (Vec6() << 0.1, -0.05, 0.2, 0.1, -0.05, 0.1).finished();
  const Deviation d = compare(PlantConditions{}, default_model().home_pose, q_dot0, 0.45,
                              [](const PlantState&) { return Vec6::Zero(); });
  EXPECT_LT(d.position, 1e-7);
  EXPECT_LT(d.angle, 1e-7);
}

TEST(TaskSpacePlant, HeldStaticForcesWithAPerturbationMatchSimbody) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  // The forces that hold the full plant (payload included) at home, and a small start rate:
  // constant leg forces have no stiffness, so the platform drifts off and tumbles, inside the
  // stroke for over 2 s. The tumble is unstable and grows any step error with the motion (2.2
  // rad here): the default tolerance's 1 ms steps end about 1.4e-7 rad from the reference, and
  // the gap closes slowly with the tolerance (5e-8 rad at 1e-10). At 1e-13 both plants agree to
  // 2e-10: the model is exact in an unstable motion too.
  const PlantConditions c = with_payload(1.0);
  const Vec6 held = SimbodyPlant(default_model(), c).static_forces(default_model().home_pose);
  const Vec6 q_dot0 = (Vec6() << 0.01, -0.005, 0.005, 0.005, -0.01, 0.005).finished();
  TaskSpacePlantOptions tight;
  tight.absolute_tolerance = 1e-13;
  const Deviation d = compare(
      c, default_model().home_pose, q_dot0, 5.0, [&](const PlantState&) { return held; }, tight);
  EXPECT_GT(d.duration, 2.0);
  EXPECT_LT(d.position, 1e-9);
  EXPECT_LT(d.angle, 1e-9);
}

TEST(TaskSpacePlant, LegSpacePdLoopMatchesSimbody) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  // Each leg driven to a length that moves sinusoidally about home, with friction in the plant.
  PlantConditions c;
  c.friction.coulomb = Vec6::Constant(1000.0);
  c.friction.smoothing_velocity = 0.01;
  const Vec6 home = leg_lengths(default_model(), default_model().home_pose);
  const Vec6 preload = SimbodyPlant(default_model(), c).static_forces(default_model().home_pose);
  const auto law = [&](const PlantState& s) {
    Vec6 target;
    for (int i = 0; i < kLegCount; ++i) target[i] = home[i] + 0.1 * std::sin(3.0 * s.t + i);
    return Vec6(preload + 2e5 * (target - s.leg_length) - 2e4 * s.leg_rate);
  };
  const Deviation d = compare(c, default_model().home_pose, Vec6::Zero(), 5.0, law);
  EXPECT_LT(d.position, 1e-7);
  EXPECT_LT(d.angle, 1e-7);
}

// A controller of studies/paper.toml (friction, pulse, noise) with a payload and the legs'
// masses scaled, for `duration`.
testing::PoseDeviation paper_run(const std::string& controller_name, double leg_mass_scale,
                                 double duration) {
  const LoadedStudy study = testing::paper_study(controller_name);
  PlantConditions c = study.spec.conditions;
  c.leg_mass_scale.setConstant(leg_mass_scale);
  c.payload = with_payload(leg_mass_scale).payload;
  SimbodyPlant simbody(study.model, c, testing::tight_integrator());
  TaskSpacePlant fast(study.model, c);
  const RunResult a = testing::run_paper_controller(study, simbody, duration),
                    b = testing::run_paper_controller(study, fast, duration);
  EXPECT_EQ(a.status, RunStatus::ok) << a.message;
  EXPECT_EQ(b.status, RunStatus::ok) << b.message;
  EXPECT_EQ(a.log.size(), b.log.size());
  const testing::PoseDeviation d = testing::largest_pose_deviation(b.log, a.log);
  std::cout << controller_name << ", leg mass scale " << leg_mass_scale << ": largest deviation "
            << d.position << " m, " << d.angle << " rad\n";
  return d;
}

TEST(TaskSpacePlant, TsmcPrototypeWithLightLegsMatchesSimbody) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  const testing::PoseDeviation d = paper_run("tsmc_prototype", 0.7, 5.0);
  EXPECT_LT(d.position, 1e-7);
  EXPECT_LT(d.angle, 1e-7);
}

TEST(TaskSpacePlant, TsmcPrototypeWithHeavyLegsMatchesSimbody) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  const testing::PoseDeviation d = paper_run("tsmc_prototype", 1.3, 5.0);
  EXPECT_LT(d.position, 1e-7);
  EXPECT_LT(d.angle, 1e-7);
}

TEST(TaskSpacePlant, DemoPidStartMatchesSimbody) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  // The demo PID's start against the 0.25 m initial error: forces up to 770 kN, the violent
  // transient that opened RK2's loops; its first 0.3 s hold the transient.
  const testing::PoseDeviation d = paper_run("leg_pid", 1.0, 0.3);
  EXPECT_LT(d.position, 1e-7);
  EXPECT_LT(d.angle, 1e-7);
}

TEST(TaskSpacePlant, EnergyIsConservedUnderGravityAlone) {
  TaskSpacePlant plant(default_model(), with_payload(1.0));
  plant.reset(default_model().home_pose, (Vec6() << 0.1, -0.05, 1.0, 0.1, -0.05, 0.1).finished());
  const double E0 = plant.state().energy;
  double drift = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    plant.advance_to(1e-3 * k);
    drift = std::max(drift, std::abs(plant.state().energy - E0));
  }
  std::cout << "energy drift over 1 s: " << drift << " J of " << E0 << " J\n";
  EXPECT_LT(drift, 1e-9 * std::abs(E0));
  EXPECT_GT((plant.state().q - default_model().home_pose).norm(), 0.05);  // it moved
}

TEST(TaskSpacePlant, FillsTheLegReadings) {
  TaskSpacePlant plant(default_model(), PlantConditions{});
  const Vec6 q = default_model().home_pose + 0.05 * Vec6::Ones();
  const Vec6 q_dot = (Vec6() << 0.1, 0.2, -0.1, 0.05, 0.0, -0.05).finished();
  plant.reset(q, q_dot);
  const PlantState& s = plant.state();
  EXPECT_EQ(s.leg_length, leg_lengths(default_model(), q));
  EXPECT_LT((s.leg_rate - jacobian(default_model(), q) * q_dot).norm(), 1e-12);
  EXPECT_EQ(s.constraint_error, 0.0);
}

TEST(TaskSpacePlant, RefusesAStartOutsideTheStroke) {
  TaskSpacePlant plant(default_model(), PlantConditions{});
  Vec6 q = default_model().home_pose;
  q[2] = 6.0;  // legs longer than the stroke
  EXPECT_THROW(plant.reset(q, Vec6::Zero()), KinematicsError);
}

}  // namespace
}  // namespace stewartlab
