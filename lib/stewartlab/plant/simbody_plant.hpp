#pragma once
// The faithful plant: the closed-chain Simbody model (closed_chain.hpp) advanced by a Simbody
// integrator, behind the Simbody-free Plant interface. One SimbodyPlant per thread.
#include <memory>
#include <string>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/plant/plant_conditions.hpp"

namespace stewartlab {

enum class IntegratorKind {
  runge_kutta_2,
  runge_kutta_3,
  runge_kutta_merson,
  semi_explicit_euler_2,
  verlet
};

// Parses "rk2", "rk3", "rk_merson", "semi_explicit_euler2", "verlet"; throws InputError.
IntegratorKind parse_integrator_kind(const std::string& name);
const char* integrator_kind_name(IntegratorKind kind);

// The default, RK2 with Simbody's error control to accuracy 1e-3 and steps of at most one
// control period, costs what fixed 1 ms RK2 steps cost on a calm run (every step is then one
// period long) and stays within 1e-6 m of a tight reference there (bench/plant_bench.cpp;
// figures in docs/validation/performance.md). Where a step would lose accuracy, such as the demo PID's 770 kN start,
// it is shortened and retried; a fixed step is accepted whatever its error, and Simbody does not
// even project onto the constraints a step whose error estimate exceeds a few times `accuracy`,
// so fixed 1 ms steps opened the loops there. A constraint tolerance of 1e-8 m costs nothing
// measurable over the accuracy-derived default and keeps the loops closed to about 1e-8 m.
struct IntegratorSpec {
  IntegratorKind kind = IntegratorKind::runge_kutta_2;
  // s; 0: error-controlled steps, each at most the interval advance_to() covers (one control
  // period in a run); > 0: steps of this length, the last before t shortened to end on it.
  double fixed_step = 0.0;
  double accuracy = 1e-3;              // relative accuracy of error-controlled steps
  double constraint_tolerance = 1e-8;  // m, position-constraint projection tolerance
};

class SimbodyPlant final : public Plant {
 public:
  SimbodyPlant(const PlatformModel& model, const PlantConditions& conditions,
               const IntegratorSpec& integrator = {});
  ~SimbodyPlant() override;

  void reset(const Vec6& q, const Vec6& q_dot) override;
  void set_actuator_forces(const Vec6& f) override;
  void advance_to(double t) override;
  const PlantState& state() const override;

  // Actuator forces holding the full plant (legs and payload included) at rest at q.
  Vec6 static_forces(const Vec6& q) const;
  // The closed chain's inertia in task coordinates at q (legs included).
  Mat6 task_inertia(const Vec6& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stewartlab
