#pragma once
// One controller of studies/paper.toml (its start, reference, sensing and friction) run on a
// plant the test builds from the study's model, for a given duration: the set-up of the tests
// that check a plant against another on the paper's runs, and their comparison.
#include <algorithm>
#include <cmath>
#include <string>

#include "stewartlab/laws/law_registry.hpp"
#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/sim/closed_loop.hpp"

namespace stewartlab::testing {

// studies/paper.toml with only `controller` kept.
inline LoadedStudy paper_study(const std::string& controller) {
  StudyOverrides o;
  o.controllers = {controller};
  return load_study(STEWARTLAB_SOURCE_DIR "/studies/paper.toml", o);
}

// The study's controller on `plant` for `duration`, every control period logged, with the same
// sensor noise whatever the plant.
inline RunResult run_paper_controller(const LoadedStudy& study, Plant& plant, double duration) {
  RunSpec run = study.spec.run;
  run.duration = run.metrics.duration = duration;
  run.log_every = 1;
  Sensor sensor(study.spec.noise, 7);
  auto controller = study.spec.controllers[0].setup->make(study.model);
  return run_closed_loop(study.model, plant, sensor, *controller, *study.spec.trajectory, run);
}

// |a - b| per task axis; angles modulo 2 pi (Simbody reads them in (-pi, pi]).
inline Vec6 pose_error(const Vec6& a, const Vec6& b) {
  Vec6 e = a - b;
  for (int k = 3; k < 6; ++k) e[k] = std::remainder(e[k], 2.0 * M_PI);
  return e.cwiseAbs();
}

struct PoseDeviation {
  double position = 0.0;  // m, largest |p_a - p_b|
  double angle = 0.0;     // rad, largest |theta_a - theta_b| on any axis

  // Takes in one more pair of poses.
  void include(const Vec6& a, const Vec6& b) {
    const Vec6 e = pose_error(a, b);
    position = std::max(position, e.head<3>().norm());
    angle = std::max(angle, e.tail<3>().maxCoeff());
  }
};

// The largest pose difference between two runs' logs, over the samples both have.
inline PoseDeviation largest_pose_deviation(const SignalLog& a, const SignalLog& b) {
  PoseDeviation d;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d.include(a.q[k], b.q[k]);
  return d;
}

}  // namespace stewartlab::testing
