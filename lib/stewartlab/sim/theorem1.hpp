#pragma once
// The paper's theoretical bounds, to set beside what a run measured:
//   Theorem 1 (TSMC prototype): Delta of eq. (27), with N = ||s||^(beta-1) taken at ||s|| = Delta
//     (the residual set's edge), the error bounds of eq. (30), (31) and the settling time t1 of
//     eq. (26);
//   Remark 10 (robust nonlinear): eq. (32)-(34).
// m_low and m_high are Property 1's bounds (nominal/inertia_bounds.hpp). For the CTSMC the bound
// depends on the unknown uncertainty (Remark 11) and is not available.
#include <limits>

#include "stewartlab/study/study_spec.hpp"

namespace stewartlab {

struct TheoryBounds {
  bool available = false;
  double delta = std::numeric_limits<double>::quiet_NaN();                  // bound on ||s||
  Vec6 e_bound = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());  // |e_i| (m, rad)
  double e_dot_bound = std::numeric_limits<double>::quiet_NaN();            // |e_dot_i|
  double t1 = std::numeric_limits<double>::quiet_NaN();  // s, settling time estimate
};

// Bounds for a law, given ||s(t0)|| at t0 = 0.
TheoryBounds theory_bounds(const LawParams& law, double m_low, double m_high,
                           double s_initial_norm);

}  // namespace stewartlab
