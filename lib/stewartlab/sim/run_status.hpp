#pragma once
// How a run ended (stored as int8 in results files: the values are a contract), and the checks
// that end a run early rather than letting it crash or run on with nonsense.
#include <cstdint>
#include <optional>
#include <string>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant.hpp"

namespace stewartlab {

enum class RunStatus : std::int8_t {
  ok = 0,
  diverged = 1,      // non-finite state, constraint error above its bound
  singular = 2,      // J ill-conditioned
  stroke_limit = 3,  // a leg left its stroke
  error = 4,         // integration or another failure
};

const char* run_status_name(RunStatus status);
// "0=ok,1=diverged,..." for the results file's attribute.
std::string run_status_mapping();

struct FaultLimits {
  double max_constraint_error = 1e-6;  // m
  double max_condition_number = 1e6;
};

struct Fault {
  RunStatus status;
  std::string message;
};

// The first fault of `state`, if any.
std::optional<Fault> detect_fault(const PlatformModel& model, const PlantState& state,
                                  const FaultLimits& limits);

}  // namespace stewartlab
