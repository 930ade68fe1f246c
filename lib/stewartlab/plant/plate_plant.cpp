#include "stewartlab/plant/plate_plant.hpp"

#include <Eigen/Cholesky>
#include <boost/numeric/odeint.hpp>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/nominal/nominal_terms.hpp"
#include "stewartlab/plant/step_limit.hpp"

namespace stewartlab {

PlatePlant::PlatePlant(const PlatformModel& model, const PlantConditions& conditions,
                       const PlatePlantOptions& options)
    : model_(model), conditions_(conditions), options_(options) {
  if (conditions.payload.mass != 0.0) {
    throw InputError("the plate plant models the nominal plate alone: it takes no payload");
  }
}

Vec6 PlatePlant::acceleration(double t, const Vec6& q, const Vec6& q_dot) const {
  NominalTerms terms;
  nominal_terms(model_, q, q_dot, terms);
  const Vec6 leg_rate = terms.J * q_dot;
  const Vec6 leg_force =
      force_ + conditions_.friction.force(leg_rate) + conditions_.disturbance.force(t);
  const Vec6 rhs = terms.J.transpose() * leg_force - terms.C0 * q_dot - terms.G0;
  return terms.M0.llt().solve(rhs);
}

void PlatePlant::reset(const Vec6& q, const Vec6& q_dot) {
  reachable_leg_kinematics(model_, q, "plate plant reset");
  force_.setZero();
  for (int k = 0; k < 6; ++k) {
    x_[k] = q[k];
    x_[6 + k] = q_dot[k];
  }
  update_state(0.0, x_);
}

void PlatePlant::set_actuator_forces(const Vec6& f) {
  force_ = f;
  state_.actuator_force = f;
}

void PlatePlant::advance_to(double t) {
  namespace odeint = boost::numeric::odeint;
  if (t <= state_.t) return;
  auto rhs = [this](const OdeState& x, OdeState& dxdt, double time) {
    const Vec6 q = Eigen::Map<const Vec6>(x.data());
    const Vec6 q_dot = Eigen::Map<const Vec6>(x.data() + 6);
    const Vec6 q_ddot = acceleration(time, q, q_dot);
    for (int k = 0; k < 6; ++k) {
      dxdt[k] = q_dot[k];
      dxdt[6 + k] = q_ddot[k];
    }
  };
  auto stepper = odeint::make_controlled(options_.absolute_tolerance, options_.relative_tolerance,
                                         odeint::runge_kutta_dopri5<OdeState>());
  // The observer sees the start, then every step's end: past the limit, the run ends there.
  const double interval = t - state_.t;
  const long limit = plant_step_limit(interval);
  long steps = -1;
  double reached = state_.t;
  auto count_steps = [&](const OdeState&, double time) {
    reached = time;
    if (++steps > limit) throw PlantStepLimit(step_limit_message(reached, interval));
  };
  try {
    odeint::integrate_adaptive(stepper, rhs, x_, state_.t, t, (t - state_.t) / 10.0, count_steps);
  } catch (const PlantStepLimit&) {
    update_state(reached, x_);  // the observer saw x_ at `reached`
    throw;
  }
  update_state(t, x_);
}

void PlatePlant::update_state(double t, const OdeState& x) {
  state_.t = t;
  state_.q = Eigen::Map<const Vec6>(x.data());
  state_.q_dot = Eigen::Map<const Vec6>(x.data() + 6);
  NominalTerms terms;
  LegKinematics kin;
  nominal_terms(model_, state_.q, state_.q_dot, terms, kin);
  state_.leg_length = kin.length;
  state_.leg_rate = terms.J * state_.q_dot;
  state_.friction_force = conditions_.friction.force(state_.leg_rate);
  state_.disturbance_force = conditions_.disturbance.force(t);
  state_.constraint_error = 0.0;
  state_.energy = 0.5 * state_.q_dot.dot(terms.M0 * state_.q_dot) -
                  model_.plate.mass * model_.gravity.dot(state_.q.head<3>());
}

}  // namespace stewartlab
