#include "stewartlab/sim/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "stewartlab/sim/requirement_monitor.hpp"
#include "stewartlab/plant/step_limit.hpp"

namespace stewartlab {

double control_steps(const RunSpec& spec) {
  return std::round(spec.duration * spec.control_rate);
}

std::optional<RunSpecViolation> run_spec_violation(const RunSpec& spec) {
  std::ostringstream why;
  const char* key = nullptr;
  const double steps = control_steps(spec);
  if (!(spec.control_rate > 0.0 && spec.control_rate <= kMaxControlRate)) {
    key = "control_rate";
    why << "must be in (0, " << kMaxControlRate << "] Hz, got " << spec.control_rate;
  } else if (!(steps >= 1.0)) {
    key = "duration";
    why << "must be at least one control period (" << 1.0 / spec.control_rate << " s), got "
        << spec.duration << " s: the run would simulate nothing";
  } else if (!(steps <= kMaxControlSteps)) {
    key = "duration";
    why << "duration * control_rate = " << steps << " control periods, more than a run can do ("
        << kMaxControlSteps << ")";
  } else if (spec.log_every > 0 && steps / spec.log_every + 1 > kMaxLogSamples) {
    key = "log_rate";
    why << "the log would keep " << steps / spec.log_every + 1 << " samples per run, more than "
        << kMaxLogSamples << " (lower log_rate, or keep no signals: timeseries = 0)";
  } else {
    return std::nullopt;
  }
  return RunSpecViolation{key, why.str()};
}

std::size_t log_samples(const RunSpec& spec) {
  return spec.log_every > 0 ? static_cast<std::size_t>(control_steps(spec) / spec.log_every + 1)
                            : 0;
}

RunResult run_closed_loop(const PlatformModel& model, Plant& plant, Sensor& sensor,
                      Controller& controller, const Trajectory& trajectory, const RunSpec& spec,
                      const std::atomic<bool>* abandon) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  if (auto why = run_spec_violation(spec)) {
    throw std::invalid_argument(std::string("run_closed_loop: ") + why->key + ": " + why->message);
  }
  const double dt = 1.0 / spec.control_rate;
  const auto steps = static_cast<long>(control_steps(spec));
  result.log.reserve(log_samples(spec));
  MetricsAccumulator metrics(spec.metrics);
  RequirementMonitor requirements(spec.requirements, spec.pulse_end);
  ActuatorStage actuators(spec.actuators);  // the plant holds what it delivers

  try {
    plant.reset(spec.start_pose, spec.start_rate);
    controller.reset(0.0);
    for (long k = 0; k <= steps; ++k) {
      const double t = k * dt;  // on the grid, without accumulated rounding
      if (abandon && abandon->load(std::memory_order_relaxed)) {
        result.status = RunStatus::error;
        result.message = "t = " + std::to_string(t) + " s: abandoned (the study is stopping)";
        break;
      }
      const PlantState& state = plant.state();
      if (auto fault = detect_fault(model, state, spec.limits)) {
        result.status = fault->status;
        result.message = fault->message;
        break;
      }
      const Measurement measurement = sensor.measure(state);
      const Reference ref = trajectory.at(t);
      const ControlOutput out = controller.compute(measurement, ref, dt);
      if (!out.force.allFinite()) {
        result.status = RunStatus::diverged;
        result.message = "t = " + std::to_string(t) + " s: the controller's force is not finite";
        break;
      }
      const Vec6& force = actuators.deliver(out.force);
      plant.set_actuator_forces(force);
      const Vec6 e = state.q - ref.q;
      metrics.add(t, e, measurement.q - ref.q, measurement.q_dot - ref.q_dot, force, out.s);
      metrics.add_actuation(out.force, actuators.saturated(), k < steps ? dt : 0.0);
      requirements.add(t, e, force, out.force);
      if (spec.log_every > 0 && k % spec.log_every == 0) {
        SignalLog& log = result.log;
        log.t.push_back(t);
        log.q.push_back(state.q);
        log.q_des.push_back(ref.q);
        log.e.push_back(e);
        log.qdot_meas.push_back(measurement.q_dot);
        log.force.push_back(force);
        log.force_command.push_back(out.force);
        log.s.push_back(out.s);
        log.leg_length.push_back(state.leg_length);
        log.friction.push_back(state.friction_force);
        log.constraint_error.push_back(state.constraint_error);
        log.energy.push_back(state.energy);
      }
      if (k < steps) {
        try {
          plant.advance_to((k + 1) * dt);
        } catch (const PlantStepLimit& err) {
          result.status = RunStatus::diverged;
          result.message = err.what();
          break;
        } catch (const std::exception& err) {
          // A plant that fails once its motion has left the platform's range (the Simbody plant
          // keeps its last state: a leg far out of its stroke) ends the run with that fault, as
          // the next control instant would have, whichever integrator could not go on.
          if (auto fault = detect_fault(model, plant.state(), spec.limits)) {
            result.status = fault->status;
            result.message = fault->message + "; then the plant failed: " + err.what();
            break;
          }
          throw;
        }
      }
    }
  } catch (const std::exception& err) {
    result.status = RunStatus::error;
    result.message = err.what();
  }
  result.metrics = result.status == RunStatus::ok ? metrics.finish() : metrics.finish_cut_short();
  result.requirement_margins = requirements.finish(result.status == RunStatus::ok);
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace stewartlab
