#pragma once
// What a worst-case search is asked (worst_case_search.hpp), and the checks of its words that
// the command line and the Python module share (their messages name the option as the caller
// spells it: OptionSpelling, config/option_spelling.hpp).
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stewartlab/config/option_spelling.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/trial_runs.hpp"
#include "stewartlab/study/search_objective.hpp"

namespace stewartlab {

enum class SearchMethod {
  corners,    // the box's 2^d corners (at most the budget)
  sobol,      // the study's Sobol design, budget points
  optimizer,  // corners (or a Sobol start when they are more than half the budget), then
              // pagmo2's generational particle swarm, a generation per batch (a budget too
              // small for one generation: Sobol points alone)
};

struct SearchOptions {
  std::string out;
  bool overwrite = false;
  // Continue the search whose (killed or stopped) file `out` is: the same search again, each
  // trial the file holds taken as recorded instead of run (worst_case_search.hpp).
  bool resume = false;
  int threads = 0;  // 0: worker_threads.hpp (one per core; one for a Python law)
  SearchObjective objective;
  SearchMethod method = SearchMethod::optimizer;
  std::int64_t budget = 0;       // evaluations at most
  std::int64_t noise_seeds = 0;  // the worst point's re-runs on noise seeds (0: none)
  // The study whose plant re-runs the worst point (the study with plant.type = simbody), with
  // its name for the record; null: no verification.
  const LoadedStudy* verify = nullptr;
  std::string verify_name;
  std::optional<RunExecutor> executor;      // unset: run_controller on `threads` threads
  const std::atomic<bool>* stop = nullptr;  // set: no new batch starts
  OptionSpelling spelling = OptionSpelling::command_line;  // of run_search's messages
};

// "corners", "sobol" or "optimizer"; throws InputError naming the method option and what is
// allowed.
SearchMethod parse_search_method(const std::string& name, OptionSpelling spelling);
const char* search_method_name(SearchMethod method);
// parse_search_objective (study/search_objective.hpp), its errors naming the objective option.
SearchObjective parse_objective_option(const std::vector<std::string>& words,
                                       const std::vector<RequirementSpec>& requirements,
                                       OptionSpelling spelling);

// Throws InputError for threads below 0 (0 is one per core).
void check_threads(int threads, OptionSpelling spelling);
// Throws InputError for noise seeds below 0.
void check_noise_seeds(std::int64_t noise_seeds, OptionSpelling spelling);
// Throws InputError unless `plant` is a plant to verify on: simbody, task_space, plate.
void check_verify_plant(const std::string& plant, OptionSpelling spelling);
// Throws InputError unless the study, loaded for the controller `law`, has that one controller
// (a law with a [sweep] has several: the law option names one variant).
void check_one_controller(const LoadedStudy& study, const std::string& law,
                          OptionSpelling spelling);

}  // namespace stewartlab
