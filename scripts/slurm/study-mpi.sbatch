#!/bin/bash
# One study spread over the MPI ranks of a Slurm allocation: rank 0 hands out the (trial,
# controller) runs and writes the results file (the single-process file); every rank runs
# STEWARTLAB_THREADS threads (default 1: one rank per core).
#
#   sbatch --nodes=2 --ntasks-per-node=32 scripts/slurm/study-mpi.sbatch STUDY.toml OUT.h5 [options]
#
# Extra arguments go to `stewartlab study` (e.g. --trials 10000). A job that ends early (time
# limit, a lost node) leaves a valid file: submit the same command with --resume to complete it.
# OUT.h5 must be on a file system the first node writes (rank 0 alone writes it).
#SBATCH --job-name=stewartlab-study
#SBATCH --output=stewartlab-study-%j.log
#SBATCH --signal=B:INT@120
set -euo pipefail
study=${1:?usage: sbatch study-mpi.sbatch STUDY.toml OUT.h5 [study options]}
out=${2:?usage: sbatch study-mpi.sbatch STUDY.toml OUT.h5 [study options]}
shift 2
stewartlab=${STEWARTLAB:-stewartlab}
# Seconds without a message from a rank that holds runs before rank 0 gives it up.
export STEWARTLAB_RANK_TIMEOUT=${STEWARTLAB_RANK_TIMEOUT:-120}
# OpenMPI's mpirun reads the allocation from Slurm. --signal above gives it SIGINT 120 s before
# the time limit; mpirun then ends the ranks, and the file keeps every finished trial (it is
# crash-safe): resubmit with --resume.
exec mpirun "$stewartlab" study "$study" --out "$out" --threads "${STEWARTLAB_THREADS:-1}" "$@"
