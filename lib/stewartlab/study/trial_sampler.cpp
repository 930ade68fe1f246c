#include "stewartlab/study/trial_sampler.hpp"

#include <cmath>

namespace stewartlab {
namespace {

// A quantity reaches the plant or sensor when the study file sets it; the first four always do
// (at their nominal values when not set): the results format records them in every file.
bool applied(const UncertaintySpec& u, Quantity q) {
  return u[q].given || kQuantities[static_cast<int>(q)].always_recorded;
}

// The independent draws of a quantity: one when shared or scalar, else one per component.
int draw_count(const UncertainQuantity& uq, const QuantityInfo& info) {
  return uq.shared ? 1 : component_count(info.components);
}

}  // namespace

std::uint64_t trial_seed(std::uint64_t study_seed, std::int64_t id) {
  std::uint64_t z = study_seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

int design_dimensions(const UncertaintySpec& u) {
  int dims = 0;
  for (int q = 0; q < kQuantityCount; ++q) {
    const UncertainQuantity& uq = u.quantities[q];
    if (applied(u, static_cast<Quantity>(q)) && uq.distribution.varies()) {
      dims += draw_count(uq, kQuantities[q]);
    }
  }
  return dims;
}

TrialParams params_at(const UncertaintySpec& u, const std::vector<double>& point) {
  TrialParams p;
  std::size_t next = 0;
  for (int q = 0; q < kQuantityCount; ++q) {
    p.values[q].setZero();
    if (!applied(u, static_cast<Quantity>(q))) continue;
    const UncertainQuantity& uq = u.quantities[q];
    const int draws = draw_count(uq, kQuantities[q]);
    const int components = component_count(kQuantities[q].components);
    for (int k = 0; k < draws; ++k) {
      const double drawn = uq.distribution.quantile(uq.distribution.varies() ? point[next++] : 0.5);
      // Halves round up: uniform(low - 0.5, high + 0.5) draws low .. high equally often.
      const double v = kQuantities[q].integer ? std::floor(drawn + 0.5) : drawn;
      p.recorded.push_back(v);
      if (draws == 1) {
        p.values[q].head(components).setConstant(v);
      } else {
        p.values[q][k] = v;
      }
    }
  }
  return p;
}

TrialParams sample_trial(const UncertaintySpec& u, std::uint64_t study_seed, std::int64_t id,
                         std::int64_t trials) {
  return params_at(u, unit_point(u.sampling, study_seed, trial_seed(study_seed, id), id, trials,
                                 design_dimensions(u)));
}

PlantConditions trial_conditions(const StudySpec& study, const TrialParams& p) {
  const UncertaintySpec& u = study.uncertainty;
  PlantConditions c = study.conditions;
  c.friction.coulomb = p[Quantity::friction_coeff];
  c.leg_mass_scale = p[Quantity::leg_mass_scale];
  if (u[Quantity::viscous_friction].given) c.friction.viscous = p[Quantity::viscous_friction];

  const double nominal_payload = study.conditions.payload.mass;
  const double mass = p[Quantity::payload_mass][0];
  if (mass != nominal_payload) {
    // The payload's inertia scales with its mass (same shape, same density).
    const double ratio = nominal_payload > 0.0 ? mass / nominal_payload : 0.0;
    c.payload.inertia *= ratio;
    c.payload.mass = mass;
  }
  if (u[Quantity::payload_inertia_scale].given) {
    c.payload.inertia *= p[Quantity::payload_inertia_scale][0];
  }
  if (u[Quantity::payload_com_offset].given) {
    c.payload.com_offset += p[Quantity::payload_com_offset].head<3>();
  }

  ForcePulse& pulse = c.disturbance;
  if (u[Quantity::pulse_magnitude].given) pulse.magnitude = p[Quantity::pulse_magnitude];
  if (u[Quantity::pulse_start].given || u[Quantity::pulse_duration].given) {
    const double duration = u[Quantity::pulse_duration].given ? p[Quantity::pulse_duration][0]
                                                              : pulse.end - pulse.start;
    if (u[Quantity::pulse_start].given) pulse.start = p[Quantity::pulse_start][0];
    pulse.end = pulse.start + duration;
  }
  return c;
}

Vec6 trial_start_pose(const StudySpec& study, const TrialParams& p) {
  Vec6 pose = study.run.start_pose;
  pose.head<3>() += p[Quantity::start_position_error].head<3>();
  pose.tail<3>() += p[Quantity::start_angle_error].head<3>();
  return pose;
}

VelocityNoiseSpec trial_noise(const StudySpec& study, const TrialParams& p) {
  VelocityNoiseSpec noise = study.noise;
  if (study.uncertainty[Quantity::pose_noise_scale].given) {
    noise.pose_noise_std *= p[Quantity::pose_noise_scale][0];
  }
  const double scale = p[Quantity::noise_std_scale][0];
  noise.power *= scale * scale;
  noise.rate_bias.head<3>() += p[Quantity::rate_bias_linear].head<3>();
  noise.rate_bias.tail<3>() += p[Quantity::rate_bias_angular].head<3>();
  return noise;
}

ActuatorSpec trial_actuators(const StudySpec& study, const TrialParams& p) {
  ActuatorSpec actuators = study.run.actuators;
  if (study.uncertainty[Quantity::control_delay].given) {
    actuators.delay = static_cast<int>(p[Quantity::control_delay][0]);
  }
  return actuators;
}

LawVariation trial_law_variation(const StudySpec& study, const TrialParams& p) {
  LawVariation variation;
  if (study.uncertainty[Quantity::friction_hat_scale].given) {
    variation.friction_hat_scale = p[Quantity::friction_hat_scale];
  }
  return variation;
}

}  // namespace stewartlab
