#pragma once
// The nominal plant: the top plate alone, M0 q_ddot + C0 q_dot + G0 = J^T (f + friction + f_d),
// integrated with an adaptive Dormand-Prince 5(4) method (Boost.Odeint). Used to check the
// Simbody plant and to test controllers on a plant they know exactly. It has no legs (the leg
// mass scale does not apply) and takes no payload (rejected: it would change the model).
#include <array>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/plant/plant_conditions.hpp"

namespace stewartlab {

struct PlatePlantOptions {
  double absolute_tolerance = 1e-12;
  double relative_tolerance = 1e-12;
};

class PlatePlant final : public Plant {
 public:
  PlatePlant(const PlatformModel& model, const PlantConditions& conditions,
             const PlatePlantOptions& options = {});

  void reset(const Vec6& q, const Vec6& q_dot) override;
  void set_actuator_forces(const Vec6& f) override;
  void advance_to(double t) override;
  const PlantState& state() const override { return state_; }

  // Task accelerations at (t, q, q_dot) under the held forces.
  Vec6 acceleration(double t, const Vec6& q, const Vec6& q_dot) const;

 private:
  using OdeState = std::array<double, 12>;  // [q, q_dot]
  void update_state(double t, const OdeState& x);

  const PlatformModel& model_;
  PlantConditions conditions_;
  PlatePlantOptions options_;
  Vec6 force_ = Vec6::Zero();
  OdeState x_{};
  PlantState state_;
};

}  // namespace stewartlab
