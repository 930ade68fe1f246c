#pragma once
// The whole platform's dynamics in the six task coordinates q, exactly (no constraint solve):
//   M(q) q_ddot + C(q, q_dot) q_dot + G(q) = J(q)^T (f + f_friction + f_d),
// summed over the plate, the payload and the twelve leg parts from each body's velocity
// Jacobian (virtual work). C is the choice that makes M_dot - 2 C skew-symmetric (Property 2).
// With massless legs and no payload, M, C, G are the plate's M0, C0, G0 (nominal_terms.hpp).
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/plant/plant_conditions.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

struct FullTerms {
  Mat6 M;         // task-space inertia of the whole platform
  Mat6 C;         // Coriolis/centrifugal matrix: C q_dot is the velocity force
  Vec6 G;         // gravity force, N and N m
  Mat6 J;         // leg Jacobian, l_dot = J q_dot
  double energy;  // J, kinetic 1/2 q_dot^T M q_dot plus gravitational potential
};

// Fills `out` at (q, q_dot) for the model's legs scaled by conditions.leg_mass_scale and the
// conditions' payload (friction and disturbance are forces, not terms: not used). No heap
// allocation. Throws InputError for a model with a vertical leg at home (universal_joint.hpp).
void full_terms(const PlatformModel& model, const PlantConditions& conditions, const Vec6& q,
                const Vec6& q_dot, FullTerms& out);

// The same for callers that evaluate it often: with the universal joints' first axes computed
// once (universal_first_axes(model), universal_joint.hpp), and the leg kinematics at q also
// returned (lengths, axes).
void full_terms(const PlatformModel& model, const PlantConditions& conditions,
                const LegPoints& universal_axes, const Vec6& q, const Vec6& q_dot, FullTerms& out,
                LegKinematics& kin);

// The same model with the velocity force as the vector C q_dot: all a plant's right-hand side
// needs, at about three quarters of full_terms' cost (bench/nominal_bench). No energy: a plant
// reads it once per control period, not at every stage (platform_energy).
struct FullDynamics {
  Mat6 M;
  Vec6 C_q_dot;  // N and N m
  Vec6 G;
  Mat6 J;
};

void full_dynamics(const PlatformModel& model, const PlantConditions& conditions,
                   const LegPoints& universal_axes, const Vec6& q, const Vec6& q_dot,
                   FullDynamics& out, LegKinematics& kin);

// FullTerms::energy (J) from the leg kinematics `kin` at q and the inertia M at q of
// full_dynamics (or full_terms).
double platform_energy(const PlatformModel& model, const PlantConditions& conditions,
                       const LegKinematics& kin, const Vec6& q, const Vec6& q_dot, const Mat6& M);

}  // namespace stewartlab
