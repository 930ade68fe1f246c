#pragma once
// Six-vectors in TOML files: an array of six numbers, or one number for all six.
#include <string_view>
#include <vector>

#include "stewartlab/config/toml_reader.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

inline Vec6 vec6_or_scalar(TomlReader& t, std::string_view key, const Vec6& fallback) {
  const std::vector<double> v =
      t.numbers_or_scalar(key, 6, std::vector<double>(fallback.data(), fallback.data() + 6));
  return Eigen::Map<const Vec6>(v.data());
}

}  // namespace stewartlab
