#pragma once
// The fast exact plant: the whole platform's dynamics in task coordinates (task_space_terms.hpp),
//   M(q) q_ddot + C(q, q_dot) q_dot + G(q) = J^T (f + f_friction + f_d),
// with the same model, friction, pulse, payload and leg-mass scaling as the Simbody closed chain
// and no constraints to drift. It is integrated with the error-controlled Bogacki-Shampine 3(2)
// method on Boost.Odeint (task_space_plant.cpp): a violent transient shortens the steps, a
// quiet one takes the control period whole. Steps end on control instants and on the pulse's edges,
// so that every step sees smooth forces.
#include <array>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/plant/plant_conditions.hpp"
#include "stewartlab/plant/task_space_terms.hpp"

namespace stewartlab {

struct TaskSpacePlantOptions {
  // Per-step error tolerances (m, rad, m/s, rad/s). The defaults keep a 5 s closed-loop run
  // within 1e-8 m and 3e-8 rad of a tight Simbody reference, one step per 1 ms control period
  // when quiet (bench/plant_bench.cpp; figures in docs/validation/performance.md). No relative part
  // by default: it scales the allowed error with |x| (a 2 m height, metres per second in the demo
  // PID's 770 kN start), which let that start drift 2e-7 m from the reference at any setting cheap
  // enough to matter; an absolute tolerance bounds every step's error in m, rad, m/s and rad/s
  // alike.
  double absolute_tolerance = 3e-7;
  double relative_tolerance = 0.0;
};

class TaskSpacePlant final : public Plant {
 public:
  TaskSpacePlant(const PlatformModel& model, const PlantConditions& conditions,
                 const TaskSpacePlantOptions& options = {});

  void reset(const Vec6& q, const Vec6& q_dot) override;
  void set_actuator_forces(const Vec6& f) override;
  void advance_to(double t) override;
  const PlantState& state() const override { return state_; }

 private:
  using OdeState = std::array<double, 12>;  // [q, q_dot]

  // M^-1 b by M's 3 x 3 blocks [A, B; B^T, D] (translation, coupling, rotation): A and the
  // Schur complement S = D - B^T A^-1 B of the symmetric positive definite M are symmetric
  // positive definite too, and Eigen inverts a fixed 3 x 3 matrix in closed form, at about a
  // third of the instructions of a 6 x 6 Cholesky factor and solve (whose loops are sized at run
  // time).
  struct InertiaInverse {
    Mat3 A_inv, A_inv_B, S_inv;
    void compute(const Mat6& M);
    Vec6 solve(const Vec6& b) const;
  };

  // One evaluation of the dynamics at state x, kept for the next use at the same state: a
  // step's last stage is at its end, where the next period starts under a new force and the
  // readings are taken, so two of every period's evaluations come from here.
  struct Evaluation {
    OdeState x{};
    bool valid = false;
    FullDynamics terms;
    LegKinematics kin;
    InertiaInverse M_inverse;
    Vec6 passive;  // J^T f_friction - C q_dot - G: all but the held force and f_d
  };
  const Evaluation& evaluation_at(const OdeState& x);
  Vec6 acceleration_under(const Evaluation& e, const Vec6& disturbance) const;
  void integrate(double t_end);
  void update_state(double t);

  const PlatformModel& model_;
  PlantConditions conditions_;
  TaskSpacePlantOptions options_;
  LegPoints universal_axes_;
  Vec6 force_ = Vec6::Zero();
  OdeState x_{};
  double t_ = 0.0;
  double step_ = 0.0;  // s, the last accepted step size, where the next attempt starts
  Evaluation last_;
  PlantState state_;
};

}  // namespace stewartlab
