#pragma once
// What a task-space study's check against Simbody found: a warning per run above the tolerance
// (stderr, as the trial is written), and one line of the file's summary (study_summary.hpp).
#include <cstdint>
#include <ostream>

#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab::cli {

// The largest discrepancies over the checked runs, and how many are above the tolerance.
struct CrosscheckTally {
  std::int64_t checked = 0;
  std::int64_t above = 0;
  double position = 0.0;  // m, max over X, Y, Z
  double angle = 0.0;     // rad, max over alpha, beta, gamma
  double force = 0.0;     // N, max over the legs

  // Counts one run; unchecked runs (NaN) are left out.
  void add(const Vec6& pose_error, const Vec6& force_error, double tolerance);
};

// One line (or nothing, if no run was checked): "cross-check against Simbody: ...".
void print_crosscheck(std::ostream& out, const CrosscheckTally& tally, double tolerance);

// The trial's runs above the tolerance, one warning line each.
void warn_crosscheck(std::ostream& err, const StudySpec& spec, const TrialOutcome& trial);

}  // namespace stewartlab::cli
