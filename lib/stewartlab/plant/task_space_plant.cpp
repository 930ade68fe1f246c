#include "stewartlab/plant/task_space_plant.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/universal_joint.hpp"
#include "stewartlab/geometry/workspace.hpp"
#include "stewartlab/plant/step_limit.hpp"
#include "stewartlab/plant/task_space_terms.hpp"

namespace stewartlab {

TaskSpacePlant::TaskSpacePlant(const PlatformModel& model, const PlantConditions& conditions,
                               const TaskSpacePlantOptions& options)
    : model_(model),
      conditions_(conditions),
      options_(options),
      universal_axes_(universal_first_axes(model)) {
  if (!(conditions.leg_mass_scale.minCoeff() >= 0.0))
    throw InputError("leg_mass_scale must be >= 0");
}

void TaskSpacePlant::InertiaInverse::compute(const Mat6& M) {
  A_inv = M.topLeftCorner<3, 3>().inverse();
  A_inv_B.noalias() = A_inv * M.topRightCorner<3, 3>();
  Mat3 S = M.bottomRightCorner<3, 3>();
  S.noalias() -= M.bottomLeftCorner<3, 3>() * A_inv_B;
  S_inv = S.inverse();
}

Vec6 TaskSpacePlant::InertiaInverse::solve(const Vec6& b) const {
  // [A, B; B^T, D] [x1; x2] = [b1; b2]: S x2 = b2 - B^T A^-1 b1, x1 = A^-1 b1 - A^-1 B x2.
  Vec6 x;
  x.tail<3>().noalias() = S_inv * (b.tail<3>() - A_inv_B.transpose() * b.head<3>());
  x.head<3>().noalias() = A_inv * b.head<3>() - A_inv_B * x.tail<3>();
  return x;
}

const TaskSpacePlant::Evaluation& TaskSpacePlant::evaluation_at(const OdeState& x) {
  if (last_.valid && last_.x == x) return last_;
  last_.x = x;
  const Vec6 q = Eigen::Map<const Vec6>(x.data());
  const Vec6 q_dot = Eigen::Map<const Vec6>(x.data() + 6);
  full_dynamics(model_, conditions_, universal_axes_, q, q_dot, last_.terms, last_.kin);
  const FullDynamics& t = last_.terms;
  last_.M_inverse.compute(t.M);
  last_.passive = t.J.transpose() * conditions_.friction.force(t.J * q_dot) - t.C_q_dot - t.G;
  last_.valid = true;
  return last_;
}

Vec6 TaskSpacePlant::acceleration_under(const Evaluation& e, const Vec6& disturbance) const {
  return e.M_inverse.solve(e.passive + e.terms.J.transpose() * (force_ + disturbance));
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

namespace {

namespace odeint = boost::numeric::odeint;

// Bogacki-Shampine 3(2) (Bogacki & Shampine 1989, MATLAB's ode23) on Boost.Odeint's generic
// error-controlled Runge-Kutta: a third-order solution with a second-order error estimate from
// four stages, the fourth at the step's end. That stage's state is the solution itself (its row
// of a equals b), so the next step's first stage is the cached evaluation there
// (evaluation_at): three new evaluations per step, against Dormand-Prince's six. At the 1 kHz
// control period the third order is far inside the plant's accuracy target
// (docs/validation/performance.md).
using BogackiShampineBase = odeint::explicit_error_generic_rk<4, 3, 3, 2, std::array<double, 12>>;

struct BogackiShampine32 : BogackiShampineBase {
  BogackiShampine32()
      : BogackiShampineBase(
            boost::fusion::make_vector(boost::array<double, 1>{{1.0 / 2.0}},
                                       boost::array<double, 2>{{0.0, 3.0 / 4.0}},
                                       boost::array<double, 3>{{2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0}}),
            {{2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0}},
            // b minus the second-order weights (7/24, 1/4, 1/3, 1/8): the error estimate
            {{2.0 / 9.0 - 7.0 / 24.0, 1.0 / 3.0 - 1.0 / 4.0, 4.0 / 9.0 - 1.0 / 3.0, -1.0 / 8.0}},
            {{0.0, 1.0 / 2.0, 3.0 / 4.0, 1.0}}) {}
};

}  // namespace

void TaskSpacePlant::integrate(double t_end) {
  // Between edges the pulse is constant: its value just after the start of the interval.
  const Vec6 disturbance = conditions_.disturbance.force(t_);
  auto rhs = [&](const OdeState& x, OdeState& dxdt, double) {
    const Evaluation& e = evaluation_at(x);
    std::copy(x.begin() + 6, x.end(), dxdt.begin());
    Eigen::Map<Vec6>(dxdt.data() + 6) = acceleration_under(e, disturbance);
  };
  // The controller copies the stepper with its scratch stages unset (odeint fills them before
  // any read); GCC warns about copying them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
  odeint::controlled_runge_kutta<BogackiShampine32> stepper(
      odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
          options_.absolute_tolerance, options_.relative_tolerance));
#pragma GCC diagnostic pop
  double dt = step_ > 0.0 ? step_ : t_end - t_;
  const double interval = t_end - t_;
  const long limit = plant_step_limit(interval);  // attempts, rejected ones included
  // The derivative at x_, kept for every attempt from there: a rejected step's retry then costs
  // the three evaluations of its later stages only (the evaluation cache holds one state, the
  // last stage's, which a rejection leaves behind).
  OdeState dxdt;
  bool dxdt_at_x = false;
  for (long attempt = 0; t_ < t_end; ++attempt) {
    if (attempt == limit) {
      update_state(t_);
      throw PlantStepLimit(step_limit_message(t_, interval));
    }
    if (!std::isfinite(x_[0])) {
      throw std::runtime_error(
          "the task-space integrator made no progress at t = " + std::to_string(t_) + " s");
    }
    const bool last = dt >= t_end - t_;
    double step = last ? t_end - t_ : dt;
    if (!dxdt_at_x) rhs(x_, dxdt, t_);
    dxdt_at_x = true;
    if (stepper.try_step(rhs, x_, dxdt, t_, step) == odeint::success) {
      dxdt_at_x = false;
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
  state_.energy = platform_energy(model_, conditions_, kin, state_.q, state_.q_dot, terms.M);
}

}  // namespace stewartlab
