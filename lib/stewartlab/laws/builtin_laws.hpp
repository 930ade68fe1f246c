#pragma once
// The built-in laws' entries, one function per law file; law_registry.cpp lists them (why a
// list rather than static registration: law_registry.hpp).
#include "stewartlab/laws/law_registry.hpp"

namespace stewartlab {

LawEntry tsmc_prototype_law();
LawEntry robust_nonlinear_law();
LawEntry ctsmc_law();
LawEntry leg_pid_law();
LawEntry computed_torque_law();

}  // namespace stewartlab
