#!/bin/bash
#SBATCH --job-name=bevelforge-shard
# One task of a Slurm job array: `bevelforge batch` or `sweep` on the shard
# that the array's SLURM_ARRAY_TASK_* variables name (--shard auto), with
# the cores Slurm gave the task. Arguments: batch|sweep INPUT OUT.
set -euo pipefail
exec bevelforge "$1" "$2" --out "$3" --shard auto --jobs "${SLURM_CPUS_PER_TASK:-1}"
