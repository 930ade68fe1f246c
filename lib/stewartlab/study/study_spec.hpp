#pragma once
// A study: the plant, sensing, reference and control laws of a set of runs, and how many
// uncertainty realizations (trials) to draw. Loaded from a study file (parsers/study_file.hpp);
// every controller of the study runs on the same realization of each trial (paired comparison).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "stewartlab/laws/law_registry.hpp"
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant_conditions.hpp"
#include "stewartlab/plant/sensor.hpp"
#include "stewartlab/plant/simbody_plant.hpp"
#include "stewartlab/sim/trajectory.hpp"
#include "stewartlab/sim/closed_loop.hpp"
#include "stewartlab/study/crosscheck.hpp"
#include "stewartlab/study/uncertainty_spec.hpp"

namespace stewartlab {

struct StudySpec;

struct ControllerSpec {
  std::string name;                       // the study's name for it (a section name; HDF5 group)
  std::string law;                        // its law's name in the registry (laws/law_registry.hpp)
  std::shared_ptr<const LawSetup> setup;  // the law with its parameters, read and validated
  // A variant of a [sweep] (parsers/study_sweep.hpp): the study's controller it varies, and the
  // swept keys as written in [sweep] with this variant's values. Empty for a controller not swept.
  std::string base_controller;
  std::vector<std::string> sweep_keys;
  std::vector<double> sweep_values;
  // A variant of swept plant or sensor keys runs on its own plant and sensor: the study as read
  // with its values (conditions, noise, integrator, the nominals of [uncertainty]); null: the
  // study's own.
  std::shared_ptr<const StudySpec> setting;
};

enum class PlantKind { simbody, task_space, plate };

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
  CrosscheckSpec crosscheck;  // only a study on the task-space plant checks itself
  PlantConditions conditions;  // nominal values; the uncertainty below overrides them per trial
  VelocityNoiseSpec noise;
  UncertaintySpec uncertainty;

  RunSpec run;               // duration, control rate, start, metrics, limits
  double log_rate = 1000.0;  // Hz
  std::shared_ptr<const Trajectory> trajectory;
  std::vector<ControllerSpec> controllers;

  std::string resolved_config;  // the study and model with every default filled in, as TOML
  // What the study asks that its control period cannot deliver (study/sampled_loop.hpp): said on
  // stderr by the command line and kept in the resolved configuration, in the controller's table.
  std::vector<std::string> warnings;
};

}  // namespace stewartlab
