#include "stewartlab/plant/task_space_plant.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/universal_joint.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/plant/task_space_terms.hpp"

namespace stewartlab {

TaskSpacePlant::TaskSpacePlant(const PlatformModel& model, const PlantConditions& conditions,
                               const TaskSpacePlantOptions& options)
    : model_(model),
      conditions_(conditions),
      options_(options),
      universal_axes_(universal_first_axes(model)) {
  if (!(conditions.leg_mass_scale.minCoeff() >= 0.0)) throw InputError("leg_mass_scale must be >= 0");
}

const TaskSpacePlant::Evaluation& TaskSpacePlant::evaluation_at(const OdeState& x) {
  if (last_.valid && last_.x == x) return last_;
  last_.x = x;
  const Vec6 q = Eigen::Map<const Vec6>(x.data());
  const Vec6 q_dot = Eigen::Map<const Vec6>(x.data() + 6);
  full_dynamics(model_, conditions_, universal_axes_, q, q_dot, last_.terms, last_.kin);
  const FullDynamics& t = last_.terms;
  last_.M_factor.compute(t.M);
  last_.passive = t.J.transpose() * conditions_.friction.force(t.J * q_dot) - t.C_q_dot - t.G;
  last_.valid = true;
  return last_;
}

Vec6 TaskSpacePlant::acceleration_under(const Evaluation& e, const Vec6& disturbance) const {
  return e.M_factor.solve(e.passive + e.terms.J.transpose() * (force_ + disturbance));
}

void TaskSpacePlant::reset(const Vec6& q, const Vec6& q_dot) {
  reachable_leg_kinematics(model_, q, "task-space plant reset");
  force_.setZero();
  state_.actuator_force.setZero();
  Eigen::Map<Vec6>(x_.data()) = q;
  Eigen::Map<Vec6>(x_.data() + 6) = q_dot;
  t_ = 0.0;
  step_ = 0.0;
  update_state(0.0);
}

void TaskSpacePlant::set_actuator_forces(const Vec6& f) {
  force_ = f;
  state_.actuator_force = f;
}

void TaskSpacePlant::advance_to(double t) {
  // The pulse switches at its edges: integrate up to each edge and on from it.
  const ForcePulse& pulse = conditions_.disturbance;
  for (double edge : {pulse.start, pulse.end}) {
    if (edge > t_ && edge < t) integrate(edge);
  }
  if (t > t_) integrate(t);
  update_state(t_);
}

void TaskSpacePlant::integrate(double t_end) {
  namespace odeint = boost::numeric::odeint;
  // Between edges the pulse is constant: its value just after the start of the interval.
  const Vec6 disturbance = conditions_.disturbance.force(t_);
  auto rhs = [&](const OdeState& x, OdeState& dxdt, double) {
    const Evaluation& e = evaluation_at(x);
    std::copy(x.begin() + 6, x.end(), dxdt.begin());
    Eigen::Map<Vec6>(dxdt.data() + 6) = acceleration_under(e, disturbance);
  };
  auto stepper = odeint::make_controlled(options_.absolute_tolerance, options_.relative_tolerance,
                                         odeint::runge_kutta_dopri5<OdeState>());
  // The first stage under the new force, from the last step's last evaluation when it is here.
  OdeState dxdt;
  rhs(x_, dxdt, t_);
  stepper.initialize(dxdt);
  double dt = step_ > 0.0 ? step_ : t_end - t_;
  constexpr int kMaxAttempts = 100000;
  for (int attempt = 0; t_ < t_end; ++attempt) {
    if (attempt == kMaxAttempts || !std::isfinite(x_[0])) {
      throw std::runtime_error(
          "the task-space integrator made no progress at t = " + std::to_string(t_) + " s");
    }
    const bool last = dt >= t_end - t_;
    double step = last ? t_end - t_ : dt;
    if (stepper.try_step(rhs, x_, t_, step) == odeint::success) {
      // A step cut short to land on t_end does not shrink the steps to come.
      dt = last ? std::max(dt, step) : step;
      if (last) t_ = t_end;  // exactly, not t_ + (t_end - t_)
    } else {
      dt = step;
    }
  }
  step_ = dt;
}

void TaskSpacePlant::update_state(double t) {
  state_.t = t;
  state_.q = Eigen::Map<const Vec6>(x_.data());
  state_.q_dot = Eigen::Map<const Vec6>(x_.data() + 6);
  const Evaluation& e = evaluation_at(x_);
  const FullDynamics& terms = e.terms;
  const LegKinematics& kin = e.kin;
  state_.leg_length = kin.length;
  state_.leg_rate = terms.J * state_.q_dot;
  state_.friction_force = conditions_.friction.force(state_.leg_rate);
  state_.disturbance_force = conditions_.disturbance.force(t);
  state_.constraint_error = 0.0;
  state_.energy = terms.energy;
}

}  // namespace stewartlab
