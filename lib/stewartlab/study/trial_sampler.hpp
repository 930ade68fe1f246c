#pragma once
// Per-trial uncertainty: each trial's seed and parameter draws depend on the study seed and the
// trial id only, so results are the same whatever the thread or rank count.
#include <cstdint>

#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

// A well-mixed 64-bit seed for trial `id` of a study seeded `study_seed` (SplitMix64).
std::uint64_t trial_seed(std::uint64_t study_seed, std::int64_t id);

// The trial's parameters drawn from the study's ranges with the trial's seed.
TrialParams sample_trial(const UncertaintySpec& uncertainty, std::uint64_t seed);

// The plant conditions and velocity noise of a trial.
PlantConditions trial_conditions(const StudySpec& study, const TrialParams& params);
VelocityNoiseSpec trial_noise(const StudySpec& study, const TrialParams& params);

}  // namespace stewartlab
