#pragma once
// What varies between trials: a distribution for each uncertain quantity, how the quantities
// with one value per leg or axis are drawn (one shared value or one each), and the sampling
// design. A trial's draws depend on the study seed and the trial id alone (and, for a Latin
// hypercube, the planned trial count).
#include <array>
#include <string>
#include <vector>

#include "stewartlab/study/distribution.hpp"
#include "stewartlab/study/sampling_design.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

// The uncertain quantities, in the order their values take the dimensions of the design. The
// first four are the draws of the paper's robustness study; keep them first and in this order,
// so that its studies keep their numbers.
enum class Quantity {
  friction_coeff,         // N, Coulomb a_f per leg (replaces plant.friction)
  payload_mass,           // kg (the payload's inertia scales with it)
  noise_std_scale,        // 1, multiplies the velocity noise's standard deviation
  leg_mass_scale,         // 1, multiplies each leg part's mass and inertia, per leg
  viscous_friction,       // N s/m per leg (replaces plant.viscous_friction)
  payload_com_offset,     // m per plate axis, added to plant.payload.com_offset
  payload_inertia_scale,  // 1, multiplies the payload's inertia
  pulse_magnitude,        // N per leg (replaces plant.disturbance.magnitude)
  pulse_start,            // s (replaces plant.disturbance.start)
  pulse_duration,         // s (replaces end - start)
  start_position_error,   // m per axis X, Y, Z, added to run.start_pose
  start_angle_error,      // rad per angle, added to run.start_pose
  rate_bias_linear,       // m/s per axis, added to sensor.rate_bias
  rate_bias_angular,      // rad/s per angle, added to sensor.rate_bias
  friction_hat_scale,     // 1 per leg, multiplies every controller's friction_hat a_hat_f
  control_delay,          // control periods, a whole number (replaces plant.control_delay)
  pose_noise_scale,       // 1, multiplies sensor.pose_noise_std
};
constexpr int kQuantityCount = 17;

enum class Components { one, legs, axes };

struct QuantityInfo {
  const char* key;  // in [uncertainty] and /trials/params
  const char* unit;
  const char* description;
  Components components;
  bool non_negative;     // draws below 0 are refused at load time
  bool always_recorded;  // stored even when not drawn (the first four: the format's fixed columns)
  // Drawn values are rounded to the nearest whole number, halves up (trial_sampler.cpp; what a
  // study file may give: study_file.cpp, read_whole_number_draws).
  bool integer = false;
};

constexpr QuantityInfo kQuantities[kQuantityCount] = {
    {"friction_coeff", "N", "Coulomb friction a_f of the actuator", Components::legs, true, true},
    {"payload_mass", "kg", "payload mass fixed to the plate", Components::one, true, true},
    {"noise_std_scale", "1", "multiplier of the velocity noise's standard deviation",
     Components::one, true, true},
    {"leg_mass_scale", "1", "multiplier of the leg parts' mass and inertia", Components::legs, true,
     true},
    {"viscous_friction", "N s/m", "viscous friction coefficient of the actuator", Components::legs,
     true, false},
    {"payload_com_offset", "m", "payload mass centre offset in the plate frame", Components::axes,
     false, false},
    {"payload_inertia_scale", "1", "multiplier of the payload's inertia", Components::one, true,
     false},
    {"pulse_magnitude", "N", "external force pulse along the leg", Components::legs, false, false},
    {"pulse_start", "s", "start of the force pulse", Components::one, true, false},
    {"pulse_duration", "s", "duration of the force pulse", Components::one, true, false},
    {"start_position_error", "m", "initial plate position error, added to run.start_pose",
     Components::axes, false, false},
    {"start_angle_error", "rad", "initial plate angle error, added to run.start_pose",
     Components::axes, false, false},
    {"rate_bias_linear", "m/s", "constant bias of the measured linear rates", Components::axes,
     false, false},
    {"rate_bias_angular", "rad/s", "constant bias of the measured angular rates", Components::axes,
     false, false},
    {"friction_hat_scale", "1", "multiplier of every controller's friction estimate a_hat_f",
     Components::legs, true, false},
    {"control_delay", "control periods",
     "transport delay from the controller's command to the actuators' force, a whole number",
     Components::one, false, false, true},
    {"pose_noise_scale", "1", "multiplier of the pose noise's standard deviation", Components::one,
     true, false},
};

struct UncertainQuantity {
  bool given = false;  // set in the study file (else the nominal value, not drawn)
  Distribution distribution;
  // For legs and axes: one draw for all (shared) or one each. Legs default to shared (one
  // friction for all six, as the paper), axes to one each.
  bool shared = false;
};

struct UncertaintySpec {
  std::array<UncertainQuantity, kQuantityCount> quantities;
  SamplingDesign sampling = SamplingDesign::random;

  UncertainQuantity& operator[](Quantity q) { return quantities[static_cast<int>(q)]; }
  const UncertainQuantity& operator[](Quantity q) const { return quantities[static_cast<int>(q)]; }
};

// One column of /trials/params.
struct ParameterInfo {
  std::string name;  // e.g. "friction_coeff" (shared) or "friction_coeff_leg3"
  std::string unit;
  std::string description;
  std::string distribution;  // Distribution::text()
};

// The values of one trial: every quantity with its components (a shared or one-value quantity
// holds its value in every component it has), and the recorded columns' values.
struct TrialParams {
  std::array<Vec6, kQuantityCount> values;
  std::vector<double> recorded;  // in the order of recorded_parameters()

  const Vec6& operator[](Quantity q) const { return values[static_cast<int>(q)]; }
};

// The number of components of a quantity (1, 6 legs or 3 axes).
int component_count(Components c);

// The columns a study's trials record: the given quantities (and the first four always), one
// column per drawn component.
std::vector<ParameterInfo> recorded_parameters(const UncertaintySpec& u);

}  // namespace stewartlab
