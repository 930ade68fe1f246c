// Cost and accuracy of the paper's three switching laws (TSMC prototype, robust nonlinear,
// CTSMC) on the task-space plant: studies/paper.toml's trial 0 as `stewartlab study` runs it
// (its draws, noise and reference), each law's 5 s run timed without signals (as a study's
// unkept trials), then once logged at every control period and compared with a tight Simbody run
// (RK-Merson, accuracy 1e-9, constraint tolerance 1e-12) and with the task-space plant at
// absolute tolerance 1e-12 (its own integration error alone). The repeats go round the laws.
// The ITSE summed over the axes, to 17 digits, tells whether a change kept the runs bit-identical.
//   build/bench/switching_law_cost_bench [REPEATS [--cost-only [LAW]]]
//   (default 7 repeats; --cost-only: the timed runs alone, no references, of one law if named,
//    for `valgrind --tool=callgrind --toggle-collect='stewartlab::run_closed_loop*'`, whose call
//    count of stewartlab::full_dynamics is the right-hand side's evaluations)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <vector>

#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/crosscheck.hpp"

using namespace stewartlab;

namespace {

LoadedStudy paper_study(PlantKind plant, bool logged) {
  StudyOverrides o;
  o.controllers = {"tsmc_prototype", "robust_nonlinear", "ctsmc"};
  LoadedStudy study = load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", o);
  study.spec.plant = plant;
  study.spec.crosscheck.every = 0;
  study.spec.timeseries = logged ? -1 : 0;
  study.spec.run.log_every = 1;
  return study;
}

TaskSpacePlantMaker task_space_at(double absolute_tolerance) {
  return [absolute_tolerance](const PlatformModel& model, const PlantConditions& conditions) {
    TaskSpacePlantOptions options;
    options.absolute_tolerance = absolute_tolerance;
    return std::unique_ptr<Plant>(new TaskSpacePlant(model, conditions, options));
  };
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const bool cost_only = argc > 2 && std::strcmp(argv[2], "--cost-only") == 0;
  const char* only_law = cost_only && argc > 3 ? argv[3] : nullptr;
  const LoadedStudy timed = paper_study(PlantKind::task_space, false);
  const StudyContext context = study_context(timed);
  const std::size_t laws = timed.spec.controllers.size();
  const TrialOutcome unlogged = prepare_trial(timed.spec, 0);

  std::vector<std::vector<double>> cpu(laws);
  std::vector<double> itse(laws);
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t c = 0; c < laws; ++c) {
      if (only_law && timed.spec.controllers[c].name != only_law) continue;
      const std::clock_t start = std::clock();
      const RunResult result = run_controller(timed, context, unlogged, c).result;
      cpu[c].push_back(static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
      itse[c] = result.metrics.itse.sum();
      if (result.status != RunStatus::ok) {
        std::fprintf(stderr, "%s: the run failed: %s\n", timed.spec.controllers[c].name.c_str(),
                     result.message.c_str());
        return 1;
      }
    }
  }
  std::printf("studies/paper.toml, trial 0, task-space plant, CPU median of %d per 5 s run\n\n",
              repeats);
  std::printf("%-18s %24s %10s %14s %14s %14s %14s\n", "law", "ITSE sum", "cpu ms",
              "simbody |dp| m", "simbody |da|", "1e-12 |dp| m", "1e-12 |da|");
  const LoadedStudy logged = paper_study(PlantKind::task_space, true);
  const LoadedStudy simbody = [] {
    LoadedStudy s = paper_study(PlantKind::simbody, true);
    s.spec.integrator.kind = IntegratorKind::runge_kutta_merson;
    s.spec.integrator.fixed_step = 0.0;
    s.spec.integrator.accuracy = 1e-9;
    s.spec.integrator.constraint_tolerance = 1e-12;
    return s;
  }();
  const TrialOutcome trial = prepare_trial(logged.spec, 0);
  const TaskSpacePlantMaker tight_task_space = task_space_at(1e-12);
  for (std::size_t c = 0; c < laws; ++c) {
    if (cpu[c].empty()) continue;
    std::sort(cpu[c].begin(), cpu[c].end());
    std::printf("%-18s %24.17g %10.2f", timed.spec.controllers[c].name.c_str(), itse[c],
                1e3 * cpu[c][cpu[c].size() / 2]);
    if (!cost_only) {
      const SignalLog fast = run_controller(logged, context, trial, c).result.log;
      const Vec6 to_simbody =
          compare_runs(fast, run_controller(simbody, context, trial, c).result.log).pose;
      const Vec6 to_tight =
          compare_runs(
              fast,
              run_controller(logged, context, trial, c, nullptr, &tight_task_space).result.log)
              .pose;
      std::printf(" %14.2e %14.2e %14.2e %14.2e", to_simbody.head<3>().maxCoeff(),
                  to_simbody.tail<3>().maxCoeff(), to_tight.head<3>().maxCoeff(),
                  to_tight.tail<3>().maxCoeff());
    }
    std::printf("\n");
  }
  return 0;
}
