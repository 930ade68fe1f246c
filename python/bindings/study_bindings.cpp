// Study files and the study runner: load a study (with the command line's overrides), look at
// what it resolved, run it into a results file. Runs without the GIL; a study's Python laws take
// it for each call from the worker threads (python_law.hpp).
#include <filesystem>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "interruptible_job.hpp"
#include "interruptible_study.hpp"
#include "stewartlab/error.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/results/results_merge.hpp"
#include "stewartlab/runner/study_runner.hpp"
#include "stewartlab/runner/worker_threads.hpp"
#include "stewartlab/study/plant_kind_name.hpp"
#include "stewartlab/study/trial_sampler.hpp"

namespace py = pybind11;

namespace stewartlab::python {

namespace {

// A copy of the study's trajectory: the study's own is shared by its runs and immutable.
std::shared_ptr<Trajectory> trajectory_copy(const Trajectory& t) {
  if (const auto* s = dynamic_cast<const SinusoidTrajectory*>(&t)) {
    return std::make_shared<SinusoidTrajectory>(*s);
  }
  if (const auto* p = dynamic_cast<const PointToPointTrajectory*>(&t)) {
    return std::make_shared<PointToPointTrajectory>(*p);
  }
  throw std::logic_error("a trajectory type the bindings do not know");
}

void bind_loaded_study(py::module_& m) {
  // dynamic_attr: load_study keeps its arguments on the Study (_load_arguments, and the working
  // directory: _load_directory), with which run_study's processes load it again.
  py::class_<LoadedStudy>(m, "Study", py::dynamic_attr(),
                          "A loaded study file: its model and what it resolved (from "
                          "load_study()).")
      .def_readonly("model", &LoadedStudy::model, "its PlatformModel")
      .def_property_readonly(
          "name", [](const LoadedStudy& s) { return s.spec.name; }, "its name")
      .def_property_readonly(
          "description", [](const LoadedStudy& s) { return s.spec.description; }, "one line")
      .def_property_readonly(
          "source", [](const LoadedStudy& s) { return s.spec.source; }, "the study file")
      .def_property_readonly(
          "seed", [](const LoadedStudy& s) { return s.spec.seed; }, "study seed")
      .def_property_readonly(
          "trials", [](const LoadedStudy& s) { return s.spec.trials; }, "trials planned")
      .def_property_readonly(
          "plant", [](const LoadedStudy& s) { return plant_kind_name(s.spec.plant); },
          "simbody, task_space or plate")
      .def_property_readonly(
          "integrator", [](const LoadedStudy& s) { return s.spec.integrator; },
          "the Simbody plant's IntegratorSpec")
      .def_property_readonly(
          "conditions", [](const LoadedStudy& s) { return s.spec.conditions; },
          "the nominal PlantConditions (trials draw theirs: "
          "trial_conditions())")
      .def_property_readonly(
          "noise", [](const LoadedStudy& s) { return s.spec.noise; },
          "the nominal VelocityNoiseSpec")
      .def_property_readonly(
          "run", [](const LoadedStudy& s) { return s.spec.run; },
          "its runs' RunSpec (a trial's start pose: trial_start_pose())")
      .def_property_readonly(
          "log_rate", [](const LoadedStudy& s) { return s.spec.log_rate; }, "Hz")
      .def_property_readonly(
          "trajectory", [](const LoadedStudy& s) { return trajectory_copy(*s.spec.trajectory); },
          "a copy of its reference Trajectory")
      .def_property_readonly(
          "controllers",
          [](const LoadedStudy& s) {
            py::list out;
            for (const ControllerSpec& c : s.spec.controllers) {
              out.append(py::dict(py::arg("name") = c.name, py::arg("law") = c.law,
                                  py::arg("setup") = std::const_pointer_cast<LawSetup>(c.setup)));
            }
            return out;
          },
          "its controllers in order: dicts of name, law and setup (a Law)")
      .def_property_readonly(
          "resolved_config", [](const LoadedStudy& s) { return s.spec.resolved_config; },
          "the study and model with every default, as TOML text")
      .def_property_readonly(
          "warnings", [](const LoadedStudy& s) { return s.spec.warnings; },
          "what its control period cannot deliver")
      .def(
          "trial_seed",
          [](const LoadedStudy& s, std::int64_t id) { return trial_seed(s.spec.seed, id); },
          py::arg("id"), "The seed of trial `id`'s noise (its Sensor's).")
      .def(
          "trial_conditions",
          [](const LoadedStudy& s, std::int64_t id) {
            return trial_conditions(s.spec, prepare_trial(s.spec, id).params);
          },
          py::arg("id"), "Trial `id`'s PlantConditions (its draws of the uncertainty).")
      .def(
          "trial_noise",
          [](const LoadedStudy& s, std::int64_t id) {
            return trial_noise(s.spec, prepare_trial(s.spec, id).params);
          },
          py::arg("id"), "Trial `id`'s VelocityNoiseSpec.")
      .def(
          "trial_start_pose",
          [](const LoadedStudy& s, std::int64_t id) {
            return trial_start_pose(s.spec, prepare_trial(s.spec, id).params);
          },
          py::arg("id"), "Trial `id`'s start pose (m, rad).");
}

// run_study's checks of its arguments, also made by stewartlab.run_study's processes before
// any child starts (a child's refusal would race the others' start). The command line's bounds
// (study_command.cpp), with the argument's name.
void check_run_study_arguments(int threads, bool resume, bool overwrite,
                               const std::optional<std::int64_t>& trial,
                               const std::optional<std::string>& shard, double stop_wait,
                               const py::object& progress) {
  if (threads < 0) {
    throw InputError("run_study: threads must be 0 (one per core) or more, got " +
                     std::to_string(threads));
  }
  check_stop_wait("run_study", stop_wait);
  if (resume && overwrite) {
    throw InputError("run_study: resume and overwrite exclude each other (resume adds the "
                     "missing trials to the file, overwrite replaces it)");
  }
  if (trial && shard) {
    throw InputError("run_study: trial and shard exclude each other (trial runs one "
                     "trial, shard a share of them)");
  }
  if (!progress.is_none() && !PyCallable_Check(progress.ptr())) {
    throw InputError("run_study: progress must be None or callable as "
                     "progress(trials_in_file, trials_planned)");
  }
}

void bind_runner(py::module_& m) {
  py::class_<StudyReport>(m, "StudyReport",
                          "What run_study did; the results are in the file (stewartlab.results).")
      .def(py::init([](std::int64_t total, std::int64_t in_file, std::int64_t run,
                       bool interrupted) { return StudyReport{total, in_file, run, interrupted}; }),
           py::kw_only(), py::arg("trials_total"), py::arg("trials_in_file"),
           py::arg("trials_run"), py::arg("interrupted"))
      .def_readonly("trials_total", &StudyReport::trials_total, "trials the study plans")
      .def_readonly("trials_in_file", &StudyReport::trials_in_file, "trials written")
      .def_readonly("trials_run", &StudyReport::trials_run,
                    "of those, the trials run now (not resumed)")
      .def_readonly("interrupted", &StudyReport::interrupted, "whether it was stopped");
  m.def(
      "load_study",
      [](const std::string& path, const std::string& model, std::optional<std::int64_t> trials,
         std::optional<std::int64_t> seed, std::optional<std::int64_t> timeseries,
         std::optional<double> duration, std::optional<double> control_rate,
         const std::string& plant, const std::vector<std::string>& controllers,
         const std::vector<std::string>& settings, bool nominal) {
        StudyOverrides o{model, trials,     seed,     timeseries, duration,
                         control_rate, plant, controllers, settings, nominal, {}, {}};
        py::object study = py::cast([&] {
          py::gil_scoped_release release;  // a Python law's reader takes it back
          return load_study(path, o);
        }());
        study.attr("_load_arguments") = py::dict(
            py::arg("path") = path, py::arg("model") = model, py::arg("trials") = trials,
            py::arg("seed") = seed, py::arg("timeseries") = timeseries,
            py::arg("duration") = duration, py::arg("control_rate") = control_rate,
            py::arg("plant") = plant, py::arg("controllers") = controllers,
            py::arg("settings") = settings, py::arg("nominal") = nominal);
        // Against which its relative paths (the study file, --model, the python laws) resolve.
        study.attr("_load_directory") = std::filesystem::current_path().string();
        return study;
      },
      py::arg("path"), py::kw_only(), py::arg("model") = "", py::arg("trials") = py::none(),
      py::arg("seed") = py::none(), py::arg("timeseries") = py::none(),
      py::arg("duration") = py::none(), py::arg("control_rate") = py::none(), py::arg("plant") = "",
      py::arg("controllers") = std::vector<std::string>{},
      py::arg("settings") = std::vector<std::string>{}, py::arg("nominal") = false,
      "Loads a study file (docs/reference/study-file.md), with the command line's overrides "
      "(--model, "
      "--trials, ...; controllers: keep only these, in this order; settings: --set KEY=VALUE "
      "texts). Its controllers may name "
      "Python laws registered before. Bad input raises InputError (a ValueError) naming file "
      "and key.");
  m.def(
      "run_study",
      [](const LoadedStudy& study, const std::string& out, int threads, bool resume,
         bool overwrite, std::optional<std::int64_t> trial, std::optional<std::string> shard,
         double stop_wait, const py::object& progress) {
        check_run_study_arguments(threads, resume, overwrite, trial, shard, stop_wait, progress);
        StudyOptions options;
        options.out = out;
        options.threads = threads;
        options.resume = resume;
        options.overwrite = overwrite;
        options.spelling = OptionSpelling::python;
        options.trial = trial;
        if (shard) options.shard = parse_shard(*shard, "run_study: shard");
        options.stop_wait = stop_wait;
        return run_study_until_interrupted(study, options, progress);
      },
      py::arg("study"), py::arg("out"), py::kw_only(), py::arg("threads") = 0,
      py::arg("resume") = false, py::arg("overwrite") = false, py::arg("trial") = py::none(),
      py::arg("shard") = py::none(), py::arg("stop_wait") = 30.0,
      py::arg("progress") = py::none(),
      "Runs a Study into the results file `out` (docs/reference/results-format.md), as `stewartlab "
      "study` does, in this process: threads (0: one per core, or one for a study with a Python "
      "law), resume, overwrite, trial (run "
      "that trial alone), shard (\"I/N\": the trials whose id % N == I - 1, as --shard; "
      "merge_results joins the N files). Python laws are called from the worker threads, one at "
      "a time under the GIL (stewartlab.run_study's processes runs a study on several "
      "processes). progress(trials_in_file, trials_planned), if given, is called as trials are "
      "written. Ctrl-C (KeyboardInterrupt) stops it as on the command line: no new trial starts, "
      "the running ones get at most stop_wait seconds (0 .. 1e6; a second Ctrl-C: none), the "
      "finished ones stay in the file (resume completes it), and the KeyboardInterrupt is "
      "raised, saying what the file holds; a run that never returns (a law that sleeps) is left "
      "on its thread. threads >= 0; resume and overwrite exclude each other (ValueError). "
      "Returns a StudyReport.");
  m.def("_check_run_study_arguments", &check_run_study_arguments, py::arg("threads"),
        py::arg("resume"), py::arg("overwrite"), py::arg("trial"), py::arg("shard"),
        py::arg("stop_wait"), py::arg("progress"),
        "Raises InputError as run_study does for these arguments; for run_study's processes, "
        "before any child starts.");
  m.def(
      "_check_study_output",
      [](const LoadedStudy& study, const std::string& out, std::optional<bool> overwrite) {
        check_study_output(study.spec, out);
        if (overwrite) check_results_may_be_created(out, *overwrite, OptionSpelling::python);
      },
      py::arg("study"), py::arg("out"), py::arg("overwrite") = py::none(),
      "Raises InputError unless `out` can take the study's results (run_study's check of its "
      "path, before anything is written); with `overwrite` given, also unless a new file may "
      "be started there (an existing file or journal needs overwrite=True). For run_study's "
      "processes.");
  m.def(
      "_worker_threads",
      [](const LoadedStudy& study, int requested, int cores) {
        return worker_threads(study.spec, requested, cores);
      },
      py::arg("study"), py::arg("requested"), py::arg("cores"),
        "The worker threads of one process (runner/worker_threads.hpp): `requested` if above 0, "
        "else one per core of `cores`, or one when a controller's law takes its calls one at a "
        "time (a Python law); for run_study's processes.");
  m.def(
      "merge_results",
      [](const std::string& out, const std::vector<std::string>& shards, bool overwrite) {
        py::gil_scoped_release release;
        return merge_results(out, shards, overwrite, OptionSpelling::python).trials;
      },
      py::arg("out"), py::arg("shards"), py::kw_only(), py::arg("overwrite") = false,
      "Joins the results files of a study's shards (run_study(..., shard=\"I/N\") or "
      "`stewartlab study --shard I/N`, every I once) into `out`, the file one process writes, "
      "as `stewartlab merge` does; returns the trials merged. Shards of different "
      "configurations, missing, repeated or incomplete ones raise InputError naming the file.");
}

}  // namespace

void bind_studies(py::module_& m) {
  bind_loaded_study(m);
  bind_runner(m);
}

}  // namespace stewartlab::python
