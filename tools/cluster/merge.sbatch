#!/bin/bash
#SBATCH --job-name=bevelforge-merge
# After every task of the array: joins the N shard summaries in OUT into the
# summary (and, for a sweep, the surfaces, plots and report) of one run.
# Arguments: batch|sweep OUT N.
set -euo pipefail
kind=$1 out=$2 n=$3
if [ "$kind" = batch ]; then
    exec bevelforge batch merge "$out"/batch-summary.shard-*-of-"$n".json \
        --out "$out/batch-summary.json"
fi
exec bevelforge sweep merge "$out"/*/sweep/summary.shard-*-of-"$n".json
