#pragma once
// A study: the plant, sensing, reference and control laws of a set of runs, and how many
// uncertainty realizations (trials) to draw. Loaded from a study file (io/study_file.hpp); every
// controller of the study runs on the same realization of each trial (paired comparison).
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "stewartlab/control/computed_torque.hpp"
#include "stewartlab/control/ctsmc.hpp"
#include "stewartlab/control/leg_pid.hpp"
#include "stewartlab/control/robust_nonlinear.hpp"
#include "stewartlab/control/tsmc_prototype.hpp"
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant_conditions.hpp"
#include "stewartlab/plant/sensor.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/sim/trajectory.hpp"
#include "stewartlab/sim/trial.hpp"

namespace stewartlab {

using LawParams = std::variant<TsmcPrototypeParams, RobustNonlinearParams, CtsmcParams,
                               LegPidParams, ComputedTorqueParams>;

// The law names of study files, in LawParams' order.
constexpr const char* kLawNames[] = {"tsmc_prototype", "robust_nonlinear", "ctsmc", "leg_pid",
                                     "computed_torque"};

struct ControllerSpec {
  std::string name;  // the study's name for it (a section name; HDF5 group name)
  LawParams params;

  const char* law() const { return kLawNames[params.index()]; }
};

std::unique_ptr<Controller> make_controller(const PlatformModel& model, const ControllerSpec& spec);

enum class PlantKind { simbody, plate };

// A uniform range [low, high] to sample a parameter from; low == high fixes it.
struct Range {
  double low = 0.0;
  double high = 0.0;
};

// What varies between trials. Every trial draws each range once (same values for all
// controllers); a trial's draws depend on the study seed and the trial id alone.
struct UncertaintySpec {
  Range friction_coeff;   // N, a_f of every leg
  Range payload_mass;     // kg, on the plate at payload.com_offset (inertia scaled with mass)
  Range noise_std_scale;  // multiplies the velocity noise's standard deviation
  Range leg_mass_scale;   // multiplies leg masses and inertias
};

// The parameter values of one trial, by the names used in results files (/trials/params).
struct TrialParams {
  double friction_coeff = 0.0;   // N
  double payload_mass = 0.0;     // kg
  double noise_std_scale = 1.0;  // 1
  double leg_mass_scale = 1.0;   // 1
};

struct StudySpec {
  std::string name;
  std::string description;
  std::string source;      // the study file
  std::string model_path;  // resolved path of the model file
  std::uint64_t seed = 1;
  std::int64_t trials = 1;
  std::int64_t timeseries = -1;  // trials whose signals are kept: the first K (-1: all)

  PlantKind plant = PlantKind::simbody;
  IntegratorSpec integrator;
  PlantConditions conditions;  // nominal values; uncertainty ranges below override per trial
  VelocityNoiseSpec noise;
  UncertaintySpec uncertainty;

  TrialSpec trial;           // duration, control rate, start, metrics, limits
  double log_rate = 1000.0;  // Hz
  std::shared_ptr<const Trajectory> trajectory;
  std::vector<ControllerSpec> controllers;

  std::string resolved_config;  // the study and model with every default filled in, as TOML
};

}  // namespace stewartlab
