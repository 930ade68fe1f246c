#include "stewartlab/study/study_runner.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "stewartlab/error.hpp"
#include "stewartlab/io/results_file.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/study/trial_sampler.hpp"
#include "stewartlab/study/visited_inertia.hpp"

namespace stewartlab {

StudyContext study_context(const LoadedStudy& study) {
  StudyContext c;
  const PoseRange visited = visited_poses(study.spec);
  c.nominal = nominal_inertia_bounds(study.model, visited);
  // The task-space plant's M is the closed chain's (checked to 1e-9), so both take its bounds.
  c.full = study.spec.plant != PlantKind::plate
               ? full_inertia_bounds(study.model, study.spec, visited)
               : c.nominal;
  c.m_low = c.full.m_low;
  c.m_high = c.full.m_high;
  return c;
}

namespace {

std::unique_ptr<Plant> make_plant(const PlatformModel& model, const StudySpec& spec,
                                  const PlantConditions& conditions) {
  if (spec.plant == PlantKind::plate) return std::make_unique<PlatePlant>(model, conditions);
  if (spec.plant == PlantKind::task_space) {
    return std::make_unique<TaskSpacePlant>(model, conditions);
  }
  return std::make_unique<SimbodyPlant>(model, conditions, spec.integrator);
}

}  // namespace

TrialOutcome prepare_trial(const StudySpec& spec, std::int64_t id) {
  TrialOutcome out;
  out.id = id;
  out.seed = trial_seed(spec.seed, id);
  out.params = sample_trial(spec.uncertainty, spec.seed, id, spec.trials);
  out.keep_timeseries = spec.timeseries < 0 || id < spec.timeseries;
  out.runs.resize(spec.controllers.size());
  out.bounds.resize(spec.controllers.size());
  return out;
}

std::pair<TrialResult, TheoryBounds> run_controller(const LoadedStudy& study,
                                                    const StudyContext& context,
                                                    const TrialOutcome& trial, std::size_t c) {
  const StudySpec& spec = study.spec;
  const PlantConditions conditions = trial_conditions(spec, trial.params);
  TrialSpec run = spec.trial;
  run.log_every = trial.keep_timeseries ? spec.trial.log_every : 0;
  run.start_pose = trial_start_pose(spec, trial.params);
  const ForcePulse& pulse = conditions.disturbance;
  if (pulse.magnitude.any() && pulse.end > pulse.start) run.metrics.disturbance_start = pulse.start;
  auto plant = make_plant(study.model, spec, conditions);
  Sensor sensor(trial_noise(spec, trial.params), trial.seed);  // the same for every controller
  const LawSetup& law = *spec.controllers[c].setup;
  auto controller = law.make(study.model);
  TrialResult result = run_trial(study.model, *plant, sensor, *controller, *spec.trajectory, run);
  const TheoryBounds bounds = law.bounds(context.m_low, context.m_high, result.metrics.s_initial);
  return {std::move(result), bounds};
}

TrialOutcome run_study_trial(const LoadedStudy& study, const StudyContext& context,
                             std::int64_t id) {
  TrialOutcome out = prepare_trial(study.spec, id);
  for (std::size_t c = 0; c < out.runs.size(); ++c) {
    std::tie(out.runs[c], out.bounds[c]) = run_controller(study, context, out, c);
  }
  return out;
}

StudyReport run_study(const LoadedStudy& study, const StudyOptions& options) {
  const StudySpec& spec = study.spec;
  ResultsHeader header;
  header.study = spec.name;
  header.config = spec.resolved_config;
  header.seed = spec.seed;
  if (options.trial && (*options.trial < 0 || *options.trial >= spec.trials)) {
    throw InputError("trial " + std::to_string(*options.trial) + " is not one of the study's " +
                     std::to_string(spec.trials) + " trials (0 .. " +
                     std::to_string(spec.trials - 1) + ")");
  }
  // A single trial makes a file of one planned trial, complete once it is in.
  header.trials = options.trial ? 1 : spec.trials;
  for (const auto& c : spec.controllers) header.controllers.push_back(c.name);
  header.params = recorded_parameters(spec.uncertainty);
  header.timeseries_trials =
      spec.timeseries < 0 ? spec.trials : std::min<std::int64_t>(spec.timeseries, spec.trials);
  header.samples = static_cast<std::int64_t>(log_samples(spec.trial));
  header.model_name = study.model.name;
  header.base_points = study.model.base_points;
  header.top_points = study.model.top_points;
  header.stroke_min = study.model.stroke_min;
  header.stroke_max = study.model.stroke_max;
  ResultsFile file = options.resume ? ResultsFile::resume(options.out, header)
                                    : ResultsFile::create(options.out, header, options.overwrite);

  const auto present = file.trial_ids();
  const std::set<std::int64_t> done(present.begin(), present.end());
  std::vector<std::int64_t> todo;
  for (std::int64_t id = 0; id < spec.trials; ++id) {
    if (!done.count(id) && (!options.trial || id == *options.trial)) todo.push_back(id);
  }
  StudyReport report;
  report.trials_total = static_cast<int>(header.trials);
  report.trials_in_file = static_cast<int>(done.size());

  const StudyContext context = study_context(study);
  // The work: every (trial, controller) run; a trial is written once all its runs are done, in
  // trial order.
  const std::size_t controllers = spec.controllers.size();
  const std::size_t runs_total = todo.size() * controllers;
  const int threads = static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(
             options.threads > 0 ? options.threads : std::thread::hardware_concurrency(),
             runs_total)));

  std::mutex mutex;
  std::condition_variable finished;
  std::vector<TrialOutcome> trials;  // by position in todo
  std::vector<std::size_t> runs_done(todo.size(), 0);
  for (std::int64_t id : todo) trials.push_back(prepare_trial(spec, id));
  std::size_t next_run = 0;
  std::string failure;
  auto stopping = [&] { return options.stop && options.stop->load(); };
  auto worker = [&] {
    while (true) {
      std::size_t run;
      {
        std::lock_guard<std::mutex> lock(mutex);
        // A stop lets the started trials finish, so that none is lost.
        const bool trial_started = next_run % controllers != 0;
        if (next_run >= runs_total || !failure.empty() || (stopping() && !trial_started)) return;
        run = next_run++;
      }
      const std::size_t index = run / controllers, c = run % controllers;
      try {
        auto [result, bounds] = run_controller(study, context, trials[index], c);
        std::lock_guard<std::mutex> lock(mutex);
        trials[index].runs[c] = std::move(result);
        trials[index].bounds[c] = bounds;
        ++runs_done[index];
      } catch (const std::exception& err) {
        std::lock_guard<std::mutex> lock(mutex);
        failure = "trial " + std::to_string(todo[index]) + ", controller " +
                  spec.controllers[c].name + ": " + err.what();
      }
      finished.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) pool.emplace_back(worker);

  for (std::size_t index = 0; index < todo.size(); ++index) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      finished.wait(lock, [&] {
        const bool started = index * controllers < next_run;
        return runs_done[index] == controllers || !failure.empty() || (stopping() && !started);
      });
      if (runs_done[index] != controllers) break;  // stopped or failed before this trial
    }
    TrialOutcome& outcome = trials[index];
    TrialRecord record;
    record.id = outcome.id;
    record.seed = outcome.seed;
    record.params = outcome.params;
    record.disturbance = trial_conditions(spec, outcome.params).disturbance;
    record.keep_timeseries = outcome.keep_timeseries;
    for (std::size_t c = 0; c < controllers; ++c) {
      record.runs.push_back({&outcome.runs[c], outcome.bounds[c]});
    }
    try {
      file.append(record);
    } catch (const std::exception& err) {
      std::lock_guard<std::mutex> lock(mutex);
      failure = err.what();
      break;
    }
    ++report.trials_in_file;
    if (options.on_trial) options.on_trial(outcome, report.trials_in_file, report.trials_total);
    // Signals are in the file now; keep only the metrics in memory.
    for (auto& run : outcome.runs) run.log = SignalLog{};
    report.outcomes.push_back(std::move(outcome));
  }
  {
    // Workers must not start new runs once the writer has given up.
    std::lock_guard<std::mutex> lock(mutex);
    if (failure.empty() && report.trials_in_file < static_cast<int>(done.size() + todo.size())) {
      next_run = runs_total;
    }
  }
  for (auto& t : pool) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
  report.interrupted = report.trials_in_file < report.trials_total;
  file.close();
  return report;
}

}  // namespace stewartlab
