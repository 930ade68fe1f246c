// `stewartlab study STUDY.toml --out F.h5`: a study on this machine's cores.
#include "cli_support.hpp"
#include "commands.hpp"
#include "law_library_options.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/mpi/mpi_study.hpp"
#include "study_output.hpp"
#include "study_override_options.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {

int study_command(const std::vector<std::string>& args) {
  // Under mpirun: every rank runs this command; rank 0 writes, the others serve it (mpi_study.hpp).
  std::unique_ptr<MpiStudy> mpi;
  return run_guarded("study", [&] {
    mpi = std::make_unique<MpiStudy>();
    po::options_description options("options");
    // One option per line, as Boost.Program_options reads best.
    // clang-format off
    options.add_options()
        ("study", po::value<std::string>()->required(), "study file (TOML), e.g. studies/paper.toml")
        ("out", po::value<std::string>()->required(), "results file to write (HDF5)")
        ("trials", po::value<std::int64_t>(), "number of trials, replacing the study's")
        ("seed", po::value<std::int64_t>(), "study seed, replacing the study's")
        ("timeseries", po::value<std::int64_t>(),
         "keep the signals of the first K trials (-1: all), replacing the study's")
        ("controllers", po::value<std::string>(),
         "a,b: run only these controllers of the study, in this order")
        ("only-trial", po::value<std::int64_t>(),
         "replay this trial of the study alone, every signal kept (its numbers as in the study)")
        ("threads", po::value<int>()->default_value(0),
         "worker threads (0: one per core; one for a study with a Python law, whose calls take "
         "turns)")
        ("stop-wait", po::value<double>()->default_value(30.0),
         "after Ctrl-C or SIGTERM, wait at most this long (s) for the running trials")
        ("shard", po::value<std::string>(),
         "I/N: run shard I of N alone (trials with id % N == I-1), for `stewartlab merge`")
        ("resume", "add the missing trials to an existing results file of the same study "
         "(with a larger --trials: grow it)")
        ("overwrite", "replace an existing results file")
        ("quiet", "no progress on stderr (warnings and errors only)")
        ("log-trials", "instead of the progress bar or lines: one line per trial as it is "
         "written, \"[done/total] trial ID: NAME STATUS ...\"");
    // clang-format on
    add_study_override_options(options);
    add_law_library_options(options);
    po::positional_options_description positional;
    positional.add("study", 1);
    po::variables_map vm;
    if (parse_options("study STUDY.toml --out F.h5 [options]",
                      "Runs every controller of the study on each trial (an uncertainty "
                      "realization) and writes the results file;\nprints a summary, and the ITSE "
                      "table beside the paper's Table 1 when the study has its three laws.\n"
                      "Ctrl-C stops after the running trials (a second one abandons them); --resume "
                      "continues.\n"
                      "A [sweep] table runs each grid point of controller, plant or sensor keys "
                      "as a controller of its own\n(a variant, e.g. tsmc_prototype[k1=1000]) on "
                      "the same trials.\n"
                      "Under `mpirun -n K` the ranks share the runs and rank 0 writes the file; "
                      "--shard I/N and `stewartlab merge`\nsplit a study into independent jobs "
                      "(docs/guide/clusters.md).\n"
                      "Every study file key, with its unit, default and range: "
                      "docs/reference/study-file.md. Loading warns on stderr (and\nrecords it in the "
                      "controller's resolved table) when a law's boundary layer is narrower than "
                      "the\ncontrol period resolves or its inner gain above 2 m_low / T.",
                      options, args, vm, &positional)) {
      return kExitOk;
    }
    if (vm.count("resume") && vm.count("overwrite")) {
      throw InputError("--resume and --overwrite exclude each other");
    }
    if (vm.count("only-trial") && vm.count("resume")) {
      throw InputError("--only-trial writes a file of its own: it takes no --resume");
    }
    if (vm.count("quiet") && vm.count("log-trials")) {
      throw InputError("--quiet and --log-trials exclude each other");
    }
    StudyOverrides overrides;
    read_law_library_options(vm, overrides);
    read_study_override_options(vm, overrides);
    if (vm.count("controllers")) {
      overrides.controllers = controller_list(vm["controllers"].as<std::string>());
    }
    if (vm.count("only-trial")) overrides.timeseries = -1;  // the replay keeps every signal
    if (vm.count("trials")) overrides.trials = vm["trials"].as<std::int64_t>();
    if (vm.count("seed")) overrides.seed = vm["seed"].as<std::int64_t>();
    if (vm.count("timeseries")) {
      if (vm.count("only-trial")) throw InputError("--only-trial keeps every signal: no --timeseries");
      overrides.timeseries = vm["timeseries"].as<std::int64_t>();
    }
    const int threads = vm["threads"].as<int>();
    if (threads < 0) throw InputError("--threads must be >= 0");
    const double stop_wait = vm["stop-wait"].as<double>();
    if (!(stop_wait >= 0.0 && stop_wait <= 1e6)) {
      throw InputError("--stop-wait must be between 0 and 1e6 s");
    }
    const LoadedStudy study = load_study(vm["study"].as<std::string>(), overrides);

    if (mpi->is_worker()) return mpi->serve(study, threads);
    StudyOptions run;
    run.executor = mpi->attach(study, threads);
    run.out = vm["out"].as<std::string>();
    run.threads = threads;
    run.stop_wait = stop_wait;
    run.resume = vm.count("resume") > 0;
    run.overwrite = vm.count("overwrite") > 0;
    if (vm.count("only-trial")) run.trial = vm["only-trial"].as<std::int64_t>();
    if (vm.count("shard")) run.shard = parse_shard(vm["shard"].as<std::string>());
    install_stop_handler(run);
    const ProgressStyle style = vm.count("quiet")        ? ProgressStyle::quiet
                                : vm.count("log-trials") ? ProgressStyle::trial_lines
                                                         : ProgressStyle::automatic;
    const StudyReport report = run_study_with_progress(study, run, style);
    return finish_study(report, run.out);
  });
}

}  // namespace stewartlab::cli
