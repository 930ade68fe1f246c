#pragma once
// One closed-loop run: plant + sensor + controller with a zero-order hold at the control rate,
// a signal log at the log rate, and the metrics. A run that diverges, turns singular, leaves
// the stroke or fails in the plant ends with that status and the metrics so far.
#include <atomic>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/plant/actuator_stage.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/plant/sensor.hpp"
#include "stewartlab/sim/metrics.hpp"
#include "stewartlab/sim/requirement.hpp"
#include "stewartlab/sim/run_status.hpp"
#include "stewartlab/sim/signal_log.hpp"
#include "stewartlab/sim/trajectory.hpp"

namespace stewartlab {

struct RunSpec {
  double duration = 5.0;         // s
  double control_rate = 1000.0;  // Hz: forces are held for 1 / control_rate
  int log_every = 1;             // log one sample every this many control periods (0: no log)
  Vec6 start_pose;               // true pose at t = 0
  Vec6 start_rate = Vec6::Zero();
  MetricsSpec metrics;
  FaultLimits limits;
  ActuatorSpec actuators;  // delay and force limits between the controller and the plant
  std::vector<RequirementSpec> requirements;  // margins computed on the control grid
  double pulse_end = 0.0;  // s: the force pulse's end, where a recovery window opens
};

// What one run can do. A run has at least one control period and at most kMaxControlSteps (at
// the paper's 1 kHz, 28 hours simulated: days of computing); its forces are held for at least
// 1 us; its signal log keeps at most kMaxLogSamples samples (about 0.5 GB).
constexpr double kMaxControlRate = 1e6;   // Hz
constexpr double kMaxControlSteps = 1e8;  // control periods per run
constexpr double kMaxLogSamples = 1e6;    // samples per run

// The number of control periods of `spec` (duration * control_rate, rounded).
double control_steps(const RunSpec& spec);

struct RunSpecViolation {
  const char* key;  // the study file's key of [run] to blame: control_rate, duration, log_rate
  std::string message;
};

// Why `spec` is beyond what a run can do (the limits above), or nothing.
std::optional<RunSpecViolation> run_spec_violation(const RunSpec& spec);

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string message;  // why the run ended early, if it did
  Metrics metrics;
  std::vector<double> requirement_margins;  // per RunSpec::requirements (sim/requirement.hpp)
  SignalLog log;
  double wall_time = 0.0;  // s
};

// Samples of a run's signal log when it reaches its end (0 when nothing is logged).
std::size_t log_samples(const RunSpec& spec);

// Throws std::invalid_argument when run_spec_violation(spec) finds the run cannot be done.
// `abandon`, when given and set (by another thread), ends the run at the next control step with
// status error: a study that stops gives up its running trials this way.
RunResult run_closed_loop(const PlatformModel& model, Plant& plant, Sensor& sensor,
                      Controller& controller, const Trajectory& trajectory, const RunSpec& spec,
                      const std::atomic<bool>* abandon = nullptr);

}  // namespace stewartlab
