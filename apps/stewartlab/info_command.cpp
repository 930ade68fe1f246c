// `stewartlab info F.h5`: what a results file holds, and its summary (study_summary.hpp);
// with --require-complete, also the check a batch script runs after `mpirun --enable-recovery`,
// whose own exit code does not say whether the study completed (docs/guide/mpi-exit-codes.md).
#include <filesystem>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/results/trial_journal.hpp"
#include "study_summary.hpp"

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
    options.add_options()
        ("file", po::value<std::string>()->required(), "results file (HDF5)")
        ("require-complete", "exit 1 (after the summary, with a message on stderr) when the "
         "file does not hold every trial it plans: the check of a batch script, whose mpirun "
         "may exit 0 for a study that did not complete");
    // clang-format on
    po::positional_options_description positional;
    positional.add("file", 1);
    po::variables_map vm;
    if (parse_options("info F.h5 [--require-complete]",
                      "What a results file holds, and its summary: the one `study` prints.",
                      options, args, vm, &positional)) {
      return kExitOk;
    }
    const std::string path = vm["file"].as<std::string>();
    const ResultsSummary summary = summary_or_repair_note(path);
    print_results_summary(std::cout, path, summary, STEWARTLAB_PAPER_TABLE);
    if (vm.count("require-complete") && !summary.complete) {
      std::cout.flush();
      std::cerr << "stewartlab info: " << path << " is incomplete (" << summary.trial_ids.size()
                << " of " << summary.trials_planned
                << " trials): `stewartlab study STUDY.toml --out " << path
                << " --resume` (the same study) completes it\n";
      return kExitFailure;
    }
    return kExitOk;
  });
}

}  // namespace stewartlab::cli
