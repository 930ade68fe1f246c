// What keeping a trial's signals costs, and where the cost goes: the paper study's 5 s
// computed-torque run on the task-space plant (studies/paper.toml, 1 kHz log), kTrials trials on
// one worker thread, CPU time of the whole process.
//   build/bench/kept_signals_bench --benchmark_repetitions=5
// BM_Runs: the runs alone (no file), signals logged (1) or not (0): the log's construction.
// BM_Study: the study with its results file and journal, every trial's signals kept (-1) or
// none (0): the kept trial's whole cost, whose ratio issue 23 bounds at 1.5. What remains of
// the difference after BM_Runs' is the file's: conversions to rows, HDF5's filters and writes,
// the journal (docs/validation/kept-signals.md splits it further with perf).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "stewartlab/io/study_file.hpp"
#include "stewartlab/study/study_runner.hpp"

namespace stewartlab {
namespace {

constexpr std::int64_t kTrials = 4;

LoadedStudy paper_run(std::int64_t timeseries) {
  StudyOverrides overrides;
  overrides.trials = kTrials;
  overrides.timeseries = timeseries;
  overrides.plant = "task_space";
  overrides.controllers = {"computed_torque"};
  overrides.settings = {"plant.crosscheck_every=0"};
  return load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", overrides);
}

// state.range(0): 1 logs every trial's signals, 0 none.
void BM_Runs(benchmark::State& state) {
  const LoadedStudy study = paper_run(state.range(0) ? -1 : 0);
  const StudyContext context = study_context(study);
  for (auto _ : state) {
    for (std::int64_t id = 0; id < kTrials; ++id) {
      benchmark::DoNotOptimize(run_study_trial(study, context, id));
    }
  }
}

// state.range(0): trials whose signals are kept (0: none, -1: all).
void BM_Study(benchmark::State& state) {
  const LoadedStudy study = paper_run(state.range(0));
  const std::string out = "/tmp/stewartlab-kept-signals-bench.h5";
  StudyOptions options;
  options.out = out;
  options.threads = 1;
  options.overwrite = true;
  for (auto _ : state) benchmark::DoNotOptimize(run_study(study, options));
  std::remove(out.c_str());
}

// Iterations(1) with repetitions: each repetition is one pass of every benchmark in turn
// (--benchmark_enable_random_interleaving), so that a slow spell of the shared machine falls on
// all of them alike.
BENCHMARK(BM_Runs)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);
BENCHMARK(BM_Study)
    ->Arg(0)
    ->Arg(-1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace
}  // namespace stewartlab

BENCHMARK_MAIN();
