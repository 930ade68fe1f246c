#pragma once
// Per-trial uncertainty: each trial's seed and parameter draws depend on the study seed and the
// trial id only (and the planned trial count for a Latin hypercube), so results are the same
// whatever the thread or rank count.
#include <cstdint>
#include <vector>

#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

// A well-mixed 64-bit seed for trial `id` of a study seeded `study_seed` (SplitMix64).
std::uint64_t trial_seed(std::uint64_t study_seed, std::int64_t id);

// The dimensions of the study's unit cube: one per drawn component (quantities that do not vary
// take none), in the order of /trials/params.
int design_dimensions(const UncertaintySpec& uncertainty);

// The parameters at `point` of the unit cube (design_dimensions values in [0, 1]), each
// distribution's quantile mapping its coordinates to values (whole numbers rounded).
TrialParams params_at(const UncertaintySpec& uncertainty, const std::vector<double>& point);

// Trial `id`'s parameters: the study's sampling design gives the trial a point of the unit
// cube, one dimension per drawn component (quantities that do not vary take none), and each
// distribution's quantile maps its coordinates to values.
TrialParams sample_trial(const UncertaintySpec& uncertainty, std::uint64_t study_seed,
                         std::int64_t id, std::int64_t trials);

// The plant conditions, start pose and sensor of a trial.
PlantConditions trial_conditions(const StudySpec& study, const TrialParams& params);
Vec6 trial_start_pose(const StudySpec& study, const TrialParams& params);
VelocityNoiseSpec trial_noise(const StudySpec& study, const TrialParams& params);
// The delay and force limits between a trial's controllers and its plant.
ActuatorSpec trial_actuators(const StudySpec& study, const TrialParams& params);
// What the trial changes in every controller's own parameters (its friction estimate).
LawVariation trial_law_variation(const StudySpec& study, const TrialParams& params);

}  // namespace stewartlab
