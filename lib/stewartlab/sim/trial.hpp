#pragma once
// One closed-loop run: plant + sensor + controller with a zero-order hold at the control rate,
// a signal log at the log rate, and the metrics. A run that diverges, turns singular, leaves
// the stroke or fails in the plant ends with that status and the metrics so far.
#include <string>

#include "stewartlab/control/controller.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/plant/sensor.hpp"
#include "stewartlab/sim/metrics.hpp"
#include "stewartlab/sim/run_status.hpp"
#include "stewartlab/sim/signal_log.hpp"
#include "stewartlab/sim/trajectory.hpp"

namespace stewartlab {

struct TrialSpec {
  double duration = 5.0;         // s
  double control_rate = 1000.0;  // Hz: forces are held for 1 / control_rate
  int log_every = 1;             // log one sample every this many control periods (0: no log)
  Vec6 start_pose;               // true pose at t = 0
  Vec6 start_rate = Vec6::Zero();
  MetricsSpec metrics;
  FaultLimits limits;
};

struct TrialResult {
  RunStatus status = RunStatus::ok;
  std::string message;  // why the run ended early, if it did
  Metrics metrics;
  SignalLog log;
  double wall_time = 0.0;  // s
};

// Samples of a run's signal log when it reaches its end (0 when nothing is logged).
std::size_t log_samples(const TrialSpec& spec);

TrialResult run_trial(const PlatformModel& model, Plant& plant, Sensor& sensor,
                      Controller& controller, const Trajectory& trajectory, const TrialSpec& spec);

}  // namespace stewartlab
