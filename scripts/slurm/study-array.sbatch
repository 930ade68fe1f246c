#!/bin/bash
# One study as a job array of N independent shards (no MPI needed): task I runs
# `stewartlab study --shard I/N` into OUT-shardI-of-N.h5, one thread per CPU Slurm gave it.
# Merge afterwards with study-merge.sbatch (submitted to run when every task has ended):
#
#   jid=$(sbatch --parsable --array=1-8 scripts/slurm/study-array.sbatch STUDY.toml OUT [options])
#   sbatch --dependency=afterok:$jid scripts/slurm/study-merge.sbatch OUT 8
#
# A task asks for Slurm's default, one CPU, so that it starts on any node. More CPUs per task go
# on the command line, at most one node's (`sinfo -o %c`): sbatch --cpus-per-task=8 --array=...
# A request larger than every node stays pending with reason PartitionConfig (squeue), as Slurm
# does not refuse it at submission unless the site sets EnforcePartLimits.
#
# The array's size is the shard count N. A task that failed, was cancelled or hit the time limit
# leaves a valid shard file: rerun that task with --resume added and the count named,
#   STEWARTLAB_SHARDS=8 sbatch --array=I scripts/slurm/study-array.sbatch STUDY.toml OUT --resume
#SBATCH --job-name=stewartlab-shard
#SBATCH --output=stewartlab-shard-%A_%a.log
#SBATCH --signal=B:INT@120
set -euo pipefail
usage="usage: sbatch --array=1-N study-array.sbatch STUDY.toml OUT [study options]"
study=${1:?$usage}
out=${2:?$usage}
shift 2
: "${SLURM_ARRAY_TASK_ID:?submit with --array=1-N}"
if [ "$SLURM_ARRAY_TASK_MIN" != 1 ] && [ -z "${STEWARTLAB_SHARDS:-}" ]; then
  echo "study-array: an array not starting at 1 (a rerun of some tasks) needs" \
    "STEWARTLAB_SHARDS=N" >&2
  exit 2
fi
count=${STEWARTLAB_SHARDS:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
shard="$out-shard$SLURM_ARRAY_TASK_ID-of-$count.h5"
# A rerun of task 1 alone (--array=1) looks like a whole array of one task: without the count it
# would name a shard file of a 1-shard study.
if [ -z "${STEWARTLAB_SHARDS:-}" ] && [[ " $* " == *" --resume "* ]] && [ ! -e "$shard" ]; then
  echo "study-array: $shard does not exist: a rerun of some tasks needs STEWARTLAB_SHARDS=N" \
    "(the first array's size)" >&2
  exit 2
fi
# The CPUs of this task's allocation: --cpus-per-task when given, else what the job has on this
# node (one CPU, or a whole core's hardware threads, by Slurm's default).
threads=${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-}}
if ! [[ $threads =~ ^[1-9][0-9]*$ ]]; then
  echo "study-array: Slurm gave no CPU count to use" \
    "(SLURM_CPUS_PER_TASK='${SLURM_CPUS_PER_TASK:-}'," \
    "SLURM_CPUS_ON_NODE='${SLURM_CPUS_ON_NODE:-}'): submit with sbatch [--cpus-per-task=C]" >&2
  exit 2
fi
stewartlab=${STEWARTLAB:-stewartlab}
exec "$stewartlab" study "$study" --out "$shard" --shard "$SLURM_ARRAY_TASK_ID/$count" \
  --threads "$threads" "$@"
