// `stewartlab info F.h5`: what a results file holds, and its summary table.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "cli_support.hpp"
#include "commands.hpp"
#include "crosscheck_output.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/io/results_file.hpp"
#include "stewartlab/io/trial_journal.hpp"
#include "stewartlab/sim/run_status.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {
namespace {

// The file's summary; a file that cannot be read but has a journal says what --resume does.
ResultsSummary summary_or_repair_note(const std::string& path) {
  try {
    return read_results_summary(path);
  } catch (const InputError& err) {
    const std::string journal = journal_path_for(path);
    if (!std::filesystem::exists(journal)) throw;
    std::string note;
    try {
      // What a resume would take from it (ResultsFile::resume reads it the same way).
      JournalReader reader(journal);
      const UsableJournal usable = usable_journal_trials(reader);
      const std::string repairs = usable.repairs();
      note = "; its journal " + journal + " holds " + std::to_string(usable.trials.size()) +
             " usable finished trial(s) of study \"" + reader.header().study + "\"" +
             (repairs.empty() ? "" : " (" + repairs + ")") +
             ": `stewartlab study STUDY.toml --out " + path +
             " --resume` (the same study) will rebuild the file from them and continue";
    } catch (const InputError& journal_err) {
      note = std::string("; its journal cannot rebuild it: ") + journal_err.what();
    }
    throw InputError(err.what() + note);
  }
}

}  // namespace

int info_command(const std::vector<std::string>& args) {
  return run_guarded("info", [&] {
    po::options_description options("options");
    // One option per line, as Boost.Program_options reads best.
    // clang-format off
    options.add_options()("file", po::value<std::string>()->required(), "results file (HDF5)");
    // clang-format on
    po::positional_options_description positional;
    positional.add("file", 1);
    po::variables_map vm;
    if (parse_options("info F.h5", "What a results file holds, and its summary table.", options,
                      args, vm, &positional)) {
      return kExitOk;
    }
    const std::string path = vm["file"].as<std::string>();
    const ResultsSummary s = summary_or_repair_note(path);
    std::cout << path << ": study \"" << s.study << "\", format version " << s.format_version
              << ", stewartlab " << s.stewartlab_version << " (revision " << s.git_revision
              << "), created " << s.created_utc << ", seed " << s.seed << "\n";
    std::cout << "trials: " << s.trial_ids.size() << " of " << s.trials_planned
              << (s.complete ? " (complete)" : " (incomplete: stopped or still running)")
              << "; signals kept for " << s.timeseries_trials << " trial(s)\n";
    if (!s.attributes_checksummed) {
      std::cout << "attributes: not checksummed (a file from before attribute checksums: its "
                   "datasets were verified, its attributes could not be)\n";
    }
    std::cout << "\n";
    std::cout << "medians over ok runs; ITSE in m^2 s (X, Y, Z) and rad^2 s (alpha, beta, "
                 "gamma)\n";
    std::cout << std::left << std::setw(20) << "controller" << std::setw(20) << "law"
              << std::setw(28) << "runs";
    for (const char* axis : kTaskAxes) {
      std::cout << std::setw(11) << axis;
    }
    std::cout << "wall s\n";
    for (const auto& c : s.controllers) {
      std::map<int, int> counts;
      std::vector<std::vector<double>> itse(6);
      for (std::size_t k = 0; k < c.status.size(); ++k) {
        ++counts[c.status[k]];
        if (c.status[k] != 0) continue;
        for (int i = 0; i < 6; ++i) itse[i].push_back(c.itse[k][i]);
      }
      std::string runs;
      for (const auto& [code, n] : counts) {
        runs += (runs.empty() ? "" : ", ") +
                std::string(run_status_name(static_cast<RunStatus>(code))) + " " +
                std::to_string(n);
      }
      std::cout << std::setw(20) << c.name << std::setw(20) << c.law << std::setw(28) << runs << std::setprecision(3);
      for (int i = 0; i < 6; ++i) std::cout << std::setw(11) << median(itse[i]);
      std::cout << median(c.wall_time) << "\n";
    }
    CrosscheckTally tally;
    for (const auto& c : s.controllers) {
      for (std::size_t k = 0; k < c.crosscheck_pose_error.size(); ++k) {
        tally.add(c.crosscheck_pose_error[k], c.crosscheck_force_error[k], s.crosscheck_tolerance);
      }
    }
    print_crosscheck(std::cout, tally, s.crosscheck_tolerance);
    return kExitOk;
  });
}

}  // namespace stewartlab::cli
