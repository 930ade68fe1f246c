// Metrics against closed forms: ITSE and IAE of e(t) = e0 exp(-t), settling time of a known
// excursion, total variation of a known force sequence.
#include "stewartlab/sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stewartlab {
namespace {

TEST(Metrics, ItseAndIaeOfADecayingExponential) {
  MetricsSpec spec;
  spec.duration = 5.0;
  MetricsAccumulator acc(spec);
  Vec6 e0;
  e0 << 0.25, -0.1, 0.05, 0.01, 0.0, -0.02;
  const double dt = 1e-3;
  for (int k = 0; k <= 5000; ++k) {
    const double t = k * dt;
    const Vec6 e = e0 * std::exp(-t);
    acc.add(t, e, e, -e, Vec6::Zero(), Vec6::Zero());
  }
  const Metrics m = acc.finish();
  const double T = 5.0;
  for (int i = 0; i < 6; ++i) {
    // int_0^T t e0^2 exp(-2t) dt = e0^2 (1 - exp(-2T) (1 + 2T)) / 4
    const double itse = e0[i] * e0[i] * (1.0 - std::exp(-2 * T) * (1 + 2 * T)) / 4.0;
    const double iae = std::abs(e0[i]) * (1.0 - std::exp(-T));
    EXPECT_NEAR(m.itse[i], itse, 1e-6 * itse + 1e-15);
    EXPECT_NEAR(m.iae[i], iae, 1e-6 * iae + 1e-15);
    // Settling below 1e-3: |e0| exp(-t) = 1e-3 at t = ln(|e0| / 1e-3).
    // Past T it has not settled within the run (NaN).
    const double settle = std::abs(e0[i]) > 1e-3 ? std::log(std::abs(e0[i]) / 1e-3) : 0.0;
    if (settle > T) {
      EXPECT_TRUE(std::isnan(m.settling_time[i])) << "axis " << i;
    } else {
      EXPECT_NEAR(m.settling_time[i], settle, 2e-3) << "axis " << i;
    }
  }
}

TEST(Metrics, ForceStatisticsAndFinalWindow) {
  MetricsSpec spec;
  spec.duration = 2.0;
  spec.final_window = 1.0;
  MetricsAccumulator acc(spec);
  // Force alternating +-100 N every 10 ms: RMS 100, peak 100, variation 200 per switch.
  const double dt = 1e-2;
  int switches = 0;
  for (int k = 0; k <= 200; ++k) {
    const double f = (k / 1) % 2 ? 100.0 : -100.0;
    if (k > 0) ++switches;
    Vec6 e = Vec6::Zero();
    e[0] = k * dt < 1.0 ? 0.5 : 0.01;  // a late error of 0.01
    acc.add(k * dt, e, e, e, Vec6::Constant(f), Vec6::Constant(0.1));
  }
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.rms_force[0], 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_force[3], 100.0);
  EXPECT_DOUBLE_EQ(m.chattering[5], 200.0 * switches);
  EXPECT_DOUBLE_EQ(m.max_abs_error_final[0], 0.01);
  EXPECT_TRUE(std::isnan(m.settling_time[0]));  // never within 1e-3
  EXPECT_NEAR(m.s_bound_final, 0.1 * std::sqrt(6.0), 1e-12);
}

// A run cut short at 0.5 s of a 2 s run: the integrals cover what was simulated, the values that
// need the whole run (final window, settling) are NaN, never 0.
TEST(Metrics, ARunCutShortHasNoFinalWindowOrSettlingValues) {
  MetricsSpec spec;
  spec.duration = 2.0;
  spec.final_window = 1.0;
  MetricsAccumulator acc(spec);
  for (int k = 0; k <= 50; ++k) {
    acc.add(k * 1e-2, Vec6::Constant(0.1), Vec6::Constant(0.1), Vec6::Zero(), Vec6::Constant(5.0),
            Vec6::Zero());
  }
  const Metrics m = acc.finish_cut_short();
  EXPECT_NEAR(m.iae[0], 0.1 * 0.5, 1e-12);                // int_0^0.5 0.1 dt
  EXPECT_NEAR(m.itse[0], 0.01 * 0.5 * 0.5 / 2.0, 1e-12);  // int_0^0.5 t 0.01 dt
  EXPECT_DOUBLE_EQ(m.peak_force[0], 5.0);
  EXPECT_DOUBLE_EQ(m.duration, 0.5);
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isnan(m.max_abs_error_final[i])) << i;
    EXPECT_TRUE(std::isnan(m.settling_time[i])) << i;
  }
  EXPECT_TRUE(std::isnan(m.s_bound_final));
  // Ended as planned but short of the final window (no sample in it): NaN as well.
  EXPECT_TRUE(std::isnan(acc.finish().max_abs_error_final[0]));
}

TEST(Metrics, ARunCutShortAtTheStartHasNoNumbers) {
  MetricsSpec spec;
  MetricsAccumulator acc(spec);
  acc.add(0.0, Vec6::Constant(0.1), Vec6::Constant(0.1), Vec6::Zero(), Vec6::Zero(), Vec6::Zero());
  const Metrics m = acc.finish_cut_short();
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isnan(m.itse[i])) << i;
    EXPECT_TRUE(std::isnan(m.rms_error[i])) << i;
    EXPECT_TRUE(std::isnan(m.max_abs_error_final[i])) << i;
  }
}

}  // namespace
}  // namespace stewartlab
