#include "stewartlab/study/trial_sampler.hpp"

#include <random>

namespace stewartlab {

std::uint64_t trial_seed(std::uint64_t study_seed, std::int64_t id) {
  std::uint64_t z = study_seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

TrialParams sample_trial(const UncertaintySpec& u, std::uint64_t seed) {
  // The draws use their own generator, apart from the sensor's (seeded with the same trial seed
  // through a different stream), so adding a range does not change the noise.
  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  auto draw = [&](const Range& r) {
    return r.low == r.high ? r.low : std::uniform_real_distribution<double>(r.low, r.high)(rng);
  };
  TrialParams p;
  p.friction_coeff = draw(u.friction_coeff);
  p.payload_mass = draw(u.payload_mass);
  p.noise_std_scale = draw(u.noise_std_scale);
  p.leg_mass_scale = draw(u.leg_mass_scale);
  return p;
}

PlantConditions trial_conditions(const StudySpec& study, const TrialParams& params) {
  PlantConditions c = study.conditions;
  c.friction.coulomb.setConstant(params.friction_coeff);
  const double nominal_payload = study.conditions.payload.mass;
  if (params.payload_mass != nominal_payload) {
    // The payload's inertia scales with its mass (same shape, same density).
    const double ratio = nominal_payload > 0.0 ? params.payload_mass / nominal_payload : 0.0;
    c.payload.inertia *= ratio;
    c.payload.mass = params.payload_mass;
  }
  c.leg_mass_scale = params.leg_mass_scale;
  return c;
}

VelocityNoiseSpec trial_noise(const StudySpec& study, const TrialParams& params) {
  VelocityNoiseSpec noise = study.noise;
  noise.power *= params.noise_std_scale * params.noise_std_scale;
  return noise;
}

}  // namespace stewartlab
