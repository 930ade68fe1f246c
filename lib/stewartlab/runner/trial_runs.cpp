#include "stewartlab/runner/trial_runs.hpp"

#include <memory>

#include "stewartlab/plant/plate_plant.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/plant/task_space_plant.hpp"
#include "stewartlab/study/crosscheck.hpp"
#include "stewartlab/study/trial_sampler.hpp"

namespace stewartlab {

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
  return out;
}

ControllerRun run_controller(const LoadedStudy& study, const StudyContext& context,
                             const TrialOutcome& trial, std::size_t c,
                             const std::atomic<bool>* abandon,
                             const TaskSpacePlantMaker* task_space) {
  // A variant of swept plant or sensor keys runs on its own plant and sensor: its setting, whose
  // draws are the trial's (same point of the design) around its own nominal values.
  const StudySpec& spec = study.spec.controllers[c].setting ? *study.spec.controllers[c].setting
                                                            : study.spec;
  const TrialParams params = &spec == &study.spec
                                 ? trial.params
                                 : sample_trial(spec.uncertainty, study.spec.seed, trial.id,
                                                study.spec.trials);
  const PlantConditions conditions = trial_conditions(spec, params);
  RunSpec run = spec.run;
  run.log_every = trial.keep_timeseries ? spec.run.log_every : 0;
  run.start_pose = trial_start_pose(spec, params);
  run.actuators = trial_actuators(spec, params);
  const LawVariation variation = trial_law_variation(spec, params);
  const ForcePulse& pulse = conditions.disturbance;
  if (pulse.magnitude.any() && pulse.end > pulse.start) run.metrics.disturbance_start = pulse.start;
  run.pulse_end = pulse.end;
  const LawSetup& law = *study.spec.controllers[c].setup;
  // A fresh plant, sensor (the same noise for every controller) and controller per run.
  auto run_on = [&](PlantKind kind, const RunSpec& how) {
    auto plant = kind == PlantKind::task_space && task_space
                     ? (*task_space)(study.model, conditions)
                     : make_plant(study.model, spec, kind, conditions);
    Sensor sensor(trial_noise(spec, params), trial.seed);
    auto controller = law.make_varied(study.model, variation);
    return run_closed_loop(study.model, *plant, sensor, *controller, *spec.trajectory, how,
                           abandon);
  };
  ControllerRun out;
  out.result = run_on(spec.plant, run);
  if (crosscheck_run(spec.crosscheck, spec.plant == PlantKind::task_space, trial.id, c,
                     study.spec.controllers.size())) {
    // Both again, logged at every control period (the kept signals may be sparser): the fast
    // run costs a few percent of the Simbody one, and the result keeps its own log rate.
    RunSpec every_period = run;
    every_period.log_every = 1;
    out.crosscheck = compare_runs(run_on(PlantKind::task_space, every_period).log,
                                  run_on(PlantKind::simbody, every_period).log);
  }
  const StudyContext& plant = controller_context(context, study.spec, c);
  out.bounds = law.bounds(plant.m_low, plant.m_high, out.result.metrics.s_initial);
  return out;
}

TrialOutcome run_study_trial(const LoadedStudy& study, const StudyContext& context,
                             std::int64_t id) {
  TrialOutcome out = prepare_trial(study.spec, id);
  for (std::size_t c = 0; c < out.runs.size(); ++c) {
    out.runs[c] = run_controller(study, context, out, c);
  }
  return out;
}

}  // namespace stewartlab
