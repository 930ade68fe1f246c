#pragma once
// The default model file, loaded once per test program, and small helpers shared by tests.
#include <random>

#include "stewartlab/parsers/model_file.hpp"
#include "stewartlab/plant/simbody_plant.hpp"

namespace stewartlab::testing {

inline const PlatformModel& default_model() {
  static const PlatformModel model =
      load_platform_model(STEWARTLAB_SOURCE_DIR "/models/mathworks-stewart.toml");
  return model;
}

// A pose near home: home + uniform(-1, 1) * half widths (m, rad).
inline Vec6 random_pose(std::mt19937_64& rng, double position = 0.3, double angle = 0.2) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec6 q = default_model().home_pose;
  for (int k = 0; k < 3; ++k) q[k] += position * u(rng);
  for (int k = 3; k < 6; ++k) q[k] += angle * u(rng);
  return q;
}

inline Vec6 random_vec6(std::mt19937_64& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec6 v;
  for (int k = 0; k < 6; ++k) v[k] = u(rng);
  return v;
}

// A tight Simbody reference: error-controlled RK-Merson at 1e-10, constraints to 1e-12 m.
inline IntegratorSpec tight_integrator() {
  IntegratorSpec spec;
  spec.kind = IntegratorKind::runge_kutta_merson;
  spec.fixed_step = 0.0;
  spec.accuracy = 1e-10;
  spec.constraint_tolerance = 1e-12;
  return spec;
}

}  // namespace stewartlab::testing
