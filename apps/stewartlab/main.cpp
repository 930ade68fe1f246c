// `stewartlab`: one executable, one subcommand per job. Thin: options and output only.
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/results/results_file.hpp"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>&);
};

const Subcommand kSubcommands[] = {
    {"model", "inverse kinematics and the nominal terms M0, C0, G0, J at one state",
     stewartlab::cli::model_command},
    {"simulate", "one closed-loop run of one control law, written to HDF5",
     stewartlab::cli::simulate_command},
    {"study", "a study (the paper's comparison, Monte Carlo robustness) on all cores, to HDF5",
     stewartlab::cli::study_command},
    {"merge", "joins the results files of a study's shards (study --shard I/N) into one",
     stewartlab::cli::merge_command},
    {"info", "what a results file holds, and its summary table", stewartlab::cli::info_command},
    {"export", "a results file's tidy tables as CSV (Python: stewartlab.export)",
     stewartlab::cli::export_command},
    {"laws", "the control laws a study can name, with their parameters, defaults and units",
     stewartlab::cli::laws_command},
};

void print_usage(std::ostream& out) {
  out << "usage: stewartlab <command> [options]   (stewartlab <command> --help for details)\n\n"
         "stewartlab " STEWARTLAB_VERSION
         ": robust control of 6-DOF Stewart platforms on a Simbody plant.\n\ncommands:\n";
  for (const auto& sub : kSubcommands) {
    out << "  " << std::left << std::setw(10) << sub.name << sub.summary << "\n";
  }
  out << "\nreport: apps/report/stewartlab-report F.h5 --out DIR (HTML + PNG)\n"
         "exit codes: 0 success, 1 failure while running, 2 invalid input, 130 stopped by a "
         "signal\n";
}

}  // namespace

int main(int argc, char** argv) {
  stewartlab::skip_hdf5_cleanup_at_exit();  // a full disk is an error message, not a crash
  if (argc < 2) {
    print_usage(std::cerr);
    return stewartlab::cli::kExitInvalidInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return stewartlab::cli::kExitOk;
  }
  if (name == "--version") {
    std::cout << "stewartlab " STEWARTLAB_VERSION "\n";
    return stewartlab::cli::kExitOk;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& sub : kSubcommands) {
    if (name == sub.name) return sub.run(args);
  }
  std::cerr << "stewartlab: unknown command '" << name << "'\n\n";
  print_usage(std::cerr);
  return stewartlab::cli::kExitInvalidInput;
}
