#!/usr/bin/env bash
# Submits a formsim sweep as a Slurm job array of N shards plus a merge job that runs when every
# shard succeeded (afterok). Usage:
#   scripts/slurm/submit.sh EXPERIMENT.yaml OUTDIR [N] [-- formsim sweep options, e.g. --seeds 3]
# Environment: FORMSIM (the formsim binary; default: on PATH, else build/release), SBATCH_ARGS
# (extra sbatch options for the array, e.g. "--partition=short --cpus-per-task=4").
# Prints "array=<job id> merge=<job id>"; the merged file is OUTDIR/all.h5.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
if [ $# -lt 2 ]; then
  sed -n '2,8p' "$0" >&2
  exit 2
fi
experiment=$(readlink -f "$1")
outdir=$2
n=${3:-4}
shift $(( $# >= 3 ? 3 : 2 ))
if [ "${1:-}" = "--" ]; then shift; fi
formsim=${FORMSIM:-$(command -v formsim || echo "$top/build/release/src/cli/formsim")}
formsim=$(readlink -f "$formsim")
[ -x "$formsim" ] || { echo "submit.sh: no formsim binary at $formsim" >&2; exit 2; }
[ -f "$experiment" ] || { echo "submit.sh: no experiment $1" >&2; exit 2; }
mkdir -p "$outdir"
outdir=$(readlink -f "$outdir")

# shellcheck disable=SC2086
array=$(sbatch --parsable --array="1-$n" --output="$outdir/slurm-%A_%a.out" ${SBATCH_ARGS:-} \
  "$here/sweep_array.sbatch" "$formsim" "$experiment" "$outdir" "$@")
array=${array%%;*}
parts=()
for k in $(seq 1 "$n"); do parts+=("$outdir/part_$k.h5"); done
merge=$(sbatch --parsable --dependency="afterok:$array" --job-name=formsim-merge \
  --output="$outdir/slurm-merge-%j.out" \
  --wrap "$(printf '%q ' "$formsim" merge "${parts[@]}" -o "$outdir/all.h5" --force)")
merge=${merge%%;*}
echo "array=$array merge=$merge"
