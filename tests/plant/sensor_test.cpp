// Band-limited white noise: sample variance P / Ts and correlation time Ts, and the same seed
// giving the same noise; a rate bias and pose noise that leave the rate noise unchanged.
#include "stewartlab/plant/sensor.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stewartlab {
namespace {

TEST(Sensor, NoiseVarianceIsPowerOverSampleTime) {
  VelocityNoiseSpec spec;
  spec.power << 1e-6, 4e-6, 1e-6, 1e-7, 1e-7, 2e-7;
  spec.sample_time = 1e-3;
  Sensor sensor(spec, 7);
  const int n = 200000;
  Vec6 sum = Vec6::Zero(), sum2 = Vec6::Zero();
  for (int k = 0; k < n; ++k) {
    const Vec6 x = sensor.noise_at(k * spec.sample_time);
    sum += x;
    sum2 += x.cwiseAbs2();
  }
  const Vec6 mean = sum / n;
  const Vec6 var = sum2 / n - mean.cwiseAbs2();
  for (int i = 0; i < 6; ++i) {
    const double expected = spec.power[i] / spec.sample_time;
    // Standard error of a variance estimate: sqrt(2/n) ~ 0.3 %; allow 5 sigma.
    EXPECT_NEAR(var[i], expected, 5.0 * std::sqrt(2.0 / n) * expected) << "axis " << i;
    EXPECT_NEAR(mean[i], 0.0, 5.0 * std::sqrt(expected / n));
  }
}

TEST(Sensor, SamplesAreHeldForTsAndUncorrelatedBeyond) {
  VelocityNoiseSpec spec;
  spec.power = Vec6::Constant(1e-6);
  spec.sample_time = 4e-3;
  Sensor sensor(spec, 8);
  // Read at 1 kHz: four reads per held sample.
  const double dt = 1e-3;
  const int n = 400000;
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[k] = sensor.noise_at(k * dt)[0];
  auto autocorrelation = [&](int lag) {
    double s = 0.0, s0 = 0.0;
    for (int k = 0; k + lag < n; ++k) s += x[k] * x[k + lag];
    for (int k = 0; k < n; ++k) s0 += x[k] * x[k];
    return (s / (n - lag)) / (s0 / n);
  };
  // A held sample gives a triangular autocorrelation 1 - lag/Ts, zero from Ts on.
  EXPECT_NEAR(autocorrelation(1), 0.75, 0.02);
  EXPECT_NEAR(autocorrelation(2), 0.50, 0.02);
  EXPECT_NEAR(autocorrelation(4), 0.0, 0.02);
  EXPECT_NEAR(autocorrelation(9), 0.0, 0.02);
}

TEST(Sensor, SameSeedSameNoiseWhateverTheReadingRate) {
  VelocityNoiseSpec spec;
  spec.power = Vec6::Constant(1e-6);
  Sensor every_step(spec, 42), sparse(spec, 42), other(spec, 43);
  Vec6 last;
  for (int k = 0; k <= 1000; ++k) last = every_step.noise_at(k * 1e-3);
  EXPECT_EQ(sparse.noise_at(1.0), last);
  EXPECT_NE(other.noise_at(1.0), last);
}

TEST(Sensor, PoseIsExactRatesAreNoisy) {
  VelocityNoiseSpec spec;
  spec.power = Vec6::Constant(1e-6);
  Sensor sensor(spec, 1);
  PlantState state;
  state.t = 0.5;
  state.q << 0.1, 0.2, 2.0, 0.01, 0.02, 0.03;
  state.q_dot = Vec6::Constant(0.3);
  const Measurement m = sensor.measure(state);
  EXPECT_EQ(m.q, state.q);
  EXPECT_GT((m.q_dot - state.q_dot).norm(), 0.0);
  EXPECT_EQ(m.t, 0.5);
}

// A rate bias adds a constant; pose noise has the standard deviation asked for, held for Ts, and
// its own generator, so that turning either on leaves the rate noise sample for sample as it was.
TEST(Sensor, RateBiasAndPoseNoiseLeaveTheRateNoiseAsItWas) {
  VelocityNoiseSpec plain;
  plain.power = Vec6::Constant(1e-6);
  VelocityNoiseSpec biased = plain;
  biased.rate_bias << 0.01, 0.0, 0.0, 0.0, 0.0, -0.02;
  biased.pose_noise_std << 1e-3, 1e-3, 1e-3, 2e-3, 2e-3, 2e-3;
  Sensor a(plain, 5), b(biased, 5);
  PlantState state;
  state.q << 0.1, 0.2, 2.0, 0.01, 0.02, 0.03;
  const int n = 100000;
  Vec6 sum2 = Vec6::Zero();
  Vec6 previous = Vec6::Zero();
  int held = 0;
  for (int k = 0; k < n; ++k) {
    state.t = k * 0.5e-3;  // two reads per sample
    const Measurement ma = a.measure(state), mb = b.measure(state);
    ASSERT_EQ(b.noise_at(state.t), a.noise_at(state.t)) << k;
    ASSERT_LT((mb.q_dot - ma.q_dot - biased.rate_bias).norm(), 1e-15) << k;
    const Vec6 pose_error = mb.q - state.q;
    if (k % 2 == 1) held += pose_error == previous;
    previous = pose_error;
    sum2 += pose_error.cwiseAbs2();
  }
  EXPECT_EQ(held, n / 2);
  for (int i = 0; i < 6; ++i) {
    const double var = biased.pose_noise_std[i] * biased.pose_noise_std[i];
    EXPECT_NEAR(sum2[i] / n, var, 5.0 * std::sqrt(2.0 / (n / 2)) * var) << "axis " << i;
  }
}

}  // namespace
}  // namespace stewartlab
