#!/bin/bash
# One study spread over the MPI ranks of a Slurm allocation, one rank per task: rank 0 hands out
# the (trial, controller) runs and writes the results file (the single-process file); every rank
# runs as many threads as CPUs per task (--cpus-per-task, default 1; STEWARTLAB_THREADS=T sets
# it otherwise).
#
#   sbatch --ntasks=2 scripts/slurm/study-mpi.sbatch STUDY.toml OUT.h5 [options]
#   sbatch --nodes=2 --ntasks-per-node=32 scripts/slurm/study-mpi.sbatch STUDY.toml OUT.h5
#
# Nothing is asked of Slurm here: the command line's tasks (and CPUs per task) are the ranks
# (and their threads), at most what the nodes have (`sinfo -o %c`); a larger request stays
# pending with reason PartitionConfig (squeue).
# Extra arguments go to `stewartlab study` (e.g. --trials 10000). A job that ends early (time
# limit, scancel, a lost node) leaves a valid file: submit the same command with --resume to
# complete it. OUT.h5 must be on a file system the first node writes (rank 0 alone writes it).
#SBATCH --job-name=stewartlab-study
#SBATCH --output=stewartlab-study-%j.log
#SBATCH --signal=B:INT@120
set -euo pipefail
study=${1:?usage: sbatch study-mpi.sbatch STUDY.toml OUT.h5 [study options]}
out=${2:?usage: sbatch study-mpi.sbatch STUDY.toml OUT.h5 [study options]}
shift 2
stewartlab=${STEWARTLAB:-stewartlab}
threads=${STEWARTLAB_THREADS:-${SLURM_CPUS_PER_TASK:-1}}
if ! [[ $threads =~ ^[1-9][0-9]*$ ]]; then
  echo "study-mpi: threads per rank '$threads' (STEWARTLAB_THREADS or --cpus-per-task) is not a" \
    "positive whole number" >&2
  exit 2
fi
if ! command -v mpirun >/dev/null; then
  echo "study-mpi: no mpirun on $(hostname) (PATH=$PATH): install OpenMPI or load its module" >&2
  exit 2
fi
# OpenMPI refuses to start as root unless told to; a job runs as root on a test cluster only.
if [ "$(id -u)" = 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# mpirun binds each rank to one core (two ranks or fewer) or one socket: a rank with several
# threads would crowd them onto that core, so its threads are left to the allocation instead.
binding=()
if [ "$threads" -gt 1 ]; then binding=(--bind-to none); fi
# Seconds without a message from a rank that holds runs before rank 0 gives it up.
export STEWARTLAB_RANK_TIMEOUT=${STEWARTLAB_RANK_TIMEOUT:-120}
# OpenMPI's mpirun reads the allocation from Slurm (one rank per task) and, with
# --report-bindings, writes one line per rank into the job's log (where it runs). --signal above
# gives it SIGINT 120 s before the time limit; mpirun then ends the ranks, and the file keeps
# every finished trial (it is crash-safe): resubmit with --resume.
exec mpirun --report-bindings "${binding[@]}" "$stewartlab" study "$study" --out "$out" \
  --threads "$threads" "$@"
