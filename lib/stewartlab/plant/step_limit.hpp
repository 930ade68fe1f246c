#pragma once
// The bound on a plant's work per control period, shared by the three plants and the trial
// runner: forces or friction past what an integrator can follow (a 1e300 N command,
// plant.friction = 1e9 N) would otherwise shrink its steps without end.
#include <stdexcept>
#include <string>

namespace stewartlab {

// The most integration steps a plant takes in one advance_to (one control period). Ordinary
// runs take a handful to a few hundred (the friction's stiff band included).
constexpr long kMaxPlantStepsPerAdvance = 20000;

// Thrown by advance_to when it reached kMaxPlantStepsPerAdvance; state() is then the last state
// reached. The run ends there as diverged.
struct PlantStepLimit : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// PlantStepLimit's message, the run's reason to end at time t (s).
inline std::string step_limit_message(double t) {
  return "t = " + std::to_string(t) + " s: the plant needed more than " +
         std::to_string(kMaxPlantStepsPerAdvance) +
         " integration steps in one control period (forces or friction too stiff for its "
         "integrator to follow)";
}

}  // namespace stewartlab
