#include "stewartlab/study/search_objective.hpp"

#include <limits>

#include "stewartlab/error.hpp"

namespace stewartlab {
namespace {

struct MetricObjective {
  const char* name;
  SearchObjective::Kind kind;
  const char* units;
};
const MetricObjective kMetrics[] = {
    {"final_error", SearchObjective::Kind::final_error, "m"},
    {"itse", SearchObjective::Kind::itse, "m^2 s"},
    {"peak_force", SearchObjective::Kind::peak_force, "N"},
    {"saturation_time", SearchObjective::Kind::saturation_time, "s"},
};

const char* const kAllowed =
    "allowed: requirement NAME, final_error, itse, peak_force, saturation_time";

}  // namespace

SearchObjective parse_search_objective(const std::vector<std::string>& words,
                                       const std::vector<RequirementSpec>& requirements,
                                       const std::string& option) {
  SearchObjective o;
  if (words.size() == 2 && words[0] == "requirement") {
    std::string names;
    for (std::size_t k = 0; k < requirements.size(); ++k) {
      if (requirements[k].name == words[1]) {
        o.kind = SearchObjective::Kind::requirement;
        o.requirement = k;
        o.name = words[1];
        o.units = requirements[k].units;
        return o;
      }
      names += (k ? ", " : "") + requirements[k].name;
    }
    throw InputError(option + ": the study has no such requirement (its [requirements]: " +
                     (names.empty() ? "none" : names) + ")");
  }
  if (words.size() == 1) {
    for (const MetricObjective& m : kMetrics) {
      if (words[0] == m.name) {
        o.kind = m.kind;
        o.name = m.name;
        o.units = m.units;
        return o;
      }
    }
  }
  throw InputError(option + ": unknown objective (" + kAllowed + ")");
}

double objective_value(const SearchObjective& o, const RunResult& run) {
  const Metrics& m = run.metrics;
  switch (o.kind) {
    case SearchObjective::Kind::requirement:
      return run.requirement_margins.at(o.requirement);
    case SearchObjective::Kind::final_error:
      return m.max_abs_error_final.head<3>().maxCoeff();
    case SearchObjective::Kind::itse:
      return m.itse.head<3>().sum();
    case SearchObjective::Kind::peak_force:
      return m.peak_force.maxCoeff();
    default:
      return m.saturation_time.maxCoeff();
  }
}

double badness(const SearchObjective& o, const RunResult& run) {
  if (run.status != RunStatus::ok) return std::numeric_limits<double>::max();
  const double v = objective_value(o, run);
  return o.kind == SearchObjective::Kind::requirement ? -v : v;
}

}  // namespace stewartlab
