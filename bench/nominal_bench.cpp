// Cost of the model terms: one evaluation of the nominal M0, C0, G0 and J together (target
// <= 0.5 us, no heap allocation), one of the whole platform's M, C, G and J with legs and a
// payload (full_terms, target <= 1 us, no heap allocation), and one solve J^T x = b (as the
// controllers' J^-T does).
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <type_traits>

#include "allocation_counter.hpp"
#include "stewartlab/geometry/universal_joint.hpp"
#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "stewartlab/plant/task_space_terms.hpp"

namespace {

using namespace stewartlab;

const PlatformModel& model() {
  static const PlatformModel m =
      load_platform_model(STEWARTLAB_SOURCE_DIR "/models/mathworks-stewart.toml");
  return m;
}

Vec6 pose() { return (Vec6() << 0.1, -0.05, 2.1, 0.05, -0.1, 0.2).finished(); }
Vec6 rate() { return (Vec6() << 0.3, 0.1, -0.2, 0.4, 0.1, -0.3).finished(); }

// Reports allocations per iteration made inside the timed loop.
template <class Body>
void run_counting_allocations(benchmark::State& state, Body body) {
  const auto before = bench::allocation_count();
  for (auto _ : state) body();
  state.counters["allocs_per_iter"] = benchmark::Counter(
      static_cast<double>(bench::allocation_count() - before) / state.iterations());
}

void BM_NominalTerms(benchmark::State& state) {
  const PlatformModel& m = model();
  Vec6 q = pose(), q_dot = rate();
  NominalTerms terms;
  run_counting_allocations(state, [&] {
    benchmark::DoNotOptimize(q);
    nominal_terms(m, q, q_dot, terms);
    benchmark::DoNotOptimize(terms);
  });
}
BENCHMARK(BM_NominalTerms);

// The whole platform's terms (Terms: FullTerms or FullDynamics) with the model's legs and a
// payload, at one state.
template <class Terms>
void BM_WholePlatform(benchmark::State& state) {
  const PlatformModel& m = model();
  PlantConditions conditions;
  conditions.payload.mass = 300.0;
  conditions.payload.com_offset = Vec3(0.2, -0.1, 0.15);
  conditions.payload.inertia = Vec3(20.0, 30.0, 40.0).asDiagonal();
  const LegPoints axes = universal_first_axes(m);
  Vec6 q = pose(), q_dot = rate();
  Terms terms;
  LegKinematics kin;
  run_counting_allocations(state, [&] {
    benchmark::DoNotOptimize(q);
    if constexpr (std::is_same_v<Terms, FullTerms>) {
      full_terms(m, conditions, axes, q, q_dot, terms, kin);
    } else {
      full_dynamics(m, conditions, axes, q, q_dot, terms, kin);
    }
    benchmark::DoNotOptimize(terms);
  });
}
BENCHMARK_TEMPLATE(BM_WholePlatform, FullTerms)->Name("BM_FullTerms");
BENCHMARK_TEMPLATE(BM_WholePlatform, FullDynamics)->Name("BM_FullDynamics");

void BM_SolveJTranspose(benchmark::State& state) {
  const Mat6 J = jacobian(model(), pose());
  Vec6 b = rate(), x;
  run_counting_allocations(state, [&] {
    benchmark::DoNotOptimize(b);
    x = J.transpose().partialPivLu().solve(b);
    benchmark::DoNotOptimize(x);
  });
}
BENCHMARK(BM_SolveJTranspose);

}  // namespace

BENCHMARK_MAIN();
