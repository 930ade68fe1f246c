// `stewartlab merge OUT.h5 SHARD.h5...`: the shards of a study (study --shard I/N) joined into
// the file one process would have written.
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/results/results_merge.hpp"
#include "study_output.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {

int merge_command(const std::vector<std::string>& args) {
  return run_guarded("merge", [&] {
    po::options_description options("options");
    // One option per line, as Boost.Program_options reads best.
    // clang-format off
    options.add_options()
        ("out", po::value<std::string>()->required(), "merged results file to write (HDF5)")
        ("shards", po::value<std::vector<std::string>>()->multitoken()->required(),
         "the shards' results files (every I/N once, any order)")
        ("overwrite", "replace an existing merged file");
    // clang-format on
    po::positional_options_description positional;
    positional.add("out", 1).add("shards", -1);
    po::variables_map vm;
    if (parse_options("merge OUT.h5 SHARD.h5... [options]",
                      "Joins the results files of `stewartlab study ... --shard I/N` (I = 1 .. N) "
                      "into OUT.h5, the file one\nprocess would have written for the whole study "
                      "(the same datasets and values, wall times aside).\nRefuses (exit 2) "
                      "shards of different configurations, overlapping or missing shards, and\n"
                      "incomplete ones (complete those with `study ... --shard I/N --resume`).\n"
                      "Ctrl-C or SIGTERM stops it between trials and removes the partial OUT.h5 "
                      "(exit 130): merge again.",
                      options, args, vm, &positional)) {
      return kExitOk;
    }
    const std::string out = vm["out"].as<std::string>();
    const MergeReport report =
        merge_results(out, vm["shards"].as<std::vector<std::string>>(), vm.count("overwrite") > 0,
                      OptionSpelling::command_line, &install_stop_signals());
    if (report.stopped) {
      std::cerr << (report.removed ? "stopped: removed the partial " + out + " (" +
                                         std::to_string(report.trials) +
                                         " trials had been copied); merge again to write it\n"
                                   : "stopped before the first trial was copied: " + out +
                                         " was not written (an old file there is as it was)\n");
      return 130;
    }
    std::cout << "merged " << report.trials << " trials of " << report.shards << " shards into "
              << out << "\n";
    return kExitOk;
  });
}

}  // namespace stewartlab::cli
