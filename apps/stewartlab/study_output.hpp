#pragma once
// Running a study from the command line and printing what it gives: progress on stderr, then
// the summary of the file it wrote.
#include <atomic>
#include <string>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab::cli {

// Installs a SIGINT/SIGTERM/SIGUSR1 handler and points `options`' stop and abort flags at its own:
// the first signal stops (running trials finish within options.stop_wait), the second abandons the
// running trials, a third ends the process.
void install_stop_handler(StudyOptions& options);
// The same handler for a command without StudyOptions: returns the flag the first signal sets.
const std::atomic<bool>& install_stop_signals();

// How a running study reports on stderr (warnings and errors are always said).
enum class ProgressStyle {
  automatic,    // progress_display.hpp: a live bar on a terminal, else a line every few seconds;
                // and each failed run (the first ones) as its trial is written
  trial_lines,  // one line per trial as it is written, "[done/total] trial ID: NAME STATUS ..."
                // (a machine-readable record of the finished trials)
  quiet,        // no progress
};

// Runs the study with its progress on stderr; returns the report.
StudyReport run_study_with_progress(const LoadedStudy& study, StudyOptions options,
                                    ProgressStyle style = ProgressStyle::automatic);

// Prints the summary of the results file `out_path` (study_summary.hpp) on stdout and the
// closing message on stderr; returns the exit code for a study that ended as `report` says.
int finish_study(const StudyReport& report, const std::string& out_path);

}  // namespace stewartlab::cli
