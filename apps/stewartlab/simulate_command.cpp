// `stewartlab simulate --controller NAME --out F.h5`: one closed-loop run of one law.
#include <boost/algorithm/string/join.hpp>
#include <filesystem>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "law_library_options.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/laws/law_registry.hpp"
#include "study_output.hpp"
#include "study_override_options.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {

int simulate_command(const std::vector<std::string>& args) {
  return run_guarded("simulate", [&] {
    po::options_description options("options");
    // The laws from the registry, so that the help names every one a study may use.
    const std::string controller_help =
        "a controller of the study's [controllers], each running one of the registered laws (" +
        boost::algorithm::join(law_registry().names(), ", ") + "; `stewartlab laws`)";
    // One option per line, as Boost.Program_options reads best.
    // clang-format off
    options.add_options()
        ("controller", po::value<std::string>()->required(), controller_help.c_str())
        ("out", po::value<std::string>()->required(), "results file to write (HDF5)")
        ("study", po::value<std::string>()->default_value(STEWARTLAB_DEFAULT_STUDY),
         "study file giving the plant, sensing, reference and the law's parameters")
        ("duration", po::value<double>(), "simulated time (s), replacing the study's")
        ("seed", po::value<std::int64_t>(), "study seed (the trials' draws and noise), "
         "replacing the study's")
        ("trial", po::value<std::int64_t>(), "run this trial of the study: its draws of the "
         "[uncertainty] ranges and its noise (default: trial 0)")
        ("nominal", "run at the nominal conditions: the study's [plant] and [sensor] values, "
         "no [uncertainty] draws (trial 0's noise)")
        ("crosscheck", "on the task-space plant: repeat the run on Simbody and compare the two "
         "(plant.crosscheck_tolerance); without it the run is not checked, whatever the study's "
         "plant.crosscheck_every")
        ("overwrite", "replace an existing results file");
    // clang-format on
    add_study_override_options(options);
    add_law_library_options(options);
    po::variables_map vm;
    if (parse_options("simulate --controller NAME --out F.h5 [options]",
                      "One run of one control law with all signals kept: trial 0 of the study, "
                      "whose plant\nconditions are its first draw of the [uncertainty] ranges "
                      "(the nominal ones when the study\nhas no ranges, as studies/paper.toml), "
                      "or --trial ID's draws, or --nominal.",
                      options, args, vm)) {
      return kExitOk;
    }
    if (vm.count("trial") && vm.count("nominal")) {
      throw InputError("--trial and --nominal exclude each other");
    }
    StudyOverrides overrides;
    read_law_library_options(vm, overrides);
    overrides.controllers = {vm["controller"].as<std::string>()};
    if (!vm.count("trial")) overrides.trials = 1;  // the trial's id must stay within the study's
    overrides.timeseries = -1;
    overrides.nominal = vm.count("nominal") > 0;
    // One run is checked only when asked: a study's crosscheck_every would check trial 0, a
    // Simbody run several times the cost of the fast one the user chose. Before the --set
    // values, so that an explicit plant.crosscheck_every still wins.
    overrides.settings = {std::string("plant.crosscheck_every=") +
                          (vm.count("crosscheck") ? "1" : "0")};
    read_study_override_options(vm, overrides);
    if (vm.count("seed")) overrides.seed = vm["seed"].as<std::int64_t>();
    if (vm.count("duration")) {
      overrides.duration = vm["duration"].as<double>();
      if (!(*overrides.duration > 0.0)) throw InputError("--duration must be > 0 s");
    }
    const LoadedStudy study = load_study(vm["study"].as<std::string>(), overrides);
    if (vm.count("crosscheck") && study.spec.plant != PlantKind::task_space) {
      throw InputError(
          "--crosscheck checks the task-space plant against Simbody, and this run is on the " +
          std::string(study.spec.plant == PlantKind::simbody ? "simbody" : "plate") +
          " plant (add --plant task_space)");
    }
    StudyOptions run;
    run.out = vm["out"].as<std::string>();
    // A path the writer refuses is said first, not as a file to --overwrite.
    check_study_output(study.spec, run.out);
    // The results file would suggest --resume, which one run does not take.
    if (std::filesystem::exists(run.out) && !vm.count("overwrite")) {
      throw InputError(run.out + " exists: pass --overwrite to replace it");
    }
    run.threads = 1;
    run.overwrite = vm.count("overwrite") > 0;
    if (vm.count("trial")) run.trial = vm["trial"].as<std::int64_t>();
    install_stop_handler(run);
    const StudyReport report = run_study_with_progress(study, run);
    return finish_study(report, run.out);
  });
}

}  // namespace stewartlab::cli
