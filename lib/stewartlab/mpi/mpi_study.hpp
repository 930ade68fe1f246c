#pragma once
// A study under `mpirun -n K stewartlab study ...`: the (trial, controller) runs spread over the
// ranks. Rank 0 loads the study like every rank, writes the results file (the same file a single
// process writes: run_study does it, in trial order) and hands out runs one at a time to free
// slots (dynamic load balancing); a slot is one of its own threads or one of a worker rank's.
// A plain `stewartlab study` (no mpirun) never starts MPI: MPI is started only when the
// launcher's environment says this process is one of several ranks (OMPI_COMM_WORLD_SIZE, or
// PMIX_RANK / PMI_SIZE for srun).
//
// A worker rank that dies or hangs: heartbeats stop; after STEWARTLAB_RANK_TIMEOUT seconds
// (default 60) without a message from a rank that holds runs, rank 0 gives up: the file keeps
// every whole trial (a later --resume completes it) and the job is aborted (MPI_Abort), since
// MPI cannot end normally with a lost rank. Usually mpirun ends the job first (it kills every
// rank when one dies); the file is crash-safe either way.
#include <memory>
#include <optional>

#include "stewartlab/parsers/study_file.hpp"
#include "stewartlab/runner/study_runner.hpp"

namespace stewartlab {

class MpiStudy {
 public:
  MpiStudy();  // starts MPI if launched as one of several ranks
  ~MpiStudy();  // ends MPI (aborts the job if a rank was lost)
  MpiStudy(const MpiStudy&) = delete;
  MpiStudy& operator=(const MpiStudy&) = delete;

  bool is_worker() const;  // a rank other than 0: it serves, writes nothing, prints nothing

  // Rank 0 of several: the executor that spreads runs over `threads` local threads (0: this
  // node's cores shared by its ranks) and every worker's (a study's StudyOptions::executor, or
  // a search's batches). Otherwise none: run on this process alone. A worker is sent each run's
  // trial (its seed and draws), so it runs whatever rank 0 chose, a study's trials or a search's
  // candidates alike.
  std::optional<RunExecutor> attach(const LoadedStudy& study, int threads);

  // A worker: runs what rank 0 sends on `threads` threads (0: as attach; rank 0 keeps two runs
  // per thread handed out, so that the next is queued when one ends) until it says stop;
  // returns the exit code.
  int serve(const LoadedStudy& study, int threads);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace stewartlab
