// The sampled-data explanation of Theorem 1's residual set: under a zero-order hold v acts as a
// switch of U = rho0 / (1 - k) held for a control period T, so the measured ||s|| is the
// chattering U T / M, which falls with T towards Theorem 1's continuous-time Delta. Checked on
// the nominal plate plant without noise (tests/data/control-rate-plate.toml: 1.5 s, cheap), where
// the property is the same as on the Simbody plant (README: the table per rate) and no velocity
// noise puts a floor under ||s||.
#include <gtest/gtest.h>

#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/sampled_loop.hpp"
#include "support/sanitized.hpp"

namespace stewartlab {
namespace {

TEST(ControlRate, MeasuredSFallsWithThePeriodTowardsDelta) {
  STEWARTLAB_SKIP_NUMBERS_UNDER_SANITIZERS();
  const std::string path = STEWARTLAB_SOURCE_DIR "/tests/data/control-rate-plate.toml";
  StudyOverrides o;
  const std::vector<double> rates = {1000.0, 4000.0, 16000.0};
  std::vector<std::vector<double>> s(2), ratio(2);  // per law, per rate
  StudyContext context;
  for (double rate : rates) {
    o.control_rate = rate;
    const LoadedStudy study = load_study(path, o);
    if (rate == rates.front()) context = study_context(study);
    const TrialOutcome t = run_study_trial(study, context, 0);
    ASSERT_EQ(t.runs.size(), 2u);
    for (std::size_t c = 0; c < 2; ++c) {
      ASSERT_EQ(t.runs[c].result.status, RunStatus::ok) << t.runs[c].result.message;
      const double measured = t.runs[c].result.metrics.s_bound_final;
      const double delta = t.runs[c].bounds.delta;
      const RobustTermParams& v = *study.spec.controllers[c].setup->robust_term();
      const double switch_impulse = v.rho.rho0 / (1.0 - v.k) / rate;  // U T, N s
      std::cout << rate << " Hz " << study.spec.controllers[c].name << ": max ||s|| " << measured
                << ", Delta " << delta << ", U T / m in [" << switch_impulse / context.m_high
                << ", " << switch_impulse / context.m_low << "]\n";
      // The chattering of a switch U held for T on an inertia between m_low and m_high.
      EXPECT_GT(measured, 0.5 * switch_impulse / context.m_high);
      EXPECT_LT(measured, 2.0 * switch_impulse / context.m_low);
      s[c].push_back(measured);
      ratio[c].push_back(measured / delta);
    }
  }
  for (std::size_t c = 0; c < 2; ++c) {
    // Each fourfold rate shrinks ||s|| at least twofold (T alone would give four).
    EXPECT_LT(s[c][1], 0.5 * s[c][0]);
    EXPECT_LT(s[c][2], 0.5 * s[c][1]);
    // ... towards Delta: from tens of Delta at 1 kHz to within ten of it at 16 kHz.
    EXPECT_GT(ratio[c][0], 20.0);
    EXPECT_LT(ratio[c][2], 10.0);
  }
}

}  // namespace
}  // namespace stewartlab
