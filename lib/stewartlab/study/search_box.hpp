#pragma once
// The uncertainty box a worst-case search explores (search/worst_case_search.hpp): the
// unit cube of the study's sampling design, one dimension per drawn quantity, each mapped to its
// values through the quantity's quantile, so that a point of the search is a trial's draws.
#include <string>
#include <vector>

#include "stewartlab/study/uncertainty_spec.hpp"

namespace stewartlab {

struct SearchDimension {
  Quantity quantity;
  std::string key;  // the [uncertainty] key
  std::string unit;
};

struct SearchBox {
  std::vector<SearchDimension> dimensions;  // in the design's order (trial_sampler.hpp)

  // The parameters at `point` of the unit cube (corners included).
  TrialParams params(const UncertaintySpec& uncertainty, std::vector<double> point) const;
  // Each dimension's value at `params`, in the quantity's unit.
  std::vector<double> values(const TrialParams& params) const;
  // The `--set uncertainty.KEY=VALUE` options that fix every drawn quantity at `values` (of
  // values()): with them, trial 0 of the study is the run there (round-trip precision).
  std::vector<std::string> fixing_options(const std::vector<double>& values) const;
};

// The box of `uncertainty`. Throws InputError naming the key of a quantity a box cannot hold: a
// distribution without bounds (normal), or one drawn per leg or axis (shared = false), whose
// point no study-file value fixes for the replay. And when nothing is drawn.
SearchBox search_box(const UncertaintySpec& uncertainty, const std::string& source);

// The 2^d corners of the unit cube, in binary order of the dimensions (dimension 0 slowest),
// the first `most` of them.
std::vector<std::vector<double>> cube_corners(int dims, std::size_t most);

}  // namespace stewartlab
