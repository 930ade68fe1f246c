#include "search_options.hpp"

#include "stewartlab/error.hpp"

namespace stewartlab {

SearchMethod parse_search_method(const std::string& name, OptionSpelling spelling) {
  if (name == "corners") return SearchMethod::corners;
  if (name == "sobol") return SearchMethod::sobol;
  if (name == "optimizer") return SearchMethod::optimizer;
  throw InputError(option_text(spelling, "method", "'" + name + "'") +
                   ": unknown (allowed: corners, sobol, optimizer)");
}

const char* search_method_name(SearchMethod method) {
  static const char* const kNames[] = {"corners", "sobol", "optimizer"};
  return kNames[static_cast<int>(method)];
}

SearchObjective parse_objective_option(const std::vector<std::string>& words,
                                       const std::vector<RequirementSpec>& requirements,
                                       OptionSpelling spelling) {
  std::string given;
  for (const std::string& w : words) given += (given.empty() ? "" : " ") + w;
  return parse_search_objective(words, requirements,
                                option_text(spelling, "objective", "'" + given + "'"));
}

void check_threads(int threads, OptionSpelling spelling) {
  if (threads < 0) {
    throw InputError(option_text(spelling, "threads", std::to_string(threads)) +
                     ": must be >= 0 (0: one per core)");
  }
}

void check_noise_seeds(std::int64_t noise_seeds, OptionSpelling spelling) {
  if (noise_seeds < 0) {
    throw InputError(option_text(spelling, "noise_seeds", std::to_string(noise_seeds)) +
                     ": must be >= 0 (0: no re-runs of the worst point)");
  }
}

void check_verify_plant(const std::string& plant, OptionSpelling spelling) {
  if (plant != "simbody" && plant != "task_space" && plant != "plate") {
    throw InputError(option_text(spelling, "verify", "'" + plant + "'") +
                     ": unknown plant (allowed: simbody, task_space, plate)");
  }
}

void check_one_controller(const LoadedStudy& study, const std::string& law,
                          OptionSpelling spelling) {
  if (study.spec.controllers.size() != 1) {
    throw InputError(option_text(spelling, "law", law) +
                     ": names a controller with a [sweep]; search one variant at a time "
                     "(its name, e.g. tsmc_prototype[k1=1000])");
  }
}

}  // namespace stewartlab
