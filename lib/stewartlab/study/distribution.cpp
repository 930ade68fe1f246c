#include "stewartlab/study/distribution.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <charconv>
#include <cmath>
#include <limits>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

// u in (0, 1): the standard normal quantile is infinite at 0 and 1.
double open_unit(double u) {
  return std::clamp(u, std::numeric_limits<double>::min(),
                    1.0 - std::numeric_limits<double>::epsilon() / 2);
}

// The standard normal truncated to [a, b] at probability u, by inverse CDF (boost::math): one
// draw per point of the design, as every other distribution here. The interval is mirrored into
// the lower half so that the CDF values stay small and keep their precision far in a tail.
double truncated_standard_normal(double a, double b, double u) {
  if (a > 0.0) return -truncated_standard_normal(-b, -a, 1.0 - u);
  const boost::math::normal_distribution<double> n;
  const double pa = boost::math::cdf(n, a), pb = boost::math::cdf(n, b);
  const double p = pa + u * (pb - pa);
  if (!(p > 0.0 && p < 1.0)) return std::clamp(0.0, a, b);
  return std::clamp(boost::math::quantile(n, p), a, b);
}

// The shortest text that reads back as x (0.7, not 0.69999999999999996).
std::string shortest(double x) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::string(text, end);
}

}  // namespace

Distribution Distribution::fixed_at(double v) {
  Distribution d;
  d.value = v;
  return d;
}

Distribution Distribution::uniform(double low, double high) {
  Distribution d;
  d.kind = Kind::uniform;
  d.low = low;
  d.high = high;
  return d;
}

bool Distribution::varies() const {
  switch (kind) {
    case Kind::fixed:
      return false;
    case Kind::normal:
      return std > 0.0;
    default:
      return low < high;
  }
}

double Distribution::quantile(double u) const {
  if (!varies()) return kind == Kind::fixed ? value : (kind == Kind::normal ? mean : low);
  switch (kind) {
    case Kind::uniform:
      // The same arithmetic as std::uniform_real_distribution: a uniform range's draws are fixed
      // by the recorded files (the paper study's trials), whatever distributions exist beside it.
      return u * (high - low) + low;
    case Kind::normal:
      return mean +
             std * boost::math::quantile(boost::math::normal_distribution<double>(), open_unit(u));
    case Kind::truncated_normal:
      return mean + std * truncated_standard_normal((low - mean) / std, (high - mean) / std, u);
    case Kind::log_uniform:
      return std::exp(std::log(low) + u * (std::log(high) - std::log(low)));
    default:
      return value;
  }
}

double Distribution::lower_bound() const {
  switch (kind) {
    case Kind::fixed:
      return value;
    case Kind::normal:
      return std > 0.0 ? -std::numeric_limits<double>::infinity() : mean;
    default:
      return low;
  }
}

std::string Distribution::text() const {
  const std::string name = kDistributionNames[static_cast<int>(kind)];
  switch (kind) {
    case Kind::fixed:
      return name + "(value=" + shortest(value) + ")";
    case Kind::normal:
      return name + "(mean=" + shortest(mean) + ", std=" + shortest(std) + ")";
    case Kind::truncated_normal:
      return name + "(mean=" + shortest(mean) + ", std=" + shortest(std) +
             ", low=" + shortest(low) + ", high=" + shortest(high) + ")";
    default:
      return name + "(low=" + shortest(low) + ", high=" + shortest(high) + ")";
  }
}

void Distribution::validate(const std::string& where) const {
  auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
  for (double x : {value, low, high, mean, std}) {
    if (!std::isfinite(x)) fail("distribution parameters must be finite numbers");
  }
  switch (kind) {
    case Kind::fixed:
      break;
    case Kind::uniform:
      if (!(low <= high)) fail("uniform needs low <= high");
      break;
    case Kind::normal:
      if (!(std > 0.0)) fail("normal needs std > 0 (a fixed value is dist = \"fixed\")");
      break;
    case Kind::truncated_normal:
      if (!(std > 0.0)) fail("truncated_normal needs std > 0");
      if (!(low < high)) fail("truncated_normal needs low < high");
      break;
    case Kind::log_uniform:
      if (!(low > 0.0 && low <= high)) fail("log_uniform needs 0 < low <= high");
      break;
  }
}

}  // namespace stewartlab
