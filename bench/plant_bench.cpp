// Cost and accuracy of the plants per integrator setting: wall time per 5 s simulated under a
// 1 kHz zero-order-hold PD loop (computed-torque PD, friction 1000 N in the plant), and the
// largest deviation of the plate's pose from a tight-tolerance Simbody reference run. The
// Simbody settings and the task-space plant's (target: 30x faster than the Simbody default,
// within 1e-7 m) in one run, so that they share the machine's load.
//   build/bench/plant_bench [repeats]      (median of `repeats` runs, default 3)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <memory>
#include <vector>

#include "stewartlab/control/computed_torque.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/sim/closed_loop.hpp"

using namespace stewartlab;

namespace {

struct Setting {
  const char* label;
  std::function<std::unique_ptr<Plant>(const PlatformModel&, const PlantConditions&)> make;
};

Setting simbody(const char* label, const IntegratorSpec& spec) {
  return {label, [spec](const PlatformModel& model, const PlantConditions& conditions) {
            return std::unique_ptr<Plant>(new SimbodyPlant(model, conditions, spec));
          }};
}

Setting task_space(const char* label, double absolute_tolerance, double relative_tolerance) {
  TaskSpacePlantOptions options;
  options.absolute_tolerance = absolute_tolerance;
  options.relative_tolerance = relative_tolerance;
  return {label, [options](const PlatformModel& model, const PlantConditions& conditions) {
            return std::unique_ptr<Plant>(new TaskSpacePlant(model, conditions, options));
          }};
}

IntegratorSpec spec(IntegratorKind kind, double step, double accuracy, double ctol) {
  IntegratorSpec s;
  s.kind = kind;
  s.fixed_step = step;
  s.accuracy = accuracy;
  s.constraint_tolerance = ctol;
  return s;
}

// With `logged`, every control period's signals are kept (for the deviations); the timed runs
// keep none, as a study's runs do, so that the log's allocation is not counted as plant time.
RunResult run(const PlatformModel& model, const Setting& setting, bool logged) {
  PlantConditions conditions;
  conditions.friction.coulomb = Vec6::Constant(1000.0);
  conditions.friction.smoothing_velocity = 1e-2;
  const std::unique_ptr<Plant> plant = setting.make(model, conditions);
  Sensor sensor(VelocityNoiseSpec{}, 1);
  ComputedTorqueParams params;
  params.friction_hat.setZero();  // sign() compensation would make the loop discontinuous
  ComputedTorque controller(model, params);
  SinusoidTrajectory trajectory;  // the demo's motion, centred at home, at reduced amplitude
  trajectory.offset = model.home_pose;
  trajectory.amplitude << 0.25, 0.125, 0.125, 0.15, 0.15, 0.15;
  trajectory.frequency = Vec6::Constant(3.0);
  trajectory.phase[1] = 1.5707963267948966;
  RunSpec spec;
  spec.duration = 5.0;
  spec.start_pose = trajectory.at(0.0).q;
  spec.start_rate = trajectory.at(0.0).q_dot;
  spec.metrics.duration = 5.0;
  spec.log_every = logged ? 1 : 0;
  return run_closed_loop(model, *plant, sensor, controller, trajectory, spec);
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const PlatformModel model =
      load_platform_model(STEWARTLAB_SOURCE_DIR "/models/mathworks-stewart.toml");
  const RunResult reference =
      run(model, simbody("reference", spec(IntegratorKind::runge_kutta_merson, 0.0, 1e-10, 1e-12)),
          true);
  if (reference.status != RunStatus::ok) {
    std::fprintf(stderr, "reference run failed: %s\n", reference.message.c_str());
    return 1;
  }
  std::printf(
      "reference: rk_merson adaptive, accuracy 1e-10, constraint tolerance 1e-12: "
      "%.2f s\n\n",
      reference.wall_time);
  const std::vector<Setting> settings = {
      simbody("rk2 error-controlled 1e-3 (default)", IntegratorSpec{}),
      simbody("rk2 error-controlled 1e-4", spec(IntegratorKind::runge_kutta_2, 0.0, 1e-4, 1e-8)),
      simbody("rk2, fixed h = 1 ms (plant.fixed_step)",
              spec(IntegratorKind::runge_kutta_2, 1e-3, 1e-3, 1e-8)),
      simbody("rk3, h = 1 ms, ctol 1e-8", spec(IntegratorKind::runge_kutta_3, 1e-3, 1e-3, 1e-8)),
      simbody("rk_merson, h = 1 ms, ctol 1e-8",
              spec(IntegratorKind::runge_kutta_merson, 1e-3, 1e-3, 1e-8)),
      simbody("rk_merson adaptive 1e-5", spec(IntegratorKind::runge_kutta_merson, 0.0, 1e-5, 1e-8)),
      simbody("semi_explicit_euler2, h = 1 ms",
              spec(IntegratorKind::semi_explicit_euler_2, 1e-3, 1e-3, 1e-8)),
      simbody("verlet adaptive 1e-3", spec(IntegratorKind::verlet, 0.0, 1e-3, 1e-8)),
      task_space("task_space, BS 3(2) abs 3e-7 (default)",
                 TaskSpacePlantOptions{}.absolute_tolerance,
                 TaskSpacePlantOptions{}.relative_tolerance),
      task_space("task_space, BS 3(2) abs 1e-8", 1e-8, 0.0),
      task_space("task_space, BS 3(2) abs = rel = 1e-8", 1e-8, 1e-8),
  };
  // CPU time beside wall time: on a shared machine the wall time includes waiting for a core.
  // The repeats go round the settings (each setting once per round), so that a slow spell of the
  // machine falls on every setting alike and the ratios between rows hold within one run.
  std::vector<std::vector<double>> walls(settings.size()), cpus(settings.size());
  std::vector<RunResult> results(settings.size());
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t i = 0; i < settings.size(); ++i) {
      const std::clock_t start = std::clock();
      results[i] = run(model, settings[i], false);
      cpus[i].push_back(static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
      walls[i].push_back(results[i].wall_time);
    }
  }
  std::printf("%-38s %14s %14s %16s %16s\n", "setting", "wall s / 5 s", "cpu s / 5 s", "max |dp| m",
              "max |dangle| rad");
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const Setting& s = settings[i];
    const RunResult& result = results[i];
    const RunResult logged = run(model, s, true);
    if (logged.status != result.status || logged.metrics.itse != result.metrics.itse) {
      std::fprintf(stderr, "%s: the logged run differs from the timed ones\n", s.label);
      return 1;
    }
    std::sort(walls[i].begin(), walls[i].end());
    std::sort(cpus[i].begin(), cpus[i].end());
    double dp = 0.0, da = 0.0;
    for (std::size_t k = 0; k < logged.log.size() && k < reference.log.size(); ++k) {
      const Vec6 d = logged.log.q[k] - reference.log.q[k];
      dp = std::max(dp, d.head<3>().norm());
      da = std::max(da, d.tail<3>().cwiseAbs().maxCoeff());
    }
    std::printf("%-38s %14.3f %14.3f %16.2e %16.2e%s\n", s.label, walls[i][walls[i].size() / 2],
                cpus[i][cpus[i].size() / 2], dp, da,
                result.status == RunStatus::ok ? "" : "  (run failed)");
  }
  return 0;
}
