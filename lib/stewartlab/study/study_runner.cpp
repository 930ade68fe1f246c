#include "stewartlab/study/study_runner.hpp"

#include <algorithm>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "stewartlab/io/results_file.hpp"
#include "stewartlab/nominal/inertia_bounds.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/study/trial_sampler.hpp"

namespace stewartlab {

StudyContext study_context(const PlatformModel& model) {
  const InertiaBounds b = inertia_bounds(model, WorkspaceBox{}, 20000, 1);
  return {b.m_low, b.m_high};
}

namespace {

std::unique_ptr<Plant> make_plant(const PlatformModel& model, const StudySpec& spec,
                                  const PlantConditions& conditions) {
  if (spec.plant == PlantKind::plate) return std::make_unique<PlatePlant>(model, conditions);
  return std::make_unique<SimbodyPlant>(model, conditions, spec.integrator);
}

}  // namespace

TrialOutcome run_study_trial(const LoadedStudy& study, const StudyContext& context,
                             std::int64_t id) {
  const StudySpec& spec = study.spec;
  TrialOutcome out;
  out.id = id;
  out.seed = trial_seed(spec.seed, id);
  out.params = sample_trial(spec.uncertainty, out.seed);
  out.keep_timeseries = spec.timeseries < 0 || id < spec.timeseries;
  const PlantConditions conditions = trial_conditions(spec, out.params);
  const VelocityNoiseSpec noise = trial_noise(spec, out.params);
  TrialSpec trial = spec.trial;
  trial.log_every = out.keep_timeseries ? spec.trial.log_every : 0;
  if (conditions.disturbance.magnitude.any() && conditions.disturbance.end > conditions.disturbance.start) {
    trial.metrics.disturbance_start = conditions.disturbance.start;
  }
  for (const ControllerSpec& c : spec.controllers) {
    auto plant = make_plant(study.model, spec, conditions);
    Sensor sensor(noise, out.seed);  // the same noise for every controller
    auto controller = make_controller(study.model, c);
    out.runs.push_back(run_trial(study.model, *plant, sensor, *controller, *spec.trajectory, trial));
    out.bounds.push_back(
        theory_bounds(c.params, context.m_low, context.m_high, out.runs.back().metrics.s_initial));
  }
  return out;
}

StudyReport run_study(const LoadedStudy& study, const StudyOptions& options) {
  const StudySpec& spec = study.spec;
  ResultsHeader header;
  header.study = spec.name;
  header.config = spec.resolved_config;
  header.seed = spec.seed;
  header.trials = spec.trials;
  for (const auto& c : spec.controllers) header.controllers.push_back(c.name);
  ResultsFile file = options.resume ? ResultsFile::resume(options.out, header)
                                    : ResultsFile::create(options.out, header, options.overwrite);

  const auto present = file.trial_ids();
  const std::set<std::int64_t> done(present.begin(), present.end());
  std::vector<std::int64_t> todo;
  for (std::int64_t id = 0; id < spec.trials; ++id) {
    if (!done.count(id)) todo.push_back(id);
  }
  StudyReport report;
  report.trials_total = spec.trials;
  report.trials_in_file = static_cast<int>(done.size());

  const StudyContext context = study_context(study.model);
  const int threads = std::max(1, std::min<int>(
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency()),
      static_cast<int>(todo.size())));

  // Workers take trials in order; the writer (this thread) writes them in order.
  std::mutex mutex;
  std::condition_variable finished;
  std::map<std::size_t, TrialOutcome> ready;  // by position in todo
  std::size_t next_to_start = 0;
  std::string failure;
  auto stopping = [&] { return options.stop && options.stop->load(); };
  auto worker = [&] {
    while (true) {
      std::size_t index;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next_to_start >= todo.size() || stopping() || !failure.empty()) return;
        index = next_to_start++;
      }
      TrialOutcome outcome;
      try {
        outcome = run_study_trial(study, context, todo[index]);
      } catch (const std::exception& err) {
        std::lock_guard<std::mutex> lock(mutex);
        failure = "trial " + std::to_string(todo[index]) + ": " + err.what();
        finished.notify_all();
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ready.emplace(index, std::move(outcome));
      finished.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) pool.emplace_back(worker);

  std::size_t next_to_write = 0;
  std::string write_failure;
  while (next_to_write < todo.size()) {
    TrialOutcome outcome;
    {
      std::unique_lock<std::mutex> lock(mutex);
      finished.wait(lock, [&] {
        return ready.count(next_to_write) || !failure.empty() ||
               (stopping() && next_to_write >= next_to_start);
      });
      if (!ready.count(next_to_write)) break;  // stopped or failed, nothing more in order
      outcome = std::move(ready.at(next_to_write));
      ready.erase(next_to_write);
    }
    TrialRecord record;
    record.id = outcome.id;
    record.seed = outcome.seed;
    record.params = outcome.params;
    record.keep_timeseries = outcome.keep_timeseries;
    for (std::size_t c = 0; c < outcome.runs.size(); ++c) {
      record.runs.push_back({&outcome.runs[c], outcome.bounds[c]});
    }
    try {
      file.append(record);
    } catch (const std::exception& err) {
      write_failure = err.what();
      std::lock_guard<std::mutex> lock(mutex);
      failure = write_failure;
      break;
    }
    ++next_to_write;
    ++report.trials_in_file;
    if (options.on_trial) options.on_trial(outcome, report.trials_in_file, report.trials_total);
    // Signals are in the file now; keep only the metrics in memory.
    for (auto& run : outcome.runs) run.log = SignalLog{};
    report.outcomes.push_back(std::move(outcome));
  }
  for (auto& t : pool) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
  report.interrupted = report.trials_in_file < report.trials_total;
  if (!report.interrupted) file.set_complete(true);
  return report;
}

}  // namespace stewartlab
