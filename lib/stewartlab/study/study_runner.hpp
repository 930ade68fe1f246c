#pragma once
// Runs a study on one machine: runs (a trial's controllers) spread over threads (each run builds
// its own plant,
// so no Simbody System is shared), results written to the HDF5 file in trial order as they
// finish, so that the file holds the same numbers whatever the thread count, and a stop or a
// kill never loses a finished trial.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stewartlab/io/results_file.hpp"
#include "stewartlab/io/study_file.hpp"
#include "stewartlab/nominal/inertia_bounds.hpp"
#include "stewartlab/sim/theorem1.hpp"
#include "stewartlab/sim/trial.hpp"
#include "stewartlab/study/shard.hpp"

namespace stewartlab {

// Everything one trial produced: every controller on the same realization.
struct TrialOutcome {
  std::int64_t id = 0;
  std::uint64_t seed = 0;
  TrialParams params;
  std::vector<TrialResult> runs;     // one per controller, in the study's order
  std::vector<TheoryBounds> bounds;  // likewise
  bool keep_timeseries = false;
};

// Property 1 bounds used for the theory columns, computed once per study over the poses its
// runs visit (study/visited_inertia.hpp). Theorem 1's V = 1/2 s^T M s is in the plant's own
// inertia M, so the theory columns use the full task inertia (legs included) for the Simbody
// plant and M0 for the plate plant, whose inertia M0 is.
struct StudyContext {
  double m_low = 0.0;  // kg (kg m^2 in rotation): the bounds the theory columns use
  double m_high = 0.0;
  InertiaBounds nominal{};  // M0 over the visited poses
  InertiaBounds full{};     // the Simbody plant's task inertia there (= nominal for the plate)
  // The contexts of the sweep variants that run on a plant of their own (payload, leg masses),
  // by their ControllerSpec::setting.
  std::map<const StudySpec*, std::shared_ptr<const StudyContext>> settings;
};

StudyContext study_context(const LoadedStudy& study);

// The context controller `c`'s runs take: the study's, or its plant variant's.
const StudyContext& controller_context(const StudyContext& context, const StudySpec& spec,
                                       std::size_t c);

// Trial `id`'s realization: its seed, parameters and whether its signals are kept (no runs).
TrialOutcome prepare_trial(const StudySpec& spec, std::int64_t id);

// Runs controller `c` of the study on the prepared trial; returns its result and bounds.
// `abandon`: see run_trial.
std::pair<TrialResult, TheoryBounds> run_controller(const LoadedStudy& study,
                                                    const StudyContext& context,
                                                    const TrialOutcome& trial, std::size_t c,
                                                    const std::atomic<bool>* abandon = nullptr);

// Runs trial `id` of the study: every controller on the same realization.
TrialOutcome run_study_trial(const LoadedStudy& study, const StudyContext& context,
                             std::int64_t id);

// Where a study's runs execute, when not on this process's threads alone (MPI: on other
// processes too, apps/stewartlab/mpi_study.cpp): run_study starts `slots` threads, and slot k's
// thread has run(k, trial, c, abandon) do run_controller's job.
struct RunExecutor {
  int slots = 1;
  std::function<std::pair<TrialResult, TheoryBounds>(int slot, const TrialOutcome& trial,
                                                     std::size_t c,
                                                     const std::atomic<bool>* abandon)>
      run;
};

struct StudyOptions {
  std::string out;
  int threads = 0;  // 0: one per core
  bool resume = false;
  bool overwrite = false;
  std::optional<std::int64_t> trial;        // run this trial alone (its draws and noise), not all
  std::optional<Shard> shard;               // run this shard's trials alone (not with `trial`)
  std::optional<RunExecutor> executor;      // unset: run_controller on `threads` threads
  // Set (e.g. by SIGINT) to start no new trial: the running ones finish, for at most
  // `stop_wait` seconds, after which they are abandoned (not written).
  const std::atomic<bool>* stop = nullptr;
  double stop_wait = 30.0;  // s
  // Set (e.g. by a second SIGINT) to abandon the running trials at once.
  const std::atomic<bool>* abort = nullptr;
  // Called after each run (from a worker thread, under the runner's lock: keep it short) with
  // the runs done so far, those already in the file included, and the runs planned.
  std::function<void(const TrialResult& run, std::int64_t runs_done, std::int64_t runs_total)>
      on_run;
  // Called in trial order after each trial is written (for progress output).
  std::function<void(const TrialOutcome&, std::int64_t done, std::int64_t total)> on_trial;
  // Called once when a stop is seen, with the ids of the trials it waits for.
  std::function<void(const std::vector<std::int64_t>& running)> on_stop;
  // Called when fewer worker threads than asked for could be created (at least one was).
  std::function<void(int created, int wanted, const std::string& why)> on_thread_shortage;
  // Called when --resume rebuilt a damaged results file from its journal, saying how.
  std::function<void(const std::string& how)> on_repair;
};

// What run_study did; the results themselves are in the file (read_results_summary), so that
// memory does not grow with the trials.
struct StudyReport {
  std::int64_t trials_total = 0;
  std::int64_t trials_in_file = 0;
  std::int64_t trials_run = 0;  // of those in the file, the ones run now (not resumed)
  bool interrupted = false;
};

// Throws InputError when `out` cannot take the study's results: a path the writer refuses
// (output_path.hpp: not a regular file, other names, too long a name), or the study or model
// file itself. Run before the study's preparation, so that the refusal comes first.
void check_study_output(const StudySpec& spec, const std::string& out);

// What the results file gets of a finished trial (its runs referenced, not copied).
TrialRecord trial_record(const StudySpec& spec, const TrialOutcome& outcome);

// The results file's header of a study, but for what depends on the trials it will hold:
// `trials`, `timeseries_trials` and `shard` are left to the caller.
ResultsHeader study_results_header(const LoadedStudy& study);

StudyReport run_study(const LoadedStudy& study, const StudyOptions& options);

}  // namespace stewartlab
