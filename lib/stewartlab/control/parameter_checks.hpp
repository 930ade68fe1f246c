#pragma once
// Validation helpers for control-law parameters: each failure is an InputError that names the
// law's section, the parameter, the value and what is allowed.
#include <sstream>
#include <string>

#include "stewartlab/error.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

[[noreturn]] inline void fail_parameter(const std::string& where, const std::string& name,
                                        double value, const std::string& rule) {
  std::ostringstream msg;
  msg << where << ": parameter '" << name << "' = " << value << " " << rule;
  throw InputError(msg.str());
}

inline void require_positive(const std::string& where, const std::string& name, double v) {
  if (!(v > 0.0 && std::isfinite(v))) fail_parameter(where, name, v, "must be > 0");
}

inline void require_non_negative(const std::string& where, const std::string& name, double v) {
  if (!(v >= 0.0 && std::isfinite(v))) fail_parameter(where, name, v, "must be >= 0");
}

// A positive definite diagonal gain given by its diagonal.
inline void require_positive(const std::string& where, const std::string& name, const Vec6& v) {
  for (int i = 0; i < 6; ++i) {
    if (!(v[i] > 0.0 && std::isfinite(v[i]))) {
      fail_parameter(where, name + "[" + std::to_string(i + 1) + "]", v[i],
                     "must be > 0 (a positive definite diagonal matrix)");
    }
  }
}

inline void require_non_negative(const std::string& where, const std::string& name, const Vec6& v) {
  for (int i = 0; i < 6; ++i) {
    if (!(v[i] >= 0.0 && std::isfinite(v[i]))) {
      fail_parameter(where, name + "[" + std::to_string(i + 1) + "]", v[i], "must be >= 0");
    }
  }
}

// An exponent of the terminal sliding mode: strictly between 0 and 1.
inline void require_open_unit(const std::string& where, const std::string& name, double v) {
  if (!(v > 0.0 && v < 1.0)) fail_parameter(where, name, v, "must be in (0, 1)");
}

}  // namespace stewartlab
