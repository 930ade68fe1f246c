#pragma once
// A distribution of one uncertain scalar, drawn through its quantile (inverse CDF) from a point
// u of the unit interval, so that one sampling design (random, Latin hypercube, Sobol) serves
// every distribution.
#include <string>

namespace stewartlab {

struct Distribution {
  enum class Kind { fixed, uniform, normal, truncated_normal, log_uniform };
  Kind kind = Kind::fixed;
  double value = 0.0;  // fixed
  double low = 0.0;    // uniform, truncated_normal, log_uniform
  double high = 0.0;
  double mean = 0.0;  // normal, truncated_normal
  double std = 0.0;

  static Distribution fixed_at(double v);
  static Distribution uniform(double low, double high);

  // False when every draw is the same value (fixed, or a range of zero width): such a
  // distribution takes no point of the design, which keeps the other draws unchanged.
  bool varies() const;
  // The value at probability u in (0, 1) (u is kept off 0 and 1 for unbounded distributions).
  double quantile(double u) const;
  // The smallest value a draw can take (-infinity for a normal).
  double lower_bound() const;
  // E.g. "uniform(low=500, high=1500)": the results file's `distribution` attribute.
  std::string text() const;
  // Throws InputError (prefixed with `where`) for parameters that define no distribution.
  void validate(const std::string& where) const;
};

// The names of Kind in study files, in its order.
constexpr const char* kDistributionNames[] = {"fixed", "uniform", "normal", "truncated_normal",
                                              "log_uniform"};

}  // namespace stewartlab
