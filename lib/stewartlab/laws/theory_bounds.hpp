#pragma once
// The paper's theoretical bounds, to set beside what a run measured. Each law that has them
// computes its own (LawSetup::bounds, laws/law_registry.hpp): Theorem 1 for the TSMC prototype
// (laws/tsmc_prototype_law.cpp: Delta of eq. (27), the error bounds of eq. (30), (31) and the
// settling time t1 of eq. (26)), Remark 10 for the robust nonlinear law
// (laws/robust_nonlinear_law.cpp: eq. (32)-(34)). m_low and m_high are Property 1's bounds
// (study/visited_inertia.hpp: over the poses the study visits, of the plant's own inertia). For
// the CTSMC the bound depends on the unknown uncertainty (Remark 11) and is not available.
// Two readings of the paper, stated where they are made:
// - (27)'s N. The proof defines N = ||s||^(beta-1) and takes the ultimate bound at
//   mu = a3^-1(epsilon / 2), which would give Delta = sqrt(m_high / m_low) mu with N at mu. (27)
//   prints N without saying where it is evaluated; here it is taken at ||s|| = Delta, which
//   makes (27) self-consistent. At the paper's values the two differ by a factor of about 1.2
//   (N at mu gives a Delta 0.86 times this one).
// - The exponent of (Delta / lambda). Theorem 1's statement prints |e_i| <= (Delta / lambda)^alpha,
//   eq. (30) of its proof (Delta / lambda)^(1 / alpha); the proof's TSM dynamics (28)-(29) give
//   (30), which the code follows (2e-6 m at the paper's values, against 9e-3 m for the statement).
#include <limits>

#include "stewartlab/types.hpp"

namespace stewartlab {

struct TheoryBounds {
  bool available = false;
  double delta = std::numeric_limits<double>::quiet_NaN();                  // bound on ||s||
  Vec6 e_bound = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());  // |e_i| (m, rad)
  double e_dot_bound = std::numeric_limits<double>::quiet_NaN();            // |e_dot_i|
  double t1 = std::numeric_limits<double>::quiet_NaN();  // s, settling time estimate
};

}  // namespace stewartlab
