// Every law on the plate-only nominal plant with exact knowledge (no friction, no disturbance,
// no noise): from the home pose against a reference that starts 0.25 m away in Y, the true
// error enters a small set and stays there. Bounds over [2, 3] s, per law, from its structure:
//   terminal sliding laws (TSMC prototype, CTSMC) and computed torque: |e_i| < 1e-4;
//   robust nonlinear: on its linear surface e_dot = -Lambda~ e the error decays only as
//     exp(-t) (Lambda~ = 1): |e_i(t)| < 0.3 exp(-(t - 0.2));
//   per-leg PID (no model; integral action): |e_i| < 5e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "stewartlab/control/computed_torque.hpp"
#include "stewartlab/control/ctsmc.hpp"
#include "stewartlab/control/leg_pid.hpp"
#include "stewartlab/control/robust_nonlinear.hpp"
#include "stewartlab/control/tsmc_prototype.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/sim/closed_loop.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

struct LawCase {
  const char* name;
  std::function<std::unique_ptr<Controller>(const PlatformModel&)> make;
  std::function<double(double)> bound;  // on max_i |e_i(t)|, for t in [2, 3] s
};

void PrintTo(const LawCase& c, std::ostream* os) { *os << c.name; }

RobustTermParams exact_robust() {
  RobustTermParams p;
  p.rho = {100.0, 0.0, 0.0};
  p.k = 0.1;
  return p;
}

class ConvergenceOnNominalPlant : public ::testing::TestWithParam<LawCase> {};

TEST_P(ConvergenceOnNominalPlant, ErrorEntersASmallSet) {
  const PlatformModel& model = default_model();
  PlatePlant plant(model, PlantConditions{});
  Sensor sensor(VelocityNoiseSpec{}, 1);
  auto controller = GetParam().make(model);
  SinusoidTrajectory trajectory;
  trajectory.offset = model.home_pose;
  trajectory.amplitude << 0.1, 0.25, 0.05, 0.05, 0.05, 0.05;
  trajectory.frequency = Vec6::Constant(3.0);
  trajectory.phase << 0.0, 1.5707963267948966, 0.0, 0.0, 0.0, 0.0;
  RunSpec spec;
  spec.duration = 3.0;
  spec.start_pose = model.home_pose;
  spec.metrics.duration = 3.0;
  const RunResult result = run_closed_loop(model, plant, sensor, *controller, trajectory, spec);
  ASSERT_EQ(result.status, RunStatus::ok) << result.message;
  double worst = 0.0, worst_ratio = 0.0;
  for (std::size_t k = 0; k < result.log.size(); ++k) {
    const double t = result.log.t[k];
    if (t < 2.0) continue;
    const double e = result.log.e[k].cwiseAbs().maxCoeff();
    worst = std::max(worst, e);
    worst_ratio = std::max(worst_ratio, e / GetParam().bound(t));
  }
  std::cout << GetParam().name << ": max |e_i| over [2, 3] s = " << worst << "\n";
  EXPECT_LT(worst_ratio, 1.0) << "the error left its bound";
  // The start really was away from the reference.
  EXPECT_GT(result.log.e.front().cwiseAbs().maxCoeff(), 0.2);
}

INSTANTIATE_TEST_SUITE_P(Laws, ConvergenceOnNominalPlant,
                         ::testing::Values(LawCase{"tsmc_prototype",
                                                   [](const PlatformModel& m) {
                                                     TsmcPrototypeParams p;
                                                     p.robust = exact_robust();
                                                     p.friction_hat.setZero();
                                                     return std::make_unique<TsmcPrototype>(m, p);
                                                   },
                                                   [](double) { return 1e-4; }},
                                           LawCase{
                                               "robust_nonlinear",
                                               [](const PlatformModel& m) {
                                                 RobustNonlinearParams p;
                                                 p.robust = exact_robust();
                                                 p.friction_hat.setZero();
                                                 return std::make_unique<RobustNonlinear>(m, p);
                                               },
                                               [](double t) { return 0.3 * std::exp(-(t - 0.2)); }},
                                           LawCase{"ctsmc",
                                                   [](const PlatformModel& m) {
                                                     CtsmcParams p;
                                                     p.friction_hat.setZero();
                                                     return std::make_unique<Ctsmc>(m, p);
                                                   },
                                                   [](double) { return 1e-4; }},
                                           LawCase{"computed_torque",
                                                   [](const PlatformModel& m) {
                                                     ComputedTorqueParams p;
                                                     p.friction_hat.setZero();
                                                     return std::make_unique<ComputedTorque>(m, p);
                                                   },
                                                   [](double) { return 1e-4; }},
                                           LawCase{"leg_pid",
                                                   [](const PlatformModel& m) {
                                                     LegPidParams p;
                                                     p.preload = LegPidParams::demo_preload(m);
                                                     return std::make_unique<LegPid>(m, p);
                                                   },
                                                   [](double) { return 5e-3; }}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace stewartlab
