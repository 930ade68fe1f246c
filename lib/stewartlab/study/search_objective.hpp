#pragma once
// What a worst-case search maximises over the uncertainty box: a requirement's violation (its
// margin, negated) or a metric of the run.
#include <string>
#include <vector>

#include "stewartlab/sim/closed_loop.hpp"

namespace stewartlab {

struct SearchObjective {
  enum class Kind { requirement, final_error, itse, peak_force, saturation_time };
  Kind kind = Kind::final_error;
  std::size_t requirement = 0;  // Kind::requirement: its index in RunSpec::requirements
  std::string name;             // "final_error", ..., or the requirement's name
  std::string units;            // of value()
};

// The objective named by `words` (["final_error"], ["requirement", "NAME"], ...) for a study
// whose runs check `requirements`. Throws InputError saying what is allowed, its message
// starting with `option`, the words as the caller took them ("--objective 'itse'").
SearchObjective parse_search_objective(const std::vector<std::string>& words,
                                       const std::vector<RequirementSpec>& requirements,
                                       const std::string& option);

// The objective's value of a run, in its units: the requirement's margin (worse: lower), or the
// metric (worse: higher) - final_error the largest max |e| over the final window on X, Y, Z, itse
// the sum over X, Y, Z, peak_force and saturation_time the largest over the legs.
double objective_value(const SearchObjective& objective, const RunResult& run);

// How bad the value is, for the optimiser to maximise: the metric, or the margin negated. A run
// cut short is the worst there is (the largest finite number), whatever its metrics so far.
double badness(const SearchObjective& objective, const RunResult& run);

}  // namespace stewartlab
