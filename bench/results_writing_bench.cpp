// The results file's writing overhead: a study's CPU time with its file (signals kept for no
// trial, or for every trial) against the same trials run without any file, on one worker thread.
//   build/bench/results_writing_bench
// Two studies:
// - Short: tests/data/short-study.toml (Simbody plant, 0.3 s runs, two controllers), 8 trials:
//   the file's cost without signals (docs/validation/performance.md).
// - Paper: the paper study's 5 s computed-torque run on the task-space plant (1 kHz log, about
//   2.5 MB of signals per run), 4 trials: what keeping a trial's signals costs
//   (docs/validation/kept-signals.md). Its runs without a file also log (1) or not (0), which
//   separates the log's construction from the file's conversions, filters and writes.
// CPU time of the whole process (every thread): on a shared machine the wall time mostly
// measures the other processes. With --benchmark_enable_random_interleaving=true the repetitions
// go round the cases, so that a slow spell falls on all of them alike.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/freed_memory_reuse.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab {
namespace {

struct BenchStudy {
  const char* file;
  std::int64_t trials;
  std::vector<std::string> controllers;  // empty: the file's
  std::string plant;                     // empty: the file's
  // Without a file: time the study's preparation (study_context, as run_study does: the file's
  // overhead is then the difference) or the runs alone (a trial's own cost).
  bool time_preparation;
};

const BenchStudy kShort{STEWARTLAB_SOURCE_DIR "/tests/data/short-study.toml", 8, {}, "", true};
const BenchStudy kPaper{
    STEWARTLAB_SOURCE_DIR "/studies/paper.toml", 4, {"computed_torque"}, "task_space", false};

// `timeseries`: trials whose signals are kept (0: none, -1: all).
LoadedStudy load(const BenchStudy& bench, std::int64_t timeseries) {
  StudyOverrides overrides;
  overrides.trials = bench.trials;
  overrides.timeseries = timeseries;
  overrides.controllers = bench.controllers;
  overrides.plant = bench.plant;
  overrides.settings = {"plant.crosscheck_every=0"};
  return load_study(bench.file, overrides);
}

// The trials without a file; state.range(0): 1 logs every trial's signals, 0 none.
void without_file(benchmark::State& state, const BenchStudy& bench) {
  keep_freed_memory_for_reuse();  // as run_study's scheduler does
  const LoadedStudy study = load(bench, state.range(0) ? -1 : 0);
  for (auto _ : state) {
    if (!bench.time_preparation) state.PauseTiming();
    const StudyContext context = study_context(study);
    if (!bench.time_preparation) state.ResumeTiming();
    for (std::int64_t id = 0; id < bench.trials; ++id) {
      benchmark::DoNotOptimize(run_study_trial(study, context, id));
    }
  }
}

// The study with its file and journal; state.range(0): trials whose signals are kept.
void with_file(benchmark::State& state, const BenchStudy& bench) {
  const LoadedStudy study = load(bench, state.range(0));
  const std::string out = "/tmp/stewartlab-results-writing-bench.h5";
  StudyOptions options;
  options.out = out;
  options.threads = 1;
  options.overwrite = true;
  for (auto _ : state) benchmark::DoNotOptimize(run_study(study, options));
  std::remove(out.c_str());
}

void BM_ShortWithoutFile(benchmark::State& state) { without_file(state, kShort); }
void BM_ShortWithFile(benchmark::State& state) { with_file(state, kShort); }
void BM_PaperWithoutFile(benchmark::State& state) { without_file(state, kPaper); }
void BM_PaperWithFile(benchmark::State& state) { with_file(state, kPaper); }

void timed(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1)->Repetitions(5);
}

BENCHMARK(BM_ShortWithoutFile)->Arg(0)->Apply(timed);
BENCHMARK(BM_ShortWithFile)->Arg(0)->Arg(-1)->Apply(timed);
BENCHMARK(BM_PaperWithoutFile)->Arg(0)->Arg(1)->Apply(timed);
BENCHMARK(BM_PaperWithFile)->Arg(0)->Arg(-1)->Apply(timed);

}  // namespace
}  // namespace stewartlab

BENCHMARK_MAIN();
