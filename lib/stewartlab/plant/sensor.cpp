#include "stewartlab/plant/sensor.hpp"

#include <cmath>

namespace stewartlab {

Sensor::Sensor(const VelocityNoiseSpec& spec, std::uint64_t seed)
    : std_dev_((spec.power / spec.sample_time).cwiseSqrt()),
      sample_time_(spec.sample_time),
      rate_bias_(spec.rate_bias),
      pose_std_dev_(spec.pose_noise_std),
      rng_(seed),
      pose_rng_(seed ^ 0x9A5E0015Eull) {}

const Vec6& Sensor::noise_at(double t) {
  // The small offset keeps a time on an interval boundary (t = k Ts in floating point) in
  // interval k rather than k - 1.
  const auto interval = static_cast<std::int64_t>(std::floor(t / sample_time_ + 1e-9));
  while (interval_ < interval) {
    for (int k = 0; k < 6; ++k) sample_[k] = std_dev_[k] * normal_(rng_);
    if (pose_std_dev_.any()) {
      for (int k = 0; k < 6; ++k) pose_sample_[k] = pose_std_dev_[k] * pose_normal_(pose_rng_);
    }
    ++interval_;
  }
  return sample_;
}

Measurement Sensor::measure(const PlantState& state) {
  const Vec6& rate_noise = noise_at(state.t);
  return {state.t, state.q + pose_sample_, state.q_dot + rate_noise + rate_bias_};
}

}  // namespace stewartlab
