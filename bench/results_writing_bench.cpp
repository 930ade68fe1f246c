// The results file's writing overhead: a study's wall time with its file (signals kept for no
// trial, or for every trial) against the same trials run without any file.
//   build/bench/results_writing_bench
// The study: tests/data/short-study.toml (Simbody plant, 0.3 s runs, two controllers), 8
// trials on one worker thread. CPU time of the whole process (every thread): on a shared machine
// the wall time mostly measures the other processes.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab {
namespace {

constexpr std::int64_t kTrials = 8;

LoadedStudy short_study(std::int64_t timeseries) {
  StudyOverrides overrides;
  overrides.trials = kTrials;
  overrides.timeseries = timeseries;
  return load_study(STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml", overrides);
}

void BM_StudyWithoutFile(benchmark::State& state) {
  const LoadedStudy study = short_study(0);
  for (auto _ : state) {
    const StudyContext context = study_context(study);  // as run_study does
    for (std::int64_t id = 0; id < kTrials; ++id) {
      benchmark::DoNotOptimize(run_study_trial(study, context, id));
    }
  }
}

// state.range(0): trials whose signals are kept (0: none, -1: all).
void BM_StudyWithFile(benchmark::State& state) {
  const LoadedStudy study = short_study(state.range(0));
  const std::string out = "/tmp/stewartlab-results-writing-bench.h5";
  StudyOptions options;
  options.out = out;
  options.threads = 1;
  options.overwrite = true;
  for (auto _ : state) benchmark::DoNotOptimize(run_study(study, options));
  std::remove(out.c_str());
}

BENCHMARK(BM_StudyWithoutFile)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1)
    ->Repetitions(5);
BENCHMARK(BM_StudyWithFile)
    ->Arg(0)
    ->Arg(-1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1)
    ->Repetitions(5);

}  // namespace
}  // namespace stewartlab

BENCHMARK_MAIN();
