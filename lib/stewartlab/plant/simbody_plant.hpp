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

// The default, RK3 with Simbody's error control to accuracy 1e-6 and steps of at most one
// control period, keeps every run of the paper study's five laws within 1.3e-7 m and 6.4e-8 rad
// of a tight reference (RK-Merson at 1e-9), and 200 runs of the robustness study (five laws, 40
// trials) within 4.1e-7 m and 7.4e-7 rad of the task-space plant (itself within 3e-8 of the
// tight runs): within the 1e-6 the study's cross-check relies on. Looser settings are not: at
// 1e-5 and at 3e-6 some robustness runs leave the tight run by 5e-5 m after a few seconds
// (bench/simbody_accuracy_bench.cpp, docs/validation/simbody-accuracy.md). It costs 1.6 to 2.2
// times RK2 at 1e-3 and 1.1 to 1.3 times RK3 at 1e-5. Where a step would lose accuracy, such as
// the demo PID's 770 kN start, it is shortened and retried; a fixed step is accepted whatever
// its error, and Simbody does not even project onto the constraints a step whose error estimate
// exceeds a few times `accuracy`, so fixed 1 ms steps opened the loops there. A constraint
// tolerance of 1e-8 m costs nothing measurable over the accuracy-derived default and keeps the
// loops closed to about 1e-8 m.
struct IntegratorSpec {
  IntegratorKind kind = IntegratorKind::runge_kutta_3;
  // s; 0: error-controlled steps, each at most the interval advance_to() covers (one control
  // period in a run); > 0: steps of this length, the last before t shortened to end on it.
  double fixed_step = 0.0;
  double accuracy = 1e-6;              // relative accuracy of error-controlled steps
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
