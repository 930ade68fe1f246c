#include "stewartlab/runner/study_runner.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>
#include <thread>

#include "stewartlab/error.hpp"
#include "stewartlab/results/output_path.hpp"
#include "stewartlab/results/results_file.hpp"
#include "stewartlab/runner/run_scheduler.hpp"
#include "stewartlab/runner/worker_threads.hpp"
#include "stewartlab/study/trial_sampler.hpp"

namespace stewartlab {

void check_study_output(const StudySpec& spec, const std::string& out) {
  const std::string path = resolve_output_path(out);
  validate_output_path(path);
  validate_not_an_input(path, {spec.source, spec.model_path});
}

ResultsHeader results_header(const LoadedStudy& study, std::int64_t trials,
                             const std::optional<Shard>& shard) {
  const StudySpec& spec = study.spec;
  const Shard whole_or_part = shard.value_or(Shard{});
  ResultsHeader header;
  header.study = spec.name;
  header.config = spec.resolved_config;
  header.seed = spec.seed;
  header.trials = trials;
  if (shard) header.shard = {shard->index, shard->count};
  for (const auto& c : spec.controllers) header.controllers.push_back(c.name);
  header.params = recorded_parameters(spec.uncertainty);
  for (const RequirementSpec& r : spec.run.requirements) {
    header.requirements.push_back({r.name, r.units});
  }
  header.timeseries_trials = whole_or_part.trials_among(
      spec.timeseries < 0 ? spec.trials : std::min<std::int64_t>(spec.timeseries, spec.trials));
  header.samples = static_cast<std::int64_t>(log_samples(spec.run));
  header.model_name = study.model.name;
  header.base_points = study.model.base_points;
  header.top_points = study.model.top_points;
  header.stroke_min = study.model.stroke_min;
  header.stroke_max = study.model.stroke_max;
  return header;
}

TrialRecord trial_record(const StudySpec& spec, const TrialOutcome& outcome) {
  TrialRecord record;
  record.id = outcome.id;
  record.seed = outcome.seed;
  record.params = outcome.params;
  record.disturbance = trial_conditions(spec, outcome.params).disturbance;
  record.keep_timeseries = outcome.keep_timeseries;
  for (std::size_t c = 0; c < outcome.runs.size(); ++c) {
    const ControllerRun& run = outcome.runs[c];
    record.runs.push_back({&run.result, run.bounds, run.crosscheck});
  }
  return record;
}

StudyReport run_study(const LoadedStudy& study, const StudyOptions& options) {
  const StudySpec& spec = study.spec;
  if (options.trial && (*options.trial < 0 || *options.trial >= spec.trials)) {
    throw InputError("trial " + std::to_string(*options.trial) + " is not one of the study's " +
                     std::to_string(spec.trials) + " trials (0 .. " +
                     std::to_string(spec.trials - 1) + ")");
  }
  StudyObserver nobody;
  StudyObserver& observer = options.observer ? *options.observer : nobody;
  // A single trial makes a file of one planned trial, complete once it is in; a shard one of
  // its trials.
  const Shard shard = options.shard.value_or(Shard{});
  const std::int64_t planned = options.trial ? 1 : shard.trials_among(spec.trials);
  if (planned == 0) {
    throw InputError("shard " + shard.text() + " holds no trial of the study's " +
                     std::to_string(spec.trials) + " (trial ids " +
                     std::to_string(shard.index - 1) + ", " +
                     std::to_string(shard.index - 1 + shard.count) + ", ... from 0 to " +
                     std::to_string(spec.trials - 1) +
                     "): split a study into at most as many shards as it has trials");
  }
  // Runs are counted in 64 bits.
  const auto controller_count =
      static_cast<std::int64_t>(std::max<std::size_t>(spec.controllers.size(), 1));
  if (spec.trials > std::numeric_limits<std::int64_t>::max() / controller_count) {
    throw InputError(spec.source + ": key 'trials': " + std::to_string(spec.trials) +
                     " trials of " + std::to_string(spec.controllers.size()) +
                     " controller(s) are more runs than 64-bit counts hold (trials times "
                     "controllers must be below 2^63)");
  }
  const ResultsHeader header = results_header(study, planned, options.shard);
  // Before the file: its preparation (Property 1 over the visited poses) takes a moment, and a
  // file that exists is one whose trials are under way.
  check_study_output(spec, options.out);
  const StudyContext context = study_context(study);
  if (options.resume && std::filesystem::exists(options.out)) {
    check_resume_shard(options.out, options.shard, options.spelling);
  }
  ResultsFile file = options.resume ? ResultsFile::resume(options.out, header, options.spelling)
                                    : ResultsFile::create(options.out, header, options.overwrite,
                                                          options.spelling);
  if (!file.repair().empty()) observer.repaired(file.repair());

  const auto present = file.trial_ids();
  const std::set<std::int64_t> done(present.begin(), present.end());
  StudyReport report;
  report.trials_total = header.trials;
  report.trials_in_file = static_cast<std::int64_t>(done.size());

  // The work: every (trial, controller) run; a trial is written once all its runs are done, in
  // trial order.
  const auto controllers = static_cast<std::int64_t>(spec.controllers.size());
  const std::int64_t runs_to_do = (header.trials - report.trials_in_file) * controllers;
  const std::int64_t wanted = worker_threads(
      spec, options.threads, static_cast<int>(std::thread::hardware_concurrency()));
  RunExecutor executor = options.executor.value_or(RunExecutor{
      0, [&](int, const TrialOutcome& trial, std::size_t c, const std::atomic<bool>* abandon) {
        return run_controller(study, context, trial, c, abandon);
      }});
  executor.slots = static_cast<int>(std::max<std::int64_t>(
      1, std::min<std::int64_t>(options.executor ? options.executor->slots : wanted, runs_to_do)));
  // The trials to run: those not in the file yet (only options.trial, if given).
  auto to_run = [&](std::int64_t id) {
    return !done.count(id) && (!options.trial || id == *options.trial) && shard.holds(id);
  };
  RunScheduler scheduler(spec, to_run, std::move(executor),
                         StopFlags{options.stop, options.stop_wait, options.abort}, observer,
                         report.trials_in_file * controllers, header.trials * controllers);
  scheduler.start();
  // The writer: each trial in id order as soon as all its runs are done.
  while (std::optional<TrialOutcome> outcome = scheduler.next_trial()) {
    try {
      file.append(trial_record(spec, *outcome));
    } catch (const std::exception& err) {
      scheduler.fail(err.what());
      break;
    }
    ++report.trials_in_file;
    ++report.trials_run;
    observer.trial_written(*outcome, report.trials_in_file, report.trials_total);
  }
  scheduler.finish();
  report.interrupted = report.trials_in_file < report.trials_total;
  file.close();
  return report;
}

}  // namespace stewartlab
