// Cost of one controller evaluation (target: under 1 us for the TSMC prototype, no heap
// allocation), and the wall time of the paper study's three 5 s runs on the Simbody plant.
#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"
#include "stewartlab/control/ctsmc.hpp"
#include "stewartlab/control/robust_nonlinear.hpp"
#include "stewartlab/control/tsmc_prototype.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace {

using namespace stewartlab;

const LoadedStudy& paper() {
  static const LoadedStudy study = [] {
    StudyOverrides o;
    o.controllers = {"tsmc_prototype", "robust_nonlinear", "ctsmc"};
    return load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", o);
  }();
  return study;
}

template <class Law, class Params>
void evaluate(benchmark::State& state) {
  const PlatformModel& model = paper().model;
  Law law(model, Params{});
  Measurement m;
  m.q << 0.1, 0.2, 2.05, 0.02, -0.03, 0.05;
  m.q_dot << 0.3, -0.1, 0.05, 0.1, 0.2, -0.1;
  Reference ref;
  ref.q << 0.12, 0.18, 2.0, 0.0, 0.0, 0.04;
  ref.q_dot << 0.25, 0.0, 0.1, 0.05, 0.1, 0.0;
  const auto before = bench::allocation_count();
  for (auto _ : state) {
    benchmark::DoNotOptimize(m);
    ControlOutput out = law.compute(m, ref, 1e-3);
    benchmark::DoNotOptimize(out);
  }
  state.counters["allocs_per_iter"] = benchmark::Counter(
      static_cast<double>(bench::allocation_count() - before) / state.iterations());
}
BENCHMARK(evaluate<TsmcPrototype, TsmcPrototypeParams>)->Name("BM_TsmcPrototype");
BENCHMARK(evaluate<RobustNonlinear, RobustNonlinearParams>)->Name("BM_RobustNonlinear");
BENCHMARK(evaluate<Ctsmc, CtsmcParams>)->Name("BM_Ctsmc");

// The three laws of the paper study one after another on one thread (trial 0, 5 s each).
void BM_PaperStudyThreeLaws(benchmark::State& state) {
  const StudyContext context = study_context(paper());
  for (auto _ : state) {
    TrialOutcome t = run_study_trial(paper(), context, 0);
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_PaperStudyThreeLaws)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
