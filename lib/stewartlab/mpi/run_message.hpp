#pragma once
// One run's result as bytes, for sending between MPI ranks (mpi_study.cpp): every process of a
// job is the same binary, so plain-data parts travel as their bytes.
#include <utility>
#include <vector>

#include "stewartlab/laws/theory_bounds.hpp"
#include "stewartlab/sim/trial.hpp"

namespace stewartlab {

std::vector<char> pack_run(const TrialResult& result, const TheoryBounds& bounds);
std::pair<TrialResult, TheoryBounds> unpack_run(const std::vector<char>& bytes);

}  // namespace stewartlab
