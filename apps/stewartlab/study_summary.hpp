#pragma once
// The summary of a results file, the one `stewartlab study`, `simulate` and `info` print (and
// the first table of stewartlab-report, apps/report/summary_table.py, whose cells a test
// compares with it): computed from the file alone, so that it is the same for a study just run,
// a resumed, stopped, sharded or merged one.
#include <ostream>
#include <string>

#include "stewartlab/results/results_file.hpp"

namespace stewartlab::cli {

// What the file is (study, writer, seed, trials in it against planned, shard), then per
// controller: its law, ok runs of all, the failure rate in % with its exact (Clopper-Pearson)
// 95 % interval, the medians over the ok runs of ITSE per axis, the final error and the peak
// force, the median wall time, and the failed runs by status; why the first failed runs failed;
// the check against Simbody; and, for a one-trial study with one controller of each of the
// paper's three laws, the ITSE beside the paper's Table 1 (`table_path`,
// data/paper-table1.csv).
void print_results_summary(std::ostream& out, const std::string& path, const ResultsSummary& s,
                           const std::string& table_path);

}  // namespace stewartlab::cli
