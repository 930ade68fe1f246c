// Each distribution's draws, through its quantile at uniform points, against its closed-form
// moments and its bounds. 200000 draws: the tolerance is 5 standard errors of the mean (and of
// the variance, from the fourth moment's order of magnitude, 4 var / sqrt(n)).
#include "stewartlab/study/distribution.hpp"

#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

constexpr int kDraws = 200000;

struct Moments {
  double mean = 0.0, var = 0.0, min = INFINITY, max = -INFINITY;
};

Moments draws(const Distribution& d) {
  std::mt19937_64 rng(11);
  std::vector<double> x(kDraws);
  Moments m;
  for (double& v : x) {
    v = d.quantile(std::generate_canonical<double, 53>(rng));
    m.mean += v / kDraws;
    m.min = std::min(m.min, v);
    m.max = std::max(m.max, v);
  }
  for (double v : x) m.var += (v - m.mean) * (v - m.mean) / (kDraws - 1);
  return m;
}

void expect_moments(const Moments& m, double mean, double var) {
  const double n = kDraws;
  EXPECT_NEAR(m.mean, mean, 5.0 * std::sqrt(var / n));
  EXPECT_NEAR(m.var, var, 5.0 * 4.0 * var / std::sqrt(n));
}

TEST(Distribution, FixedIsItsValueAndTakesNoDraw) {
  const Distribution d = Distribution::fixed_at(3.5);
  EXPECT_FALSE(d.varies());
  EXPECT_EQ(d.quantile(0.1), 3.5);
  EXPECT_FALSE(Distribution::uniform(2.0, 2.0).varies());
  EXPECT_EQ(Distribution::uniform(2.0, 2.0).quantile(0.7), 2.0);
}

TEST(Distribution, UniformMomentsAndBounds) {
  const Moments m = draws(Distribution::uniform(500.0, 1500.0));
  expect_moments(m, 1000.0, 1000.0 * 1000.0 / 12.0);
  EXPECT_GE(m.min, 500.0);
  EXPECT_LE(m.max, 1500.0);
}

TEST(Distribution, NormalMoments) {
  Distribution d;
  d.kind = Distribution::Kind::normal;
  d.mean = 1000.0;
  d.std = 100.0;
  const Moments m = draws(d);
  expect_moments(m, 1000.0, 1e4);
  EXPECT_LT(m.min, 1000.0 - 3.5 * 100.0);  // unbounded: the tails are reached
  EXPECT_GT(m.max, 1000.0 + 3.5 * 100.0);
}

TEST(Distribution, TruncatedNormalMomentsAndBounds) {
  // Closed forms (Johnson, Kotz and Balakrishnan): with alpha, beta the standardized bounds,
  // Z = Phi(beta) - Phi(alpha), mean = mu + sigma (phi(alpha) - phi(beta)) / Z and
  // var = sigma^2 (1 + (alpha phi(alpha) - beta phi(beta)) / Z - ((phi(alpha) - phi(beta)) / Z)^2).
  const boost::math::normal_distribution<double> n;
  for (const auto& [low, high] : {std::pair{800.0, 1300.0}, std::pair{1150.0, 1400.0}}) {
    Distribution d;
    d.kind = Distribution::Kind::truncated_normal;
    d.mean = 1000.0;
    d.std = 100.0;
    d.low = low;
    d.high = high;
    const double a = (low - d.mean) / d.std, b = (high - d.mean) / d.std;
    const double z = boost::math::cdf(n, b) - boost::math::cdf(n, a);
    const double pa = boost::math::pdf(n, a), pb = boost::math::pdf(n, b);
    const double mean = d.mean + d.std * (pa - pb) / z;
    const double var =
        d.std * d.std * (1.0 + (a * pa - b * pb) / z - ((pa - pb) / z) * ((pa - pb) / z));
    const Moments m = draws(d);
    expect_moments(m, mean, var);
    EXPECT_GE(m.min, low);
    EXPECT_LE(m.max, high);
  }
}

TEST(Distribution, LogUniformMomentsAndBounds) {
  Distribution d;
  d.kind = Distribution::Kind::log_uniform;
  d.low = 10.0;
  d.high = 1000.0;
  // Density 1 / (x ln(b/a)): mean (b - a) / ln(b/a), E[x^2] = (b^2 - a^2) / (2 ln(b/a)).
  const double l = std::log(100.0);
  const double mean = 990.0 / l;
  const double var = (1000.0 * 1000.0 - 100.0) / (2.0 * l) - mean * mean;
  const Moments m = draws(d);
  expect_moments(m, mean, var);
  EXPECT_GE(m.min, 10.0);
  EXPECT_LE(m.max, 1000.0);
}

TEST(Distribution, ParametersThatDefineNoDistributionAreRefused) {
  Distribution d;
  d.kind = Distribution::Kind::normal;
  EXPECT_THROW(d.validate("x"), InputError);  // std = 0
  d.std = 1.0;
  d.mean = NAN;
  EXPECT_THROW(d.validate("x"), InputError);
  d = Distribution::uniform(2.0, 1.0);
  EXPECT_THROW(d.validate("x"), InputError);
  d.kind = Distribution::Kind::log_uniform;
  d.low = 0.0;
  d.high = 1.0;
  EXPECT_THROW(d.validate("x"), InputError);
  d.kind = Distribution::Kind::truncated_normal;
  d.low = 1.0;
  d.std = 1.0;
  d.mean = 0.0;
  EXPECT_THROW(d.validate("x"), InputError);  // low == high
  d.high = 2.0;
  EXPECT_NO_THROW(d.validate("x"));
}

}  // namespace
}  // namespace stewartlab
