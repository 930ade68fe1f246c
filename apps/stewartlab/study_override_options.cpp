#include "study_override_options.hpp"

#include <string>
#include <vector>

#include "cli_support.hpp"

namespace stewartlab::cli {

namespace po = boost::program_options;

void add_study_override_options(po::options_description& options) {
  // One option per line, as Boost.Program_options reads best.
  // clang-format off
  options.add_options()
      ("model", po::value<std::string>(), "model file, replacing the study's 'model'")
      ("plant", po::value<std::string>(),
       "simbody, task_space or plate, replacing the study's 'plant.type'")
      ("set", po::value<std::vector<std::string>>()->composing(),
       "KEY=VALUE: replace one study key (dotted, e.g. plant.friction=500 or "
       "'run.start_pose=[0,0,2,0,0,0]'; VALUE in TOML syntax); repeatable");
  // clang-format on
}

void read_study_override_options(const po::variables_map& vm, StudyOverrides& overrides) {
  if (vm.count("set")) {
    const auto& settings = vm["set"].as<std::vector<std::string>>();
    overrides.settings.insert(overrides.settings.end(), settings.begin(), settings.end());
  }
  if (vm.count("model")) overrides.model = non_empty_option(vm, "model", "a model file");
  if (vm.count("plant")) {
    overrides.plant = non_empty_option(vm, "plant", "simbody, task_space or plate");
  }
}

}  // namespace stewartlab::cli
