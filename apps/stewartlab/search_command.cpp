// `stewartlab search STUDY --law L --objective OBJ --budget N`: the worst realization of a
// study's uncertainty box for one controller (stewartlab/search/worst_case_search.hpp).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "stewartlab/mpi/mpi_study.hpp"
#include "stewartlab/search/search_replay.hpp"
#include "stewartlab/search/worst_case_search.hpp"
#include "stewartlab/study/plant_kind_name.hpp"
#include "study_output.hpp"
#include "study_override_options.hpp"
#include "study_summary.hpp"

namespace po = boost::program_options;

namespace stewartlab::cli {
namespace {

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

// A re-run's value, or how it ended when cut short.
std::string rerun_text(const SearchRerun& r, const SearchObjective& objective) {
  std::ostringstream text;
  text << std::setprecision(6);
  if (r.status == RunStatus::ok) {
    text << r.value << " " << objective.units;
  } else {
    text << "the run " << run_status_name(r.status);
  }
  return text.str();
}

void print_reruns(std::ostream& out, const SearchOutcome& o, const SearchOptions& options,
                  const std::string& search_plant) {
  const SearchObjective& objective = options.objective;
  const SearchEvaluation& worst = o.evaluations[o.worst];
  if (!o.noise_reruns.empty()) {
    std::vector<double> values;
    for (const SearchRerun& r : o.noise_reruns) {
      if (r.status == RunStatus::ok) values.push_back(r.value);
    }
    out << std::setprecision(6) << "noise seeds: " << objective.name << " over "
        << o.noise_reruns.size() << " seed(s) (trials 0.." << o.noise_reruns.size() - 1
        << "'s; the search's is 0): ";
    if (values.empty()) {
      out << "every run cut short\n";
    } else {
      const auto [low, high] = std::minmax_element(values.begin(), values.end());
      out << "min " << *low << ", median " << median(values) << ", max " << *high << " "
          << objective.units;
      if (values.size() < o.noise_reruns.size()) {
        out << " (" << o.noise_reruns.size() - values.size() << " cut short)";
      }
      out << "\n";
    }
  }
  if (o.verified) {
    const SearchRerun search{worst.value, worst.status, worst.margins};
    out << "verify: " << objective.name << " on " << options.verify_name << " "
        << rerun_text(*o.verified, objective) << ", on " << search_plant << " (the search's) "
        << rerun_text(search, objective) << "\n";
  }
}

}  // namespace

int search_command(const std::vector<std::string>& args) {
  // Under mpirun: every rank runs this command; rank 0 searches and writes, the others run the
  // batches' candidates it sends them (mpi_study.hpp).
  std::unique_ptr<MpiStudy> mpi;
  return run_guarded("search", [&] {
    mpi = std::make_unique<MpiStudy>();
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
        ("noise-seeds", po::value<std::int64_t>()->default_value(10),
         "K: re-run the worst point on the noise of trials 0..K-1 (trial 0's is the search's) and "
         "print the objective's min, median and max over them; 0: no re-runs")
        ("verify", po::value<std::string>(),
         "PLANT: re-run the worst point on this plant (simbody: the closed chain; task_space or "
         "plate) and print its value beside the search plant's")
        ("out", po::value<std::string>(), "results file to write (default: search.h5)")
        ("threads", po::value<int>()->default_value(0),
         "worker threads (0: one per core; one for a study with a Python law, whose calls take "
         "turns)")
        ("overwrite", "replace an existing results file")
        ("resume", "continue a search stopped or killed part way: the same command again, the "
         "trials in --out taken as recorded and only the missing ones run (the file's search and "
         "study must be this command's)")
        ("quiet", "print only the outcome, not the file's summary");
    // clang-format on
    add_study_override_options(options);
    po::positional_options_description positional;
    positional.add("study", 1);
    po::variables_map vm;
    if (parse_options("search STUDY.toml --law L --objective OBJ --budget N [options]",
                      "Searches the study's [uncertainty] box for the realization that makes one "
                      "controller worst.\nEvery evaluation is a trial of an ordinary results file "
                      "(its draws in /trials/params), all with\ntrial 0's velocity noise (common "
                      "random numbers); prints the worst value, its point, the requirement\n"
                      "margins there, and the `stewartlab simulate` command that replays it.\n"
                      "Under `mpirun -n K` each batch (the corners, the Sobol points, a swarm's "
                      "generation) is shared by\nthe ranks' threads; rank 0 writes the same file "
                      "as one process. Ctrl-C stops after the running batch; --resume\n"
                      "continues the file, which ends equal to an uninterrupted search's.",
                      options, args, vm, &positional)) {
      return kExitOk;
    }
    StudyOverrides overrides;
    overrides.controllers = {vm["law"].as<std::string>()};
    read_study_override_options(vm, overrides);
    const int threads = vm["threads"].as<int>();
    check_threads(threads, OptionSpelling::command_line);
    const std::string study_path = vm["study"].as<std::string>();
    const LoadedStudy study = load_study(study_path, overrides);
    check_one_controller(study, vm["law"].as<std::string>(), OptionSpelling::command_line);
    SearchOptions search;
    search.noise_seeds = vm["noise-seeds"].as<std::int64_t>();
    check_noise_seeds(search.noise_seeds, OptionSpelling::command_line);
    std::optional<LoadedStudy> verify;
    if (vm.count("verify")) {
      search.verify_name = vm["verify"].as<std::string>();
      check_verify_plant(search.verify_name, OptionSpelling::command_line);
      StudyOverrides verify_overrides = overrides;
      verify_overrides.plant = search.verify_name;
      verify = load_study(study_path, verify_overrides);
      search.verify = &*verify;
    }
    search.objective =
        parse_objective_option(vm["objective"].as<std::vector<std::string>>(),
                               study.spec.run.requirements, OptionSpelling::command_line);
    search.method =
        parse_search_method(vm["method"].as<std::string>(), OptionSpelling::command_line);
    search.budget = vm["budget"].as<std::int64_t>();
    if (mpi->is_worker()) return mpi->serve(study, threads);
    search.executor = mpi->attach(study, threads);
    for (const std::string& warning : study.spec.warnings) {
      std::cerr << "warning: " << warning << "\n";
    }
    search.out = vm.count("out") ? vm["out"].as<std::string>() : "search.h5";
    search.overwrite = vm.count("overwrite") > 0;
    search.resume = vm.count("resume") > 0;
    search.threads = threads;
    search.stop = &install_stop_signals();
    const SearchOutcome outcome = run_search(study, search);
    if (!outcome.repair.empty()) std::cerr << "repaired: " << outcome.repair << "\n";

    const SearchStudySource source{study_path, overrides.model, overrides.plant,
                                   overrides.settings};
    std::string replay;
    for (const std::string& word :
         replay_command(source, study.spec.controllers.front().name, outcome.fixing_options)) {
      replay += (replay.empty() ? "" : " ") + shell_word(word);
    }
    if (!vm.count("quiet")) {
      print_results_summary(std::cout, search.out, read_results_summary(search.out, false),
                            STEWARTLAB_PAPER_TABLE);
    }
    print_outcome(std::cout, outcome, search, study, replay);
    print_reruns(std::cout, outcome, search, plant_kind_name(study.spec.plant));
    const bool stopped = search.stop->load();
    std::cerr << (stopped ? "stopped: " : "wrote ") << search.out << " ("
              << outcome.evaluations.size() << " evaluations)\n";
    return stopped ? 130 : kExitOk;
  });
}

}  // namespace stewartlab::cli
