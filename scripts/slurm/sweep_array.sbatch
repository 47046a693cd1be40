#!/usr/bin/env bash
# One shard of a formsim sweep per array task: task K of an array 1..N runs the runs with
# index % N == K-1 into OUTDIR/part_K.h5. Submitted by submit.sh:
#   sbatch --array=1-N sweep_array.sbatch FORMSIM EXPERIMENT OUTDIR [formsim sweep options...]
# --resume makes a requeued or restarted task continue from its journal instead of starting over.
#SBATCH --job-name=formsim-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail
formsim=$1 experiment=$2 outdir=$3
shift 3
k=${SLURM_ARRAY_TASK_ID:?not run as an array task}
n=${SLURM_ARRAY_TASK_COUNT:?not run as an array task}
exec "$formsim" sweep "$experiment" -o "$outdir/part_$k.h5" --shard "$k/$n" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume "$@"
