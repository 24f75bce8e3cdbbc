#!/usr/bin/env bash
# Submits `bevelforge batch TABLE` or `bevelforge sweep FILE` as a Slurm job
# array of N tasks (one shard each) and the merge as a job that starts when
# all of them have ended; prints the merge job's id. Extra arguments go to
# both sbatch calls (--partition, --cpus-per-task, ...).
# Usage: tools/cluster/slurm-submit.sh batch|sweep INPUT OUT N [SBATCH-OPTION...]
set -euo pipefail
here=$(dirname "${BASH_SOURCE[0]}")
kind=$1 input=$2 out=$3 n=$4
shift 4
mkdir -p "$out"
array=$(sbatch --parsable --array=0-$((n - 1)) --output="$out/slurm-%A_%a.log" "$@" \
    "$here/shard.sbatch" "$kind" "$input" "$out")
# afterany, not afterok: a batch with a bad row exits 2, and its summary
# still belongs in the merge (which refuses a shard that is missing).
sbatch --parsable --dependency=afterany:"${array%%;*}" --output="$out/slurm-merge-%j.log" "$@" \
    "$here/merge.sbatch" "$kind" "$out" "$n"
