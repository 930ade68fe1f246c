#pragma once
// The library's fixed arrays as NumPy-friendly Eigen matrices (copies, one row per item), and
// what counts as a number among Python values, and the check that a pose is finite.
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "stewartlab/error.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab::python {

using Rows3 = Eigen::Matrix<double, kLegCount, 3, Eigen::RowMajor>;
using Rows6 = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

// Six points or axes as a 6 x 3 array, leg by leg.
inline Rows3 rows(const LegPoints& points) {
  Rows3 out;
  for (int i = 0; i < kLegCount; ++i) out.row(i) = points[i].transpose();
  return out;
}

// A signal of six-vectors as an n x 6 array, sample by sample.
inline Rows6 rows(const std::vector<Vec6>& samples) {
  Rows6 out(static_cast<Eigen::Index>(samples.size()), 6);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    out.row(static_cast<Eigen::Index>(k)) = samples[k].transpose();
  }
  return out;
}

// A number for a key that takes one: an int, a float or a NumPy scalar, never True or False
// (ints to Python, but not a gain or a force) and never a sequence.
inline bool is_number(pybind11::handle value) {
  if (pybind11::isinstance<pybind11::bool_>(value)) return false;
  return pybind11::isinstance<pybind11::float_>(value) ||
         pybind11::isinstance<pybind11::int_>(value) ||
         (PyNumber_Check(value.ptr()) && !PySequence_Check(value.ptr()));
}

// `v` itself, or an InputError naming `name` when an element is NaN or infinite: kinematics of
// such a pose would return NaN and inf without a word.
inline const Vec6& finite(const Vec6& v, const char* name) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(std::string(name) + "[" + std::to_string(i) + "] = " +
                       std::to_string(v[i]) + ": must be finite");
    }
  }
  return v;
}

}  // namespace stewartlab::python
