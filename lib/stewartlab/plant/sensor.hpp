#pragma once
// Sensing, as in the paper: the pose is measured exactly, the task rates with band-limited white
// noise; optionally a constant bias on the rates and white noise on the pose (off by default).
// Simulink's band-limited white noise block with noise power P and sample time Ts gives Gaussian
// samples of variance P / Ts, each held for Ts. The generator is seeded and owned by the sensor
// (one per run), never global, so a run's noise depends on its seed alone.
#include <cstdint>
#include <random>

#include "stewartlab/plant/plant.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// What a controller sees.
struct Measurement {
  double t = 0.0;             // s
  Vec6 q = Vec6::Zero();      // q': measured pose (exact unless pose_noise_std is set)
  Vec6 q_dot = Vec6::Zero();  // q_dot': measured task rates (with noise)
};

struct VelocityNoiseSpec {
  Vec6 power = Vec6::Zero();  // P per task axis: (m/s)^2 s for X, Y, Z; (rad/s)^2 s for angles
  double sample_time = 1e-3;  // s, Ts: each sample is held this long
  Vec6 rate_bias = Vec6::Zero();       // added to the rates: m/s for X, Y, Z; rad/s for angles
  Vec6 pose_noise_std = Vec6::Zero();  // Gaussian pose error per axis (m; rad), held for Ts
};

class Sensor {
 public:
  Sensor(const VelocityNoiseSpec& spec, std::uint64_t seed);

  // The measurement of `state`; the noise sample is the one for the interval holding state.t
  // (times must not go backwards).
  Measurement measure(const PlantState& state);

  // The noise added to the rates at time t (draws new samples as t enters new intervals).
  const Vec6& noise_at(double t);

 private:
  Vec6 std_dev_;  // sqrt(P / Ts) per axis
  double sample_time_;
  Vec6 rate_bias_;
  Vec6 pose_std_dev_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  // The pose noise's own stream (generator and distribution: a normal distribution caches
  // values), so that turning it on leaves the rate noise as it was.
  std::mt19937_64 pose_rng_;
  std::normal_distribution<double> pose_normal_{0.0, 1.0};
  std::int64_t interval_ = -1;  // index of the held sample
  Vec6 sample_ = Vec6::Zero();
  Vec6 pose_sample_ = Vec6::Zero();
};

}  // namespace stewartlab
