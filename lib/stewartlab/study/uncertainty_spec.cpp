#include "stewartlab/study/uncertainty_spec.hpp"

namespace stewartlab {

int component_count(Components c) {
  switch (c) {
    case Components::legs:
      return 6;
    case Components::axes:
      return 3;
    default:
      return 1;
  }
}

std::vector<ParameterInfo> recorded_parameters(const UncertaintySpec& u) {
  static const char* const kAxisSuffixes[] = {"_x", "_y", "_z"};
  std::vector<ParameterInfo> columns;
  for (int q = 0; q < kQuantityCount; ++q) {
    const QuantityInfo& info = kQuantities[q];
    const UncertainQuantity& uq = u.quantities[q];
    if (!uq.given && !info.always_recorded) continue;
    const std::string distribution =
        uq.distribution.text() + (info.integer ? ", rounded to the nearest whole number" : "");
    if (info.components == Components::one || uq.shared) {
      const char* every = info.components == Components::legs   ? ", every leg"
                          : info.components == Components::axes ? ", every axis"
                                                                : "";
      columns.push_back({info.key, info.unit, info.description + std::string(every), distribution});
      continue;
    }
    for (int k = 0; k < component_count(info.components); ++k) {
      const bool legs = info.components == Components::legs;
      const std::string suffix = legs ? "_leg" + std::to_string(k + 1) : kAxisSuffixes[k];
      const std::string which =
          legs ? ", leg " + std::to_string(k + 1) : ", axis " + suffix.substr(1);
      columns.push_back({info.key + suffix, info.unit, info.description + which, distribution});
    }
  }
  return columns;
}

}  // namespace stewartlab
