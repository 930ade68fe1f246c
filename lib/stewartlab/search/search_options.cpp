#include "search_options.hpp"

#include "stewartlab/error.hpp"

namespace stewartlab {

SearchMethod parse_search_method(const std::string& name) {
  if (name == "corners") return SearchMethod::corners;
  if (name == "sobol") return SearchMethod::sobol;
  if (name == "optimizer") return SearchMethod::optimizer;
  throw InputError("--method '" + name + "': unknown (allowed: corners, sobol, optimizer)");
}

const char* search_method_name(SearchMethod method) {
  static const char* const kNames[] = {"corners", "sobol", "optimizer"};
  return kNames[static_cast<int>(method)];
}

void check_threads(int threads) {
  if (threads < 0) throw InputError("--threads must be >= 0");
}

void check_noise_seeds(std::int64_t noise_seeds) {
  if (noise_seeds < 0) {
    throw InputError("--noise-seeds " + std::to_string(noise_seeds) +
                     ": must be >= 0 (0: no re-runs of the worst point)");
  }
}

void check_verify_plant(const std::string& plant) {
  if (plant != "simbody" && plant != "task_space" && plant != "plate") {
    throw InputError("--verify '" + plant +
                     "': unknown plant (allowed: simbody, task_space, plate)");
  }
}

void check_one_controller(const LoadedStudy& study, const std::string& law) {
  if (study.spec.controllers.size() != 1) {
    throw InputError("--law " + law +
                     ": names a controller with a [sweep]; search one variant at a time "
                     "(its name, e.g. tsmc_prototype[k1=1000])");
  }
}

}  // namespace stewartlab
