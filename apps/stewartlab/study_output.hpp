#pragma once
// Running a study from the command line and printing what it gives: progress on stderr, the
// per-controller summary, and the ITSE table beside the paper's Table 1.
#include <atomic>
#include <string>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab::cli {

// Installs a SIGINT/SIGTERM handler and points `options`' stop and abort flags at its own: the
// first signal stops (running trials finish within options.stop_wait), the second abandons the
// running trials, a third ends the process.
void install_stop_handler(StudyOptions& options);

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

// Per controller: status counts, and the median over trials of ITSE, max final error and
// peak force, with units.
void print_summary(std::ostream& out, const LoadedStudy& study, const StudyReport& report);

// The ITSE per axis beside data/paper-table1.csv, with the ratios between laws, for a study of
// one trial with one controller of each of the paper's three laws; otherwise prints nothing.
void print_paper_comparison(std::ostream& out, const LoadedStudy& study, const StudyReport& report,
                            const std::string& table_path);

// The exit code and closing message for a study that ended as `report` says.
int finish_study(const StudyReport& report, const std::string& out_path);

}  // namespace stewartlab::cli
