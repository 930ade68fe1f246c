#pragma once
// The bound on a plant's work per control period, shared by the three plants and the trial
// runner: forces or friction past what an integrator can follow (a 1e300 N command,
// plant.friction = 1e9 N) would otherwise shrink its steps without end.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stewartlab {

// The smallest mean step a plant integrates a control period with: explicit steps this short
// follow dynamics faster than 10 MHz (eigenvalues near 1e7 / s), far past anything of a Stewart
// platform's mechanics; only forces or a friction band stiffer than physics (1e300 N, a
// 1e9 N / 0.01 m/s band on the 1217 kg plate, about 1e8 / s) need them. Ordinary runs take a
// handful to a few tens of steps per 1 ms period (steps of 1e-4 s and more).
constexpr double kMinMeanPlantStep = 1e-7;  // s
// Whatever the period, a plant may take this many steps in it.
constexpr long kMinPlantStepLimit = 100;
// Whatever the period (a control rate of 1 Hz allows 1e7), at most this many: also Simbody's
// int.
constexpr long kMaxPlantStepLimit = 100000000;

// The most integration steps a plant takes to advance by `interval` s (one control period).
inline long plant_step_limit(double interval) {
  const double by_floor = std::ceil(std::max(interval, 0.0) / kMinMeanPlantStep);
  return static_cast<long>(std::clamp(by_floor, static_cast<double>(kMinPlantStepLimit),
                                      static_cast<double>(kMaxPlantStepLimit)));
}

// Thrown by advance_to when it reached plant_step_limit; state() is then the last state reached.
// The run ends there as diverged.
struct PlantStepLimit : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// PlantStepLimit's message: the run's reason to end at time t (s), in a period of `interval` s.
inline std::string step_limit_message(double t, double interval) {
  std::ostringstream msg;
  msg << "t = " << t << " s: the plant needed more than " << plant_step_limit(interval)
      << " integration steps in one control period of " << interval << " s (mean steps below "
      << kMinMeanPlantStep
      << " s: forces or friction too stiff for its integrator to follow)";
  return msg.str();
}

}  // namespace stewartlab
