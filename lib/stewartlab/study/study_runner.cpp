#include "stewartlab/study/study_runner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "stewartlab/error.hpp"
#include "stewartlab/io/output_path.hpp"
#include "stewartlab/io/results_file.hpp"
#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/study/crosscheck.hpp"
#include "stewartlab/study/thread_start.hpp"
#include "stewartlab/study/trial_sampler.hpp"
#include "stewartlab/study/visited_inertia.hpp"

namespace stewartlab {

namespace {

StudyContext plant_context(const PlatformModel& model, const StudySpec& spec) {
  StudyContext c;
  const PoseRange visited = visited_poses(spec);
  c.nominal = nominal_inertia_bounds(model, visited);
  // The task-space plant's M is the closed chain's (checked to 1e-9), so both take its bounds.
  c.full = spec.plant != PlantKind::plate ? full_inertia_bounds(model, spec, visited) : c.nominal;
  c.m_low = c.full.m_low;
  c.m_high = c.full.m_high;
  return c;
}

}  // namespace

StudyContext study_context(const LoadedStudy& study) {
  StudyContext c = plant_context(study.model, study.spec);
  for (const ControllerSpec& controller : study.spec.controllers) {
    const StudySpec* setting = controller.setting.get();
    if (setting && !c.settings.count(setting)) {
      c.settings[setting] =
          std::make_shared<const StudyContext>(plant_context(study.model, *setting));
    }
  }
  return c;
}

const StudyContext& controller_context(const StudyContext& context, const StudySpec& spec,
                                       std::size_t c) {
  const StudySpec* setting = spec.controllers[c].setting.get();
  return setting ? *context.settings.at(setting) : context;
}

namespace {

std::unique_ptr<Plant> make_plant(const PlatformModel& model, const StudySpec& spec, PlantKind kind,
                                  const PlantConditions& conditions) {
  if (kind == PlantKind::plate) return std::make_unique<PlatePlant>(model, conditions);
  if (kind == PlantKind::task_space) return std::make_unique<TaskSpacePlant>(model, conditions);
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
                                                    const TrialOutcome& trial, std::size_t c,
                                                    const std::atomic<bool>* abandon) {
  // A variant of swept plant or sensor keys runs on its own plant and sensor: its setting, whose
  // draws are the trial's (same point of the design) around its own nominal values.
  const StudySpec& spec = study.spec.controllers[c].setting ? *study.spec.controllers[c].setting
                                                            : study.spec;
  const TrialParams params = &spec == &study.spec
                                 ? trial.params
                                 : sample_trial(spec.uncertainty, study.spec.seed, trial.id,
                                                study.spec.trials);
  const PlantConditions conditions = trial_conditions(spec, params);
  TrialSpec run = spec.trial;
  run.log_every = trial.keep_timeseries ? spec.trial.log_every : 0;
  run.start_pose = trial_start_pose(spec, params);
  run.actuators = trial_actuators(spec, params);
  const LawVariation variation = trial_law_variation(spec, params);
  const ForcePulse& pulse = conditions.disturbance;
  if (pulse.magnitude.any() && pulse.end > pulse.start) run.metrics.disturbance_start = pulse.start;
  run.pulse_end = pulse.end;
  const LawSetup& law = *study.spec.controllers[c].setup;
  // A fresh plant, sensor (the same noise for every controller) and controller per run.
  auto run_on = [&](PlantKind kind, const TrialSpec& how) {
    auto plant = make_plant(study.model, spec, kind, conditions);
    Sensor sensor(trial_noise(spec, params), trial.seed);
    auto controller = law.make_varied(study.model, variation);
    return run_trial(study.model, *plant, sensor, *controller, *spec.trajectory, how, abandon);
  };
  TrialResult result = run_on(spec.plant, run);
  if (crosscheck_run(spec.crosscheck, spec.plant == PlantKind::task_space, trial.id, c,
                     study.spec.controllers.size())) {
    // Both again, logged at every control period (the kept signals may be sparser): the fast
    // run costs a few percent of the Simbody one, and the result keeps its own log rate.
    TrialSpec every_period = run;
    every_period.log_every = 1;
    const CrosscheckError error = compare_runs(run_on(PlantKind::task_space, every_period).log,
                                               run_on(PlantKind::simbody, every_period).log);
    result.crosscheck_pose_error = error.pose;
    result.crosscheck_force_error = error.force;
  }
  const StudyContext& plant = controller_context(context, study.spec, c);
  const TheoryBounds bounds = law.bounds(plant.m_low, plant.m_high, result.metrics.s_initial);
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

void check_study_output(const StudySpec& spec, const std::string& out) {
  const std::string path = resolve_output_path(out);
  validate_output_path(path);
  validate_not_an_input(path, {spec.source, spec.model_path});
}

namespace {

// A trial between its preparation and its writing: how many of its runs were started and done.
struct Slot {
  TrialOutcome outcome;
  std::size_t started = 0;
  std::size_t done = 0;
};

// Prepared trials ahead of the writer, per worker thread: enough to keep every thread busy while
// the writer waits for a slow trial, few enough that memory does not grow with planned trials.
constexpr std::size_t kTrialsAheadPerThread = 4;
constexpr auto kPollPeriod = std::chrono::milliseconds(100);  // for stop and abort flags

}  // namespace

TrialRecord trial_record(const StudySpec& spec, const TrialOutcome& outcome) {
  TrialRecord record;
  record.id = outcome.id;
  record.seed = outcome.seed;
  record.params = outcome.params;
  record.disturbance = trial_conditions(spec, outcome.params).disturbance;
  record.keep_timeseries = outcome.keep_timeseries;
  for (std::size_t c = 0; c < outcome.runs.size(); ++c) {
    record.runs.push_back({&outcome.runs[c], outcome.bounds[c]});
  }
  return record;
}

ResultsHeader study_results_header(const LoadedStudy& study) {
  const StudySpec& spec = study.spec;
  ResultsHeader header;
  header.study = spec.name;
  header.config = spec.resolved_config;
  header.seed = spec.seed;
  for (const auto& c : spec.controllers) header.controllers.push_back(c.name);
  header.params = recorded_parameters(spec.uncertainty);
  for (const RequirementSpec& r : spec.trial.requirements) {
    header.requirements.push_back({r.name, r.units});
  }
  header.samples = static_cast<std::int64_t>(log_samples(spec.trial));
  header.model_name = study.model.name;
  header.base_points = study.model.base_points;
  header.top_points = study.model.top_points;
  header.stroke_min = study.model.stroke_min;
  header.stroke_max = study.model.stroke_max;
  return header;
}

StudyReport run_study(const LoadedStudy& study, const StudyOptions& options) {
  const StudySpec& spec = study.spec;
  ResultsHeader header = study_results_header(study);
  if (options.trial && (*options.trial < 0 || *options.trial >= spec.trials)) {
    throw InputError("trial " + std::to_string(*options.trial) + " is not one of the study's " +
                     std::to_string(spec.trials) + " trials (0 .. " +
                     std::to_string(spec.trials - 1) + ")");
  }
  // A single trial makes a file of one planned trial, complete once it is in; a shard one of
  // its trials.
  const Shard shard = options.shard.value_or(Shard{});
  header.trials = options.trial ? 1 : shard.trials_among(spec.trials);
  if (header.trials == 0) {
    throw InputError("shard " + shard.text() + " holds no trial of the study's " +
                     std::to_string(spec.trials) + " (trial ids " +
                     std::to_string(shard.index - 1) + ", " +
                     std::to_string(shard.index - 1 + shard.count) + ", ... from 0 to " +
                     std::to_string(spec.trials - 1) +
                     "): split a study into at most as many shards as it has trials");
  }
  if (options.shard) header.shard = {shard.index, shard.count};
  // Runs are counted in 64 bits.
  const auto controller_count =
      static_cast<std::int64_t>(std::max<std::size_t>(spec.controllers.size(), 1));
  if (spec.trials > std::numeric_limits<std::int64_t>::max() / controller_count) {
    throw InputError(spec.source + ": key 'trials': " + std::to_string(spec.trials) +
                     " trials of " + std::to_string(spec.controllers.size()) +
                     " controller(s) are more runs than 64-bit counts hold (trials times "
                     "controllers must be below 2^63)");
  }
  header.timeseries_trials = shard.trials_among(
      spec.timeseries < 0 ? spec.trials : std::min<std::int64_t>(spec.timeseries, spec.trials));
  // Before the file: its preparation (Property 1 over the visited poses) takes a moment, and a
  // file that exists is one whose trials are under way.
  check_study_output(spec, options.out);
  const StudyContext context = study_context(study);
  if (options.resume && std::filesystem::exists(options.out)) {
    check_resume_shard(options.out, options.shard);
  }
  ResultsFile file = options.resume ? ResultsFile::resume(options.out, header)
                                    : ResultsFile::create(options.out, header, options.overwrite);
  if (!file.repair().empty() && options.on_repair) options.on_repair(file.repair());

  const auto present = file.trial_ids();
  const std::set<std::int64_t> done(present.begin(), present.end());
  StudyReport report;
  report.trials_total = header.trials;
  report.trials_in_file = static_cast<std::int64_t>(done.size());

  // The work: every (trial, controller) run; a trial is written once all its runs are done, in
  // trial order. Trials are prepared as the workers reach them, a bounded window ahead.
  const std::size_t controllers = spec.controllers.size();
  const std::int64_t runs_to_do =
      (header.trials - report.trials_in_file) * static_cast<std::int64_t>(controllers);
  const std::int64_t runs_total = header.trials * static_cast<std::int64_t>(controllers);
  std::int64_t runs_done = report.trials_in_file * static_cast<std::int64_t>(controllers);
  const std::int64_t wanted =
      options.threads > 0 ? options.threads : std::thread::hardware_concurrency();
  const int threads = static_cast<int>(std::max<std::int64_t>(
      1, std::min<std::int64_t>(options.executor ? options.executor->slots : wanted, runs_to_do)));
  const std::size_t window_limit = kTrialsAheadPerThread * static_cast<std::size_t>(threads);

  std::mutex mutex;
  std::condition_variable finished, space;
  std::deque<Slot> window;  // in id order; deque keeps references to elements valid
  std::int64_t next_id = 0;
  // The trials to run: those not in the file yet (only options.trial, if given).
  auto skip_done = [&] {
    while (next_id < spec.trials &&
           (done.count(next_id) || (options.trial && next_id != *options.trial) ||
            !shard.holds(next_id))) {
      ++next_id;
    }
  };
  skip_done();
  std::string failure;
  std::atomic<bool> abandon{false};  // running trials are given up
  bool quit = false;                 // the writer has finished: workers start nothing more
  auto stopping = [&] { return options.stop && options.stop->load(); };
  std::atomic<int> next_slot{0};
  auto worker = [&] {
    const int executor_slot = next_slot++;  // the executor slot this thread drives
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      if (quit || !failure.empty() || abandon) return;
      Slot* slot = nullptr;
      if (!window.empty() && window.back().started < controllers) {
        slot = &window.back();  // a stop lets the started trials finish, so that none is lost
      } else if (stopping() || next_id >= spec.trials) {
        return;
      } else if (window.size() >= window_limit) {
        space.wait_for(lock, kPollPeriod);
        continue;
      } else {
        slot = &window.emplace_back(Slot{prepare_trial(spec, next_id)});
        ++next_id;
        skip_done();
      }
      const std::size_t c = slot->started++;
      TrialOutcome& trial = slot->outcome;
      lock.unlock();
      try {
        auto [result, bounds] = options.executor
                                    ? options.executor->run(executor_slot, trial, c, &abandon)
                                    : run_controller(study, context, trial, c, &abandon);
        lock.lock();
        trial.runs[c] = std::move(result);
        trial.bounds[c] = bounds;
        ++slot->done;
        ++runs_done;
        if (options.on_run && !abandon) options.on_run(trial.runs[c], runs_done, runs_total);
      } catch (const std::exception& err) {
        lock.lock();
        failure = "trial " + std::to_string(trial.id) + ", controller " + spec.controllers[c].name +
                  ": " + err.what();
      }
      finished.notify_all();
    }
  };
  StartedThreads pool = start_threads(threads, worker);
  if (pool.threads.empty()) {
    throw std::runtime_error("no worker thread could be started: " + pool.refusal);
  }
  if (!pool.refusal.empty() && options.on_thread_shortage) {
    options.on_thread_shortage(static_cast<int>(pool.threads.size()), threads, pool.refusal);
  }

  bool stop_seen = false;
  std::chrono::steady_clock::time_point stop_deadline;
  while (true) {
    std::unique_lock<std::mutex> lock(mutex);
    // Wait for the oldest trial to be complete, for the end of the work, or for a reason to
    // give up: a failure, an abort, or a stop that waited long enough.
    while (true) {
      if (!failure.empty()) break;
      if (options.abort && options.abort->load()) {
        abandon = true;
        break;
      }
      if (!window.empty() && window.front().done == controllers) break;
      if (window.empty() && (stopping() || next_id >= spec.trials)) break;
      if (stopping() && !stop_seen) {
        stop_seen = true;
        stop_deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options.stop_wait));
        if (options.on_stop) {
          std::vector<std::int64_t> running;
          for (const Slot& s : window) running.push_back(s.outcome.id);
          options.on_stop(running);
        }
      }
      if (stop_seen && std::chrono::steady_clock::now() >= stop_deadline) {
        abandon = true;
        break;
      }
      finished.wait_for(lock, kPollPeriod);
    }
    if (abandon || !failure.empty() || window.empty() || window.front().done != controllers) {
      break;
    }
    TrialOutcome outcome = std::move(window.front().outcome);
    window.pop_front();
    space.notify_all();
    lock.unlock();
    const TrialRecord record = trial_record(spec, outcome);
    try {
      file.append(record);
    } catch (const std::exception& err) {
      std::lock_guard<std::mutex> guard(mutex);
      failure = err.what();
      abandon = true;  // the file cannot take more: the running trials are lost anyway
      break;
    }
    ++report.trials_in_file;
    ++report.trials_run;
    if (options.on_trial) options.on_trial(outcome, report.trials_in_file, report.trials_total);
  }
  {
    // Workers start nothing once the writer has finished, and give up what they run (nothing,
    // unless the writer gave up: an abort, a stop that waited long enough, a failure).
    std::lock_guard<std::mutex> lock(mutex);
    quit = true;
    abandon = true;
  }
  space.notify_all();
  for (auto& t : pool.threads) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
  report.interrupted = report.trials_in_file < report.trials_total;
  file.close();
  return report;
}

}  // namespace stewartlab
