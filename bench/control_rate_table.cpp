// The sampled-data explanation of Theorem 1's residual set (README, "The paper study"): runs
// trial 0 of a study at several control rates and prints, per rate and per law with v, the
// measured max ||s|| and max |e_i| over the final window beside Theorem 1's Delta and the bounds
// (30), (31), as a Markdown table; also the Property 1 bounds the theory uses.
//   build/bench/control_rate_table [STUDY [RATE_HZ...]]
//   (default: studies/paper-control-rate.toml at 1000 2000 5000 10000 20000)
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "stewartlab/error.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/sampled_loop.hpp"

using namespace stewartlab;

int main(int argc, char** argv) {
  try {
    const std::string path =
        argc > 1 ? argv[1] : STEWARTLAB_SOURCE_DIR "/studies/paper-control-rate.toml";
    std::vector<double> rates;
    for (int i = 2; i < argc; ++i) rates.push_back(std::atof(argv[i]));
    if (rates.empty()) rates = {1000.0, 2000.0, 5000.0, 10000.0, 20000.0};

    StudyOverrides o;
    o.control_rate = rates.front();
    const StudyContext context = study_context(load_study(path, o));
    std::printf(
        "Property 1 over the visited poses: M0 %.2f .. %.2f, full plant %.2f .. %.2f "
        "(kg, kg m^2); theory uses %.2f .. %.2f\n\n",
        context.nominal.m_low, context.nominal.m_high, context.full.m_low, context.full.m_high,
        context.m_low, context.m_high);
    std::printf(
        "| rate | law | max ||s|| final | Delta | ratio | max |e| final | (30) |e| bound "
        "| max |e_dot| final | (31) 2 Delta | U T / (2 m_low) | cpu s, both laws |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (double rate : rates) {
      o.control_rate = rate;
      const LoadedStudy study = load_study(path, o);
      // Processor time of the (single-threaded) runs: the machine's other load does not count.
      const std::clock_t start = std::clock();
      const TrialOutcome t = run_study_trial(study, context, 0);
      const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
      for (std::size_t c = 0; c < t.runs.size(); ++c) {
        const RobustTermParams* robust = study.spec.controllers[c].setup->robust_term();
        if (!robust) continue;
        const Metrics& m = t.runs[c].result.metrics;
        const TheoryBounds& b = t.runs[c].bounds;
        const SampledLoopCheck check =
            sampled_loop_check(*robust, context.nominal.m_low, 1.0 / rate);
        std::printf(
            "| %g kHz | %s | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.1f |\n",
            rate / 1000.0, study.spec.controllers[c].name.c_str(), m.s_bound_final, b.delta,
            m.s_bound_final / b.delta, m.max_abs_error_final.maxCoeff(), b.e_bound.maxCoeff(),
            m.e_dot_bound_final.maxCoeff(), b.e_dot_bound, check.min_width, cpu);
      }
      std::fflush(stdout);
    }
  } catch (const InputError& err) {
    std::fprintf(stderr, "control_rate_table: %s\n", err.what());
    return 2;
  }
  return 0;
}
