#pragma once
// A worst-case search over a study's uncertainty box (study/search_box.hpp) for one controller:
// the realization that maximises a metric or minimises a requirement's margin
// (study/search_objective.hpp). Every evaluation is a trial of an ordinary results file (its
// draws in /trials/params), all of them with trial 0's seed, so that the velocity noise is the
// same for every candidate (common random numbers) and the search compares the box's points
// alone. Candidates are evaluated a batch at a time on all threads and appended in order, so
// the file is the same whatever the thread count.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/study/search_box.hpp"
#include "stewartlab/study/search_objective.hpp"

namespace stewartlab::cli {

enum class SearchMethod {
  corners,    // the box's 2^d corners (at most the budget)
  sobol,      // the study's Sobol design, budget points
  optimizer,  // corners (or a Sobol start when they are more than half the budget), then
              // pagmo2's generational particle swarm, a generation per batch
};

struct SearchOptions {
  std::string out;
  bool overwrite = false;
  int threads = 0;  // 0: one per core
  SearchObjective objective;
  SearchMethod method = SearchMethod::optimizer;
  std::int64_t budget = 0;                  // evaluations at most
  const std::atomic<bool>* stop = nullptr;  // set: no new batch starts
};

struct SearchEvaluation {
  std::int64_t trial = 0;
  std::vector<double> values;  // the box's dimensions, in their units
  double value = 0.0;          // the objective's (NaN for a run cut short)
  double badness = 0.0;        // what the search maximises (study/search_objective.hpp)
  RunStatus status = RunStatus::ok;
  std::vector<double> margins;  // the requirements' margins
};

struct SearchOutcome {
  SearchBox box;
  std::vector<SearchEvaluation> evaluations;  // in trial order
  std::size_t worst = 0;                      // of evaluations: the first of the largest badness
  std::vector<std::string> fixing_options;    // --set options that replay the worst
};

// Throws InputError for a box that cannot be searched, a budget below 1 or an output refused.
SearchOutcome run_search(const LoadedStudy& study, const SearchOptions& options);

}  // namespace stewartlab::cli
