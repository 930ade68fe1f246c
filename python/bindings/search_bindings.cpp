// The worst-case search (stewartlab/search/worst_case_search.hpp) from Python: the compiled half
// of stewartlab.run_search (python/stewartlab/worst_case_search.py), which loads the study as
// `stewartlab search` does and turns what this returns into its SearchResult. Runs without the
// GIL, interruptible as a study is (interruptible_job.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "interruptible_job.hpp"
#include "stewartlab/search/search_replay.hpp"
#include "stewartlab/search/worst_case_search.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

// What the search's thread uses, shared with the caller's (a thread left behind keeps it).
struct SearchRun : InterruptibleJob {
  SearchRun(const LoadedStudy& s, const LoadedStudy* v) : study(s) {
    if (v) verify.emplace(*v);
  }
  void run() override { outcome = run_search(study, options); }
  const LoadedStudy study;  // copies: the caller's may be gone before a stuck thread
  std::optional<LoadedStudy> verify;
  SearchOptions options;
  SearchOutcome outcome;
};

// A run's objective value for Python: None for a run cut short.
py::object value_or_none(double value, RunStatus status) {
  return status == RunStatus::ok ? py::object(py::float_(value)) : py::object(py::none());
}

// The outcome as run_search's wrapper takes it: plain values, names as keys.
py::dict outcome_dict(const SearchRun& run) {
  const SearchOutcome& o = run.outcome;
  const SearchEvaluation& worst = o.evaluations[o.worst];
  py::dict point, units, margins;
  for (std::size_t k = 0; k < o.box.dimensions.size(); ++k) {
    point[py::str(o.box.dimensions[k].key)] = worst.values[k];
    units[py::str(o.box.dimensions[k].key)] = o.box.dimensions[k].unit;
  }
  const auto& requirements = run.study.spec.run.requirements;
  for (std::size_t k = 0; k < requirements.size(); ++k) {
    margins[py::str(requirements[k].name)] = worst.margins[k];
  }
  py::list noise;
  for (const SearchRerun& r : o.noise_reruns) noise.append(value_or_none(r.value, r.status));
  return py::dict(py::arg("objective") = run.options.objective.name,
                  py::arg("objective_units") = run.options.objective.units,
                  py::arg("value") = value_or_none(worst.value, worst.status),
                  py::arg("status") = run_status_name(worst.status), py::arg("trial") = worst.trial,
                  py::arg("point") = point, py::arg("units") = units, py::arg("margins") = margins,
                  py::arg("evaluations") = o.evaluations.size(),
                  py::arg("fixing_options") = o.fixing_options, py::arg("noise_values") = noise,
                  py::arg("verified") = o.verified
                                            ? value_or_none(o.verified->value, o.verified->status)
                                            : py::none());
}

std::string stop_message(const SearchRun& run, double stop_wait, bool left_behind) {
  std::ostringstream msg;
  msg << "run_search stopped by a signal: ";
  if (left_behind) {
    msg << "its running batch did not end within stop_wait (" << stop_wait
        << " s; after a second signal, 1 s) and is left running on its thread; " << run.options.out
        << " is as a killed search leaves it";
  } else {
    msg << run.outcome.evaluations.size() << " evaluations are in " << run.options.out
        << " (no re-runs of the worst point)";
  }
  return msg.str();
}

}  // namespace

void bind_search(py::module_& m) {
  m.def(
      "_run_search",
      [](const LoadedStudy& study, const std::string& law,
         const std::vector<std::string>& objective, std::int64_t budget, const std::string& method,
         const std::string& out, bool overwrite, bool resume, int threads, std::int64_t noise_seeds,
         const LoadedStudy* verify, const std::string& verify_name, double stop_wait) {
        // The command line's checks (search_command.cpp), naming run_search's keywords.
        constexpr OptionSpelling python = OptionSpelling::python;
        check_threads(threads, python);
        check_one_controller(study, law, python);
        check_noise_seeds(noise_seeds, python);
        check_stop_wait("run_search", stop_wait);
        auto run = std::make_shared<SearchRun>(study, verify);
        SearchOptions& options = run->options;
        options.objective = parse_objective_option(objective, study.spec.run.requirements, python);
        options.method = parse_search_method(method, python);
        options.budget = budget;
        options.noise_seeds = noise_seeds;
        options.verify = run->verify ? &*run->verify : nullptr;
        options.verify_name = verify_name;
        options.out = out;
        options.overwrite = overwrite;
        options.resume = resume;
        options.threads = threads;
        options.stop = &run->stop;
        options.spelling = python;
        JobEnd end = run_interruptible(run, stop_wait, {});
        raise_job_end(end, *run, [&] { return stop_message(*run, stop_wait, end.left_behind); });
        return outcome_dict(*run);
      },
      py::arg("study"), py::arg("law"), py::arg("objective"), py::arg("budget"), py::arg("method"),
      py::arg("out"), py::arg("overwrite"), py::arg("resume"), py::arg("threads"),
      py::arg("noise_seeds"), py::arg("verify"), py::arg("verify_name"), py::arg("stop_wait"),
      "The search of a Study loaded for one controller, into the file `out` (as `stewartlab "
      "search`); for stewartlab.run_search, which documents the arguments.");
  m.def(
      "_check_verify_plant",
      [](const std::string& plant) { check_verify_plant(plant, OptionSpelling::python); },
      py::arg("plant"),
      "Raises InputError unless `plant` is one to verify a search's worst point on.");
  m.def(
      "_search_replay_command",
      [](const std::string& study_path, const std::string& model, const std::string& plant,
         const std::vector<std::string>& settings, const std::string& controller,
         const std::vector<std::string>& fixing_options) {
        return replay_command({study_path, model, plant, settings}, controller, fixing_options);
      },
      py::arg("study_path"), py::arg("model"), py::arg("plant"), py::arg("settings"),
      py::arg("controller"), py::arg("fixing_options"),
      "The words of the `stewartlab simulate` command that replays a search's worst point.");
}

}  // namespace stewartlab::python
