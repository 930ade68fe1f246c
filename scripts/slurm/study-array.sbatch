#!/bin/bash
# One study as a job array of N independent shards (no MPI needed): task I runs
# `stewartlab study --shard I/N` on its node's cores into OUT-shardI-of-N.h5. Merge afterwards
# with study-merge.sbatch (submitted to run when every task has ended, see the README):
#
#   jid=$(sbatch --parsable --array=1-8 scripts/slurm/study-array.sbatch STUDY.toml OUT [options])
#   sbatch --dependency=afterok:$jid scripts/slurm/study-merge.sbatch OUT 8
#
# The array's size is the shard count N. A task that failed or hit the time limit leaves a
# valid shard file: rerun that task with --resume added (sbatch --array=I ... --resume).
#SBATCH --job-name=stewartlab-shard
#SBATCH --output=stewartlab-shard-%A_%a.log
#SBATCH --cpus-per-task=8
#SBATCH --signal=B:INT@120
set -euo pipefail
study=${1:?usage: sbatch --array=1-N study-array.sbatch STUDY.toml OUT [study options]}
out=${2:?usage: sbatch --array=1-N study-array.sbatch STUDY.toml OUT [study options]}
shift 2
: "${SLURM_ARRAY_TASK_ID:?submit with --array=1-N}"
count=$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))
if [ "$SLURM_ARRAY_TASK_MIN" != 1 ] && [ -z "${STEWARTLAB_SHARDS:-}" ]; then
  echo "study-array: an array not starting at 1 (a rerun of some tasks) needs STEWARTLAB_SHARDS=N" >&2
  exit 2
fi
count=${STEWARTLAB_SHARDS:-$count}
stewartlab=${STEWARTLAB:-stewartlab}
exec "$stewartlab" study "$study" --out "$out-shard$SLURM_ARRAY_TASK_ID-of-$count.h5" \
  --shard "$SLURM_ARRAY_TASK_ID/$count" --threads "${SLURM_CPUS_PER_TASK:-0}" "$@"
