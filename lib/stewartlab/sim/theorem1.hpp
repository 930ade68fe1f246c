#pragma once
// The paper's theoretical bounds, to set beside what a run measured. Each law that has them
// computes its own (LawSetup::bounds, laws/law_registry.hpp): Theorem 1 for the TSMC prototype
// (laws/tsmc_prototype_law.cpp), Remark 10 for the robust nonlinear law
// (laws/robust_nonlinear_law.cpp). m_low and m_high are Property 1's bounds
// (nominal/inertia_bounds.hpp).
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
