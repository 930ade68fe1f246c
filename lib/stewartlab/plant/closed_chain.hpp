#pragma once
// The Simbody model of the platform with U-P-S legs: each leg a lower part on a Universal
// mobilizer at its base point and an upper part on a Slider along the leg axis. The tree is cut
// so that it has the fewest constraint equations: the plate hangs on leg 1's upper part by a Ball
// mobilizer at top point 1, and legs 2..6 close their loops with a Ball constraint at their top
// points (5 x 3 = 15 equations; a Free plate with six Ball constraints has 18, and the
// constraint solve, one column per equation, dominates the cost).
// With massless legs (every leg mass zero after scaling) the leg bodies are left out and the
// plate is on a Free mobilizer: a massless U-P-S leg is a two-force member, so its force acts on
// the plate along the leg line exactly.
//
// The System is built once for one set of conditions and used with any number of States; it is
// not shared between threads (two threads on one System give wrong numbers). The actuator
// forces live in the State (a discrete variable), so changing them invalidates what depends on
// them and no derivative goes stale.
#include <Simbody.h>

#include <array>
#include <memory>
#include <vector>

#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant.hpp"
#include "stewartlab/plant/plant_conditions.hpp"

namespace stewartlab {

class LegForceElement;

class ClosedChain {
 public:
  ClosedChain(const PlatformModel& model, const PlantConditions& conditions);
  ~ClosedChain();
  ClosedChain(const ClosedChain&) = delete;
  ClosedChain& operator=(const ClosedChain&) = delete;

  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  bool has_leg_bodies() const { return has_leg_bodies_; }

  // A state at time 0 at pose q with task rates q_dot, position constraints satisfied to
  // `tolerance` (m) and velocity constraints exactly (linear solve), forces zero. Throws
  // KinematicsError outside the workspace or when assembly fails.
  SimTK::State assemble(const Vec6& q, const Vec6& q_dot, double tolerance = 1e-12) const;

  // Sets the generalized speeds of `state` (realized to Position) for task rates q_dot.
  void set_task_rates(SimTK::State& state, const Vec6& q_dot) const;

  void set_actuator_forces(SimTK::State& state, const Vec6& f) const;
  const Vec6& actuator_forces(const SimTK::State& state) const;

  // The plant's readings at `state` (realizes it to Dynamics).
  void read(const SimTK::State& state, PlantState& out) const;

  // Task accelerations q_ddot at `state` (realizes it to Acceleration).
  Vec6 task_acceleration(const SimTK::State& state) const;

  // Largest position-constraint error (m) at a state realized to Position.
  double constraint_error(const SimTK::State& state) const;

  // Actuator forces holding the plant at rest at q under gravity and the payload, legs included.
  Vec6 static_forces(const Vec6& q) const;

  // The closed chain's inertia in task coordinates at q: T^T M T with u = T q_dot.
  Mat6 task_inertia(const Vec6& q) const;

 private:
  const PlatformModel& model_;
  PlantConditions conditions_;
  bool has_leg_bodies_;
  Vec6 home_length_;  // m, leg lengths at the home pose (slider q = 0)

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody plate_;
  std::array<SimTK::MobilizedBody::Universal, kLegCount> lower_;
  std::array<SimTK::MobilizedBody::Slider, kLegCount> upper_;
  std::array<SimTK::Rotation, kLegCount> universal_frame_;  // in Ground
  std::vector<SimTK::Constraint::Ball> balls_;              // legs 2..6
  const LegForceElement* leg_forces_ = nullptr;             // owned by the force subsystem

  friend class LegForceElement;
};

}  // namespace stewartlab
