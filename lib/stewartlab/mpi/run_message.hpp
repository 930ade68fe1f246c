#pragma once
// A trial's realization and one run's result as bytes, for sending between MPI ranks
// (mpi_study.cpp): every process of a job is the same binary, so plain-data parts travel as
// their bytes.
#include <cstddef>
#include <vector>

#include "stewartlab/runner/trial_runs.hpp"

namespace stewartlab {

std::vector<char> pack_run(const ControllerRun& run);
ControllerRun unpack_run(const std::vector<char>& bytes);

// The realization a run is made on (id, seed, parameters, whether its signals are kept), not its
// runs: a worker runs the trial it is sent, whoever chose it (a study's sampler or a search).
std::vector<char> pack_trial(const TrialOutcome& trial);
// The trial of pack_trial, with `controllers` empty runs; reads from `bytes` at `offset`.
TrialOutcome unpack_trial(const std::vector<char>& bytes, std::size_t offset,
                          std::size_t controllers);

}  // namespace stewartlab
