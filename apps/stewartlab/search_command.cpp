// `stewartlab search STUDY --law L --objective OBJ --budget N`: the worst realization of a
// study's uncertainty box for one controller (worst_case_search.hpp).
#include <cmath>
#include <iomanip>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/error.hpp"
#include "study_output.hpp"
#include "study_summary.hpp"
#include "worst_case_search.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {
namespace {

SearchMethod parse_method(const std::string& name) {
  if (name == "corners") return SearchMethod::corners;
  if (name == "sobol") return SearchMethod::sobol;
  if (name == "optimizer") return SearchMethod::optimizer;
  throw InputError("--method '" + name + "': unknown (allowed: corners, sobol, optimizer)");
}

// A shell word: quoted when it holds anything but safe characters.
std::string shell_word(const std::string& word) {
  if (word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                             "_-+=./,:@%") == std::string::npos) {
    return word;
  }
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void print_outcome(std::ostream& out, const SearchOutcome& o, const SearchOptions& options,
                   const LoadedStudy& study, const std::string& replay) {
  const SearchEvaluation& worst = o.evaluations[o.worst];
  const auto& requirements = study.spec.run.requirements;
  out << std::setprecision(6) << "\nsearch: " << study.spec.controllers.front().name
      << ", objective " << options.objective.name << " (" << options.objective.units << "), "
      << o.evaluations.size() << " evaluation(s) of a budget of " << options.budget << "\n";
  out << "worst: ";
  if (worst.status == RunStatus::ok) {
    out << options.objective.name << " = " << worst.value << " " << options.objective.units;
  } else {
    out << "the run " << run_status_name(worst.status);
  }
  out << ", trial " << worst.trial << " of " << options.out << ", at\n";
  for (std::size_t k = 0; k < o.box.dimensions.size(); ++k) {
    const std::string& unit = o.box.dimensions[k].unit;
    out << "  " << o.box.dimensions[k].key << " = " << worst.values[k]
        << (unit == "1" ? "" : " " + unit) << "\n";
  }
  for (std::size_t k = 0; k < requirements.size(); ++k) {
    out << (k == 0 ? "margins there: " : ", ") << requirements[k].name << " " << worst.margins[k]
        << " " << requirements[k].units;
  }
  if (!requirements.empty()) out << "\n";
  out << "replay: " << replay << "\n";
}

}  // namespace

int search_command(const std::vector<std::string>& args) {
  return run_guarded("search", [&] {
    po::options_description options("options");
    // clang-format off
    options.add_options()
        ("study", po::value<std::string>()->required(), "study file (TOML) whose [uncertainty] "
         "ranges are the box searched")
        ("law", po::value<std::string>()->required(), "the study's controller to break")
        ("objective", po::value<std::vector<std::string>>()->multitoken()->required(),
         "what to make worst: requirement NAME (its margin, lowest), final_error (max |e| over "
         "the final window on X, Y, Z), itse (X + Y + Z), peak_force or saturation_time "
         "(largest over the legs): highest")
        ("budget", po::value<std::int64_t>()->required(), "evaluations (runs) at most")
        ("method", po::value<std::string>()->default_value("optimizer"),
         "corners, sobol or optimizer (the corners or a Sobol start, then pagmo2's "
         "generational particle swarm)")
        ("out", po::value<std::string>(), "results file to write (default: search.h5)")
        ("model", po::value<std::string>(), "model file, replacing the study's 'model'")
        ("plant", po::value<std::string>(),
         "simbody, task_space or plate, replacing the study's 'plant.type'")
        ("set", po::value<std::vector<std::string>>()->composing(),
         "KEY=VALUE: replace one study key (as `study --set`); repeatable")
        ("threads", po::value<int>()->default_value(0), "worker threads (0: one per core)")
        ("overwrite", "replace an existing results file")
        ("quiet", "print only the outcome, not the file's summary");
    // clang-format on
    po::positional_options_description positional;
    positional.add("study", 1);
    po::variables_map vm;
    if (parse_options("search STUDY.toml --law L --objective OBJ --budget N [options]",
                      "Searches the study's [uncertainty] box for the realization that makes one "
                      "controller worst.\nEvery evaluation is a trial of an ordinary results file "
                      "(its draws in /trials/params), all with\ntrial 0's velocity noise (common "
                      "random numbers); prints the worst value, its point, the requirement\n"
                      "margins there, and the `stewartlab simulate` command that replays it.",
                      options, args, vm, &positional)) {
      return kExitOk;
    }
    StudyOverrides overrides;
    overrides.controllers = {vm["law"].as<std::string>()};
    if (vm.count("set")) overrides.settings = vm["set"].as<std::vector<std::string>>();
    if (vm.count("model")) overrides.model = non_empty_option(vm, "model", "a model file");
    if (vm.count("plant")) {
      overrides.plant = non_empty_option(vm, "plant", "simbody, task_space or plate");
    }
    const int threads = vm["threads"].as<int>();
    if (threads < 0) throw InputError("--threads must be >= 0");
    const std::string study_path = vm["study"].as<std::string>();
    const LoadedStudy study = load_study(study_path, overrides);
    if (study.spec.controllers.size() != 1) {
      throw InputError("--law " + vm["law"].as<std::string>() +
                       ": names a controller with a [sweep]; search one variant at a time "
                       "(its name, e.g. tsmc_prototype[k1=1000])");
    }
    for (const std::string& warning : study.spec.warnings) {
      std::cerr << "warning: " << warning << "\n";
    }
    SearchOptions search;
    search.out = vm.count("out") ? vm["out"].as<std::string>() : "search.h5";
    search.overwrite = vm.count("overwrite") > 0;
    search.threads = threads;
    search.objective = parse_search_objective(vm["objective"].as<std::vector<std::string>>(),
                                              study.spec.run.requirements);
    search.method = parse_method(vm["method"].as<std::string>());
    search.budget = vm["budget"].as<std::int64_t>();
    search.stop = &install_stop_signals();
    const SearchOutcome outcome = run_search(study, search);

    std::string replay = "stewartlab simulate --study " + shell_word(study_path) +
                         " --controller " + shell_word(study.spec.controllers.front().name);
    if (vm.count("model")) replay += " --model " + shell_word(vm["model"].as<std::string>());
    if (vm.count("plant")) replay += " --plant " + shell_word(vm["plant"].as<std::string>());
    if (vm.count("set")) {
      for (const auto& s : vm["set"].as<std::vector<std::string>>()) {
        replay += " --set " + shell_word(s);
      }
    }
    for (const std::string& s : outcome.fixing_options) replay += " --set " + shell_word(s);
    replay += " --out worst.h5";
    if (!vm.count("quiet")) {
      print_results_summary(std::cout, search.out, read_results_summary(search.out, false),
                            STEWARTLAB_PAPER_TABLE);
    }
    print_outcome(std::cout, outcome, search, study, replay);
    const bool stopped = search.stop->load();
    std::cerr << (stopped ? "stopped: " : "wrote ") << search.out << " ("
              << outcome.evaluations.size() << " evaluations)\n";
    return stopped ? 130 : kExitOk;
  });
}

}  // namespace stewartlab::cli
