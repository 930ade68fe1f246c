#pragma once
// The nominal task-space model of the paper: the top plate alone,
//   M0(q) q_ddot + C0(q, q_dot) q_dot + G0(q) = J(q)^T f,
// in closed form (no numerical differentiation). C0 is the choice that makes M0_dot - 2 C0
// skew-symmetric (the paper's Property 2).
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "stewartlab/model/platform_model.hpp"
#include "stewartlab/types.hpp"

namespace stewartlab {

struct NominalTerms {
  Mat6 M0;  // task-space inertia (kg, kg m, kg m^2 blocks)
  Mat6 C0;  // Coriolis/centrifugal matrix: C0 q_dot is the velocity force
  Vec6 G0;  // gravity force, N and N m
  Mat6 J;   // leg Jacobian, l_dot = J q_dot
};

// Evaluates M0, C0, G0 and J at (q, q_dot) into `out`; no heap allocation.
void nominal_terms(const PlatformModel& model, const Vec6& q, const Vec6& q_dot, NominalTerms& out);

// The same with the leg kinematics at q also returned (lengths, axes), for callers that
// need both; `kin.J` and `out.J` are equal.
void nominal_terms(const PlatformModel& model, const Vec6& q, const Vec6& q_dot, NominalTerms& out,
                   LegKinematics& kin);

}  // namespace stewartlab
