#pragma once
// Loading a StudySpec from a study file (every key: docs/study-file.md). The model file it
// names is loaded too (`model`, relative to the study file). A study file may start from
// another, `extends = "paper.toml"`: its tables are merged into the other's key by key, except
// that a table replaces the other's whole when it says `replace = true`, a [trajectory] also
// when it has another `type`, and [controllers] always does. Every problem is an InputError naming file, key and rule (and,
// for an inherited key, the file that inherits it); the fully resolved study and model
// (defaults filled in) are kept as TOML text in StudySpec::resolved_config. A [sweep] makes
// variants of the study's controllers (parsers/study_sweep.hpp).
#include <optional>
#include <string>
#include <vector>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

struct LoadedStudy {
  PlatformModel model;
  StudySpec spec;
};

// Command-line values that replace the study file's (and are recorded as such in the resolved
// configuration).
struct StudyOverrides {
  std::string model;                       // --model: replaces the `model` key
  std::optional<std::int64_t> trials;      // --trials
  std::optional<std::int64_t> seed;        // --seed
  std::optional<std::int64_t> timeseries;  // --timeseries
  std::optional<double> duration;          // --duration: replaces run.duration
  std::optional<double> control_rate;      // replaces run.control_rate (and a log_rate above it)
  std::string plant;                       // --plant: replaces plant.type
  std::vector<std::string> controllers;    // --controller(s): keep only these, in this order
  std::vector<std::string> settings;       // --set KEY=VALUE, applied first (config/key_override.hpp)
  bool nominal = false;  // --nominal: no [uncertainty] (every trial at the nominal conditions)
};

LoadedStudy load_study(const std::string& path, const StudyOverrides& overrides = {});

}  // namespace stewartlab
