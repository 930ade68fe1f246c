#pragma once
// A worst-case search over a study's uncertainty box (study/search_box.hpp) for one controller:
// the realization that maximises a metric or minimises a requirement's margin
// (study/search_objective.hpp). Every evaluation is a trial of an ordinary results file (its
// draws in /trials/params), all of them with trial 0's seed, so that the velocity noise is the
// same for every candidate (common random numbers) and the search compares the box's points
// alone. Candidates are evaluated a batch at a time on all threads (and, under mpirun, every
// rank's: SearchOptions::executor) and appended in order, so the file is the same whatever the
// thread and rank counts.
//
// A resume (SearchOptions::resume) runs the same search again: the search is deterministic (the
// study's seed and the recorded options give the same candidates, pagmo's swarm is seeded and
// sees each candidate's badness, which comes from its run alone), so each trial the file holds
// is taken as recorded, its draws checked to be the candidate's, and only the others are run and
// appended. The file's configuration, its [search] record with it, must be the search's.
//
// After the search, the worst point is run again, never into the file: on K noise seeds (trials
// 0..K-1's seeds of the study, trial 0's being the search's own, so the range holds the value the
// search found) and, with a verifying study, on that study's plant (the Simbody closed chain).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stewartlab/search/search_options.hpp"
#include "stewartlab/study/search_box.hpp"

namespace stewartlab {

// One run of the worst point outside the search: its objective's value and requirement margins.
struct SearchRerun {
  double value = 0.0;  // NaN for a run cut short
  RunStatus status = RunStatus::ok;
  std::vector<double> margins;
};

struct SearchEvaluation {
  std::int64_t trial = 0;
  std::vector<double> point;   // in the unit cube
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
  std::vector<SearchRerun> noise_reruns;      // on seeds 0..K-1 (none when stopped)
  std::optional<SearchRerun> verified;        // on the verifying study's plant
  std::string repair;  // how a resume rebuilt a damaged file from its journal (empty: it did not)
};

// Throws InputError for a box that cannot be searched, a budget below 1 or an output refused,
// and for a resume of a file another search (or study) wrote.
SearchOutcome run_search(const LoadedStudy& study, const SearchOptions& options);

}  // namespace stewartlab
