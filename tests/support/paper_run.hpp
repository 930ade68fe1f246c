#pragma once
// One controller of studies/paper.toml (its start, reference, sensing and friction) run on a
// plant the test builds from the study's model, for a given duration: the set-up of the tests
// that check a plant against another on the paper's runs.
#include <string>

#include "stewartlab/io/study_file.hpp"
#include "stewartlab/laws/law_registry.hpp"
#include "stewartlab/sim/trial.hpp"

namespace stewartlab::testing {

// studies/paper.toml with only `controller` kept.
inline LoadedStudy paper_study(const std::string& controller) {
  StudyOverrides o;
  o.controllers = {controller};
  return load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", o);
}

// The study's controller on `plant` for `duration`, every control period logged, with the same
// sensor noise whatever the plant.
inline TrialResult run_paper_controller(const LoadedStudy& study, Plant& plant, double duration) {
  TrialSpec run = study.spec.trial;
  run.duration = run.metrics.duration = duration;
  run.log_every = 1;
  Sensor sensor(study.spec.noise, 7);
  auto controller = study.spec.controllers[0].setup->make(study.model);
  return run_trial(study.model, plant, sensor, *controller, *study.spec.trajectory, run);
}

}  // namespace stewartlab::testing
