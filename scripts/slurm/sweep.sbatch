#!/usr/bin/env bash
# One shard of a stwo sweep per task of a Slurm job array.
#
#   sbatch --array=0-15 --cpus-per-task=4 scripts/slurm/sweep.sbatch OUT -- SWEEP_ARGS...
#
# Task i of the array runs `stwo sweep SWEEP_ARGS --shard auto` (the shard comes
# from SLURM_ARRAY_TASK_ID/MIN/COUNT) with one worker thread per CPU of the
# task, into OUT/shard-<task id>. `stwo merge OUT/shard-* --out OUT/all` joins
# them afterwards (scripts/slurm/submit-sweep.sh submits both). The stwo binary
# is $STWO_BIN, else `stwo` on PATH: sbatch runs a copy of this script, so it
# cannot find the checkout from its own path.
#SBATCH --job-name=stwo-sweep
#SBATCH --output=stwo-sweep-%A_%a.out
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ $# -lt 1 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep.sbatch: submit as an array job: sbatch --array=0-N sweep.sbatch OUT -- SWEEP_ARGS..." >&2
  exit 2
fi
out=$1
shift
[ "${1:-}" = "--" ] && shift
stwo=${STWO_BIN:-stwo}

echo "sweep.sbatch: array job ${SLURM_ARRAY_JOB_ID:-?} task $SLURM_ARRAY_TASK_ID on $(hostname), ${SLURM_CPUS_PER_TASK:-1} CPUs, as many threads"
exec "$stwo" sweep "$@" --shard auto --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$SLURM_ARRAY_TASK_ID"
