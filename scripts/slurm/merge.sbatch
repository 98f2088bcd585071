#!/usr/bin/env bash
# Joins the shards of an array sweep (scripts/slurm/sweep.sbatch) into OUT/all:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT
#
# The stwo binary is $STWO_BIN, else `stwo` on PATH.
#SBATCH --job-name=stwo-merge
#SBATCH --output=stwo-merge-%j.out
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "merge.sbatch: usage: sbatch --dependency=afterok:JOB merge.sbatch OUT" >&2
  exit 2
fi
out=$1
shopt -s nullglob
shards=("$out"/shard-*)
if [ ${#shards[@]} -eq 0 ]; then
  echo "merge.sbatch: no $out/shard-* directories to merge" >&2
  exit 1
fi
exec "${STWO_BIN:-stwo}" merge "${shards[@]}" --out "$out/all"
