#pragma once
// One run's result as bytes, for sending between MPI ranks (mpi_study.cpp): every process of a
// job is the same binary, so plain-data parts travel as their bytes.
#include <vector>

#include "stewartlab/runner/trial_runs.hpp"

namespace stewartlab {

std::vector<char> pack_run(const ControllerRun& run);
ControllerRun unpack_run(const std::vector<char>& bytes);

}  // namespace stewartlab
