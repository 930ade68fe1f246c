#include "stewartlab/study/search_box.hpp"

#include <cmath>
#include <cstdio>

#include "stewartlab/error.hpp"
#include "stewartlab/study/trial_sampler.hpp"

namespace stewartlab {

SearchBox search_box(const UncertaintySpec& u, const std::string& source) {
  SearchBox box;
  for (int q = 0; q < kQuantityCount; ++q) {
    const UncertainQuantity& uq = u.quantities[q];
    // The quantities that take a dimension of the design (trial_sampler.cpp): given and drawn.
    if (!uq.given || !uq.distribution.varies()) continue;
    const QuantityInfo& info = kQuantities[q];
    const std::string where = source + ": key 'uncertainty." + info.key + "': ";
    if (!std::isfinite(uq.distribution.quantile(0.0)) ||
        !std::isfinite(uq.distribution.quantile(1.0)) ||
        uq.distribution.kind == Distribution::Kind::normal) {
      throw InputError(where +
                       "a search needs a bounded range ([low, high], uniform, "
                       "truncated_normal or log_uniform), got " +
                       uq.distribution.text());
    }
    if (!uq.shared && component_count(info.components) > 1) {
      throw InputError(where +
                       "a search needs one draw for all components (shared = true): "
                       "a point drawn per leg or axis has no study-file value to replay");
    }
    box.dimensions.push_back({static_cast<Quantity>(q), info.key, info.unit});
  }
  if (box.dimensions.empty()) {
    throw InputError(source + ": key 'uncertainty': draws nothing, so there is no box to search");
  }
  return box;
}

TrialParams SearchBox::params(const UncertaintySpec& u, std::vector<double> point) const {
  for (std::size_t k = 0; k < dimensions.size(); ++k) {
    // A whole number's range is uniform(low - 0.5, high + 0.5): its upper corner rounds to high.
    if (kQuantities[static_cast<int>(dimensions[k].quantity)].integer) {
      point[k] = std::min(point[k], 1.0 - 1e-12);
    }
  }
  return params_at(u, point);
}

std::vector<double> SearchBox::values(const TrialParams& params) const {
  std::vector<double> out;
  for (const SearchDimension& d : dimensions) out.push_back(params[d.quantity][0]);
  return out;
}

std::vector<std::string> SearchBox::fixing_options(const std::vector<double>& values) const {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < dimensions.size(); ++k) {
    char value[32];
    std::snprintf(value, sizeof value, "%.17g", values.at(k));
    out.push_back("uncertainty." + dimensions[k].key + "=" + value);
  }
  return out;
}

std::vector<std::vector<double>> cube_corners(int dims, std::size_t most) {
  std::vector<std::vector<double>> corners;
  const std::size_t count = dims < 63 ? (std::size_t{1} << dims) : most;
  for (std::size_t c = 0; c < count && corners.size() < most; ++c) {
    std::vector<double> point(dims);
    for (int k = 0; k < dims; ++k) point[k] = (c >> (dims - 1 - k)) & 1 ? 1.0 : 0.0;
    corners.push_back(std::move(point));
  }
  return corners;
}

}  // namespace stewartlab
