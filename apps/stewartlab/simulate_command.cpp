// `stewartlab simulate --controller NAME --out F.h5`: one closed-loop run of one law.
#include <filesystem>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/error.hpp"
#include "study_output.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {

int simulate_command(const std::vector<std::string>& args) {
  return run_guarded("simulate", [&] {
    po::options_description options("options");
    // One option per line, as Boost.Program_options reads best.
    // clang-format off
    options.add_options()
        ("controller", po::value<std::string>()->required(),
         "a controller of the study's [controllers] (the paper study: tsmc_prototype, "
         "robust_nonlinear, ctsmc, leg_pid, computed_torque)")
        ("out", po::value<std::string>()->required(), "results file to write (HDF5)")
        ("study", po::value<std::string>()->default_value(STEWARTLAB_DEFAULT_STUDY),
         "study file giving the plant, sensing, reference and the law's parameters")
        ("model", po::value<std::string>(), "model file, replacing the study's 'model'")
        ("duration", po::value<double>(), "simulated time (s), replacing the study's")
        ("seed", po::value<std::int64_t>(), "seed of the run's noise, replacing the study's")
        ("overwrite", "replace an existing results file");
    // clang-format on
    po::variables_map vm;
    if (parse_options("simulate --controller NAME --out F.h5 [options]",
                      "One run of one control law (trial 0 of the study: its nominal plant), "
                      "with all signals kept.",
                      options, args, vm)) {
      return kExitOk;
    }
    StudyOverrides overrides;
    overrides.controllers = {vm["controller"].as<std::string>()};
    overrides.trials = 1;
    overrides.timeseries = -1;
    if (vm.count("model")) overrides.model = vm["model"].as<std::string>();
    if (vm.count("seed")) overrides.seed = vm["seed"].as<std::int64_t>();
    if (vm.count("duration")) {
      overrides.duration = vm["duration"].as<double>();
      if (!(*overrides.duration > 0.0)) throw InputError("--duration must be > 0 s");
    }
    const LoadedStudy study = load_study(vm["study"].as<std::string>(), overrides);
    StudyOptions run;
    run.out = vm["out"].as<std::string>();
    // The results file would suggest --resume, which one run does not take.
    if (std::filesystem::exists(run.out) && !vm.count("overwrite")) {
      throw InputError(run.out + " exists: pass --overwrite to replace it");
    }
    run.threads = 1;
    run.overwrite = vm.count("overwrite") > 0;
    install_stop_handler(run);
    const StudyReport report = run_study_with_progress(study, run);
    print_summary(std::cout, study, report);
    return finish_study(report, run.out);
  });
}

}  // namespace stewartlab::cli
