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
#include "stewartlab/study/uncertainty_spec.hpp"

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

struct StudySpec {
  std::string name;
  std::string description;
  std::string source;      // the study file
  std::string model_path;  // resolved path of the model file
  std::uint64_t seed = 1;
  int trials = 1;
  int timeseries = -1;  // trials whose signals are kept: the first K (-1: all)

  PlantKind plant = PlantKind::simbody;
  IntegratorSpec integrator;
  PlantConditions conditions;  // nominal values; the uncertainty below overrides them per trial
  VelocityNoiseSpec noise;
  UncertaintySpec uncertainty;

  TrialSpec trial;           // duration, control rate, start, metrics, limits
  double log_rate = 1000.0;  // Hz
  std::shared_ptr<const Trajectory> trajectory;
  std::vector<ControllerSpec> controllers;

  std::string resolved_config;  // the study and model with every default filled in, as TOML
};

}  // namespace stewartlab
