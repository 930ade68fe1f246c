#include "stewartlab/sim/trial.hpp"

#include <chrono>
#include <cmath>

namespace stewartlab {

namespace {

long control_steps(const TrialSpec& spec) {
  return static_cast<long>(std::llround(spec.duration * spec.control_rate));
}

}  // namespace

std::size_t log_samples(const TrialSpec& spec) {
  return spec.log_every > 0 ? static_cast<std::size_t>(control_steps(spec) / spec.log_every + 1)
                            : 0;
}

TrialResult run_trial(const PlatformModel& model, Plant& plant, Sensor& sensor,
                      Controller& controller, const Trajectory& trajectory, const TrialSpec& spec) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialResult result;
  const double dt = 1.0 / spec.control_rate;
  const long steps = control_steps(spec);
  result.log.reserve(log_samples(spec));
  MetricsAccumulator metrics(spec.metrics);

  try {
    plant.reset(spec.start_pose, spec.start_rate);
    controller.reset(0.0);
    for (long k = 0; k <= steps; ++k) {
      const double t = k * dt;  // on the grid, without accumulated rounding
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
      plant.set_actuator_forces(out.force);
      const Vec6 e = state.q - ref.q;
      metrics.add(t, e, measurement.q - ref.q, measurement.q_dot - ref.q_dot, out.force, out.s);
      if (spec.log_every > 0 && k % spec.log_every == 0) {
        SignalLog& log = result.log;
        log.t.push_back(t);
        log.q.push_back(state.q);
        log.q_des.push_back(ref.q);
        log.e.push_back(e);
        log.qdot_meas.push_back(measurement.q_dot);
        log.force.push_back(out.force);
        log.s.push_back(out.s);
        log.leg_length.push_back(state.leg_length);
        log.friction.push_back(state.friction_force);
        log.constraint_error.push_back(state.constraint_error);
        log.energy.push_back(state.energy);
      }
      if (k < steps) plant.advance_to((k + 1) * dt);
    }
  } catch (const std::exception& err) {
    result.status = RunStatus::error;
    result.message = err.what();
  }
  result.metrics = metrics.finish();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace stewartlab
