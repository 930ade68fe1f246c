#!/bin/bash
# Joins the N shard files of study-array.sbatch into OUT.h5 (the single-process file).
#   sbatch --dependency=afterok:JOBID scripts/slurm/study-merge.sbatch OUT N
# Refuses (exit 2, naming the file or the shard) a missing, incomplete or foreign shard.
#SBATCH --job-name=stewartlab-merge
#SBATCH --output=stewartlab-merge-%j.log
set -euo pipefail
out=${1:?usage: sbatch study-merge.sbatch OUT N}
count=${2:?usage: sbatch study-merge.sbatch OUT N}
stewartlab=${STEWARTLAB:-stewartlab}
shards=()
for i in $(seq 1 "$count"); do shards+=("$out-shard$i-of-$count.h5"); done
exec "$stewartlab" merge "$out.h5" "${shards[@]}"
