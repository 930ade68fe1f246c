// The Simbody plant's integrator settings on a study's own runs: every law of the study on its
// first trials (their draws, noise and reference, as `stewartlab study` runs them), each run on
// Simbody at every setting below and at a tight one (RK-Merson, accuracy 1e-9, constraint
// tolerance 1e-12). Per law: the largest deviation of the pose from the tight run over the
// trials (m over X, Y, Z; rad over the angles; each axis on the control grid, as the study's
// cross-check compares) and the CPU time per run. The repeats go round the settings (each
// setting once per round, one thread), so that a slow spell of a shared machine falls on every
// setting alike: the CPU ratios to the first row hold within one run, whole rows may not.
//   build/bench/simbody_accuracy_bench [STUDY [TRIALS [REPEATS]]]
//   (default studies/paper.toml, 1 trial, 1 repeat; the runs are timed with their signals kept)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/crosscheck.hpp"

using namespace stewartlab;

namespace {

struct Setting {
  const char* label;
  IntegratorSpec integrator;
};

IntegratorSpec error_controlled(IntegratorKind kind, double accuracy,
                                double constraint_tolerance = 1e-8) {
  IntegratorSpec s;
  s.kind = kind;
  s.fixed_step = 0.0;
  s.accuracy = accuracy;
  s.constraint_tolerance = constraint_tolerance;
  return s;
}

// The study on Simbody with `integrator`, every trial's signals kept at every control period.
LoadedStudy on_simbody(const LoadedStudy& study, const IntegratorSpec& integrator) {
  LoadedStudy out = study;
  out.spec.plant = PlantKind::simbody;
  out.spec.integrator = integrator;
  out.spec.timeseries = -1;
  out.spec.run.log_every = 1;
  return out;
}

struct Row {
  Vec6 deviation = Vec6::Zero();  // largest over the trials, per axis
  std::vector<double> cpu;        // s per run, summed over the trials, one per repeat
  int failed = 0;                 // runs that did not end ok (or ended before the tight one)
};

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : STEWARTLAB_SOURCE_DIR "/studies/paper.toml";
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 1;
  const LoadedStudy study = load_study(path);
  const int trials = static_cast<int>(
      std::clamp<std::int64_t>(argc > 2 ? std::atoi(argv[2]) : 1, 1, study.spec.trials));
  const StudyContext context = study_context(study);
  const std::vector<Setting> settings = {
      {"rk2, accuracy 1e-3 (the first default)",
       error_controlled(IntegratorKind::runge_kutta_2, 1e-3)},
      {"default", IntegratorSpec{}},
      {"rk2, accuracy 1e-5", error_controlled(IntegratorKind::runge_kutta_2, 1e-5)},
      {"rk2, accuracy 3e-6", error_controlled(IntegratorKind::runge_kutta_2, 3e-6)},
      {"rk3, accuracy 3e-5", error_controlled(IntegratorKind::runge_kutta_3, 3e-5)},
      {"rk3, accuracy 1e-5 (the default before)",
       error_controlled(IntegratorKind::runge_kutta_3, 1e-5)},
      {"rk3, accuracy 3e-6", error_controlled(IntegratorKind::runge_kutta_3, 3e-6)},
      {"rk3, accuracy 1e-5, constraints 1e-6",
       error_controlled(IntegratorKind::runge_kutta_3, 1e-5, 1e-6)},
      {"rk_merson, accuracy 1e-4", error_controlled(IntegratorKind::runge_kutta_merson, 1e-4)},
      {"semi_explicit_euler2, accuracy 1e-5",
       error_controlled(IntegratorKind::semi_explicit_euler_2, 1e-5)},
      {"verlet, accuracy 1e-5", error_controlled(IntegratorKind::verlet, 1e-5)},
  };
  IntegratorSpec tight = error_controlled(IntegratorKind::runge_kutta_merson, 1e-9);
  tight.constraint_tolerance = 1e-12;
  const LoadedStudy reference = on_simbody(study, tight);
  std::vector<LoadedStudy> runs;
  for (const Setting& s : settings) runs.push_back(on_simbody(study, s.integrator));

  const std::size_t laws = study.spec.controllers.size();
  std::vector<std::vector<Row>> rows(laws, std::vector<Row>(settings.size()));
  for (auto& law : rows) {
    for (Row& row : law) row.cpu.assign(repeats, 0.0);
  }
  for (int id = 0; id < trials; ++id) {
    const TrialOutcome trial = prepare_trial(reference.spec, id);
    for (std::size_t c = 0; c < laws; ++c) {
      const RunResult tight_run = run_controller(reference, context, trial, c).result;
      if (tight_run.status != RunStatus::ok) {
        std::fprintf(stderr, "trial %d, %s: the tight run failed: %s\n", id,
                     study.spec.controllers[c].name.c_str(), tight_run.message.c_str());
        return 1;
      }
      for (int r = 0; r < repeats; ++r) {
        for (std::size_t s = 0; s < settings.size(); ++s) {
          const std::clock_t start = std::clock();
          const RunResult result = run_controller(runs[s], context, trial, c).result;
          Row& row = rows[c][s];
          row.cpu[r] += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
          if (r > 0) continue;
          if (result.status != RunStatus::ok) ++row.failed;
          row.deviation =
              row.deviation.cwiseMax(compare_runs(result.log, tight_run.log).pose);
        }
      }
    }
  }
  std::printf("%s, trials 0 .. %d, CPU median of %d, per run; ratio: to the first row\n\n",
              path.c_str(), trials - 1, repeats);
  std::printf("%-18s %-42s %12s %12s %10s %7s\n", "law", "setting", "max |dp| m",
              "max |da| rad", "cpu s/run", "ratio");
  for (std::size_t c = 0; c < laws; ++c) {
    std::vector<double> medians;
    for (Row& row : rows[c]) {
      std::sort(row.cpu.begin(), row.cpu.end());
      medians.push_back(row.cpu[row.cpu.size() / 2] / trials);
    }
    for (std::size_t s = 0; s < settings.size(); ++s) {
      const Row& row = rows[c][s];
      std::printf("%-18s %-42s %12.2e %12.2e %10.3f %7.2f%s\n",
                  study.spec.controllers[c].name.c_str(), settings[s].label,
                  row.deviation.head<3>().maxCoeff(), row.deviation.tail<3>().maxCoeff(),
                  medians[s], medians[s] / medians[0],
                  row.failed ? "  (runs not ok)" : "");
    }
  }
  return 0;
}
